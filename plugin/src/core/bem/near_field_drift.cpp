// Near-field (pressure integration) mean drift force and moment (Pinkster 1980, ch. 2; Ogilvie
// 1983; seed paper eq. 5; docs/theory-bem.md, sec. 8.2). Complex amplitudes a, b of harmonic
// quantities (time factor exp(-i w t)) have the time mean mean(Re(a e^{-iwt}) Re(b e^{-iwt})) =
// Re(a conj(b)) / 2, which every term below uses.
#include "bhydro/bem_near_field_drift.h"

#include <cmath>

#include "bhydro/error.h"

namespace bhydro::bem {
namespace {

Eigen::Vector3cd row3(const Eigen::MatrixXcd& m, std::size_t i) { return m.row(Eigen::Index(i)).transpose(); }

// a x b for complex vectors. Not Eigen's cross(), which returns the complex conjugate of it
// for complex scalars (Eigen/src/Geometry/OrthoMethods.h).
Eigen::Vector3cd cross(const Eigen::Vector3cd& a, const Eigen::Vector3cd& b) {
  return Eigen::Vector3cd(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

// Re(a x conj(b)) / 2: the time mean of the cross product of two harmonic vectors.
Vec3 meanCross(const Eigen::Vector3cd& a, const Eigen::Vector3cd& b) { return 0.5 * cross(a, b.conjugate()).real(); }

}  // namespace

std::vector<WaterlineEdge> waterlineEdges(const PanelMesh& p) {
  double scale = 0.0;
  for (double s : p.size) scale = std::max(scale, s);
  const double tol = 1e-9 * std::max(scale, 1e-9);
  std::vector<WaterlineEdge> out;
  for (std::size_t i = 0; i < p.count(); ++i)
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = p.vertices[i][k];
      const Vec3& b = p.vertices[i][(k + 1) % 3];
      if (std::abs(a.z()) > tol || std::abs(b.z()) > tol) continue;
      Vec3 nh(p.normal[i].x(), p.normal[i].y(), 0.0);
      // Wall-sided at the waterline (Pinkster's assumption): the horizontal unit normal.
      if (!(nh.norm() > 1e-6)) continue;
      out.push_back({i, a, b, nh.normalized()});
    }
  return out;
}

NearFieldDrift::NearFieldDrift(const BemSolver& solver)
    : solver_(&solver), gradient_(solver.panels()), waterline_(waterlineEdges(solver.panels())) {
  const PanelMesh& p = solver.panels();
  // Waterplane area by the divergence theorem: the hull and its lid z = 0 enclose the volume,
  // so int_hull n_z dS = -A_w (exact on flat panels).
  for (std::size_t i = 0; i < p.count(); ++i) waterplane_area_ -= p.normal[i].z() * p.area[i];
}

double NearFieldDrift::waterlineLength() const {
  double l = 0.0;
  for (const auto& e : waterline_) l += (e.b - e.a).norm();
  return l;
}

NearFieldDriftTerms NearFieldDrift::drift(const FrequencyResult& r, const PanelVelocities& v, std::size_t h,
                                          const CVec6& xi) const {
  const BemOptions& o = solver_->options();
  const double w = r.omega;
  const Eigen::Matrix<Complex, 6, 6> Z = (-w * w * o.mass + o.extra_stiffness).cast<Complex>() +
                                         Complex(0.0, -w) * o.extra_damping.cast<Complex>();
  return drift(r, v, h, xi, Z * xi);
}

NearFieldDriftTerms NearFieldDrift::drift(const FrequencyResult& r, const PanelVelocities& v, std::size_t h,
                                          const CVec6& xi, const CVec6& first_order_force) const {
  if (h >= r.headings.size() || h >= v.diffraction.size() || v.radiation.size() != 6)
    throw Error("bem: near-field drift: heading index or velocities out of range");
  const PanelMesh& p = solver_->panels();
  const BemOptions& o = solver_->options();
  const double rho = o.density, g = o.gravity, w = r.omega;
  const Vec3 G = o.reference_point;
  const std::size_t n = p.count();
  // Total first-order potential and velocity: phi = phi_I + phi_D + sum_j u_j phi_j with
  // u = -i w xi the body velocity amplitudes.
  const CVec6 u = Complex(0.0, -w) * xi;
  const Eigen::VectorXcd phiI = solver_->incidentPotential(w, r.headings[h]);
  const Eigen::VectorXcd phi_dist = r.diffraction_potential.col(Eigen::Index(h)) + r.radiation_potential * u;
  Eigen::MatrixXcd vel_dist = v.diffraction[h];
  for (int j = 0; j < 6; ++j) vel_dist += u[j] * v.radiation[std::size_t(j)];
  const Eigen::MatrixXcd vel = v.incident[h] + vel_dist;
  const Eigen::Vector3cd xt = xi.head<3>(), alpha = xi.tail<3>();

  NearFieldDriftTerms out;
  // Quadratic velocity term: -int (-rho/2 |grad Phi|^2) n dS, mean |grad Phi|^2 = |v|^2 / 2.
  // Motion term: the first-order pressure -rho dPhi/dt taken at the displaced hull point,
  // -rho X . grad Phi_t, gives +rho int mean(X . grad Phi_t) n dS; grad Phi_t = -i w v.
  // Each at a point x of weight a (area) and unit normal nn: the centroid rule on the panels,
  // and on those next to a sharp edge the edge points with the singular velocity fit
  // (bem_edge_velocity.h; docs/theory-bem.md, sec. 8.2, "Sharp edges").
  auto addPoint = [&](const Eigen::Vector3cd& vi, const Vec3& x, const Vec3& nn, double a) {
    Vec6 n6x;
    n6x << nn, (x - G).cross(nn);
    out.velocity += 0.25 * rho * vi.squaredNorm() * a * n6x;
    const Eigen::Vector3cd X = xt + cross(alpha, (x - G).cast<Complex>());
    const Eigen::Vector3cd grad_phit = Complex(0.0, -w) * vi;
    double mean_x_grad = 0.0;
    for (int c = 0; c < 3; ++c) mean_x_grad += 0.5 * (X[c] * std::conj(grad_phit[c])).real();
    out.motion += rho * mean_x_grad * a * n6x;
  };
  const EdgeVelocity& edge = gradient_.edge();
  for (std::size_t i = 0; i < n; ++i)
    if (!edge.isEdgePanel(i)) addPoint(row3(vel, i), p.centroid[i], p.normal[i], p.area[i]);
  if (!edge.points().empty()) {
    if (v.edge_incident.size() <= h || v.edge_diffraction.size() <= h || v.edge_radiation.size() != 6)
      throw Error("bem: near-field drift: the edge points' velocities are missing");
    Eigen::MatrixXcd edge_vel = v.edge_incident[h] + v.edge_diffraction[h];
    for (int j = 0; j < 6; ++j) edge_vel += u[j] * v.edge_radiation[std::size_t(j)];
    for (std::size_t q = 0; q < edge.points().size(); ++q) {
      const EdgePoint& e = edge.points()[q];
      addPoint(row3(edge_vel, q), e.position, e.normal, e.weight);
    }
  }
  // Waterline term: -1/2 rho g oint mean(zeta_r^2) n dl, zeta = (i w / g) phi at z = 0. The
  // disturbance potential is extrapolated from the centroid of the panel the edge bounds with its
  // tangential gradient; the incident wave is exact. zeta_r is linear along the edge, so
  // Simpson's rule is exact for |zeta_r|^2 and for its moment (degree 3).
  const double cb = std::cos(r.headings[h]), sb = std::sin(r.headings[h]);
  const double K = r.wavenumber;
  auto zetaRelative = [&](const WaterlineEdge& e, const Vec3& q) {
    const std::size_t i = e.panel;
    const Complex phi_inc = Complex(0.0, -g / w) * std::exp(Complex(0.0, K * (q.x() * cb + q.y() * sb)));
    const Eigen::Vector3cd d = (q - p.centroid[i]).cast<Complex>();
    const Complex phi_d = phi_dist[Eigen::Index(i)] + (row3(vel_dist, i).transpose() * d)(0);
    const Complex zeta = Complex(0.0, w / g) * (phi_inc + phi_d);
    // Vertical displacement of the hull point: xi_3 + xi_4 (y - y_G) - xi_5 (x - x_G).
    const Complex body = xi[2] + xi[3] * (q.y() - G.y()) - xi[4] * (q.x() - G.x());
    return zeta - body;
  };
  for (const WaterlineEdge& e : waterline_) {
    const double len = (e.b - e.a).norm();
    const Vec3 mid = 0.5 * (e.a + e.b);
    const Vec3 pts[3] = {e.a, mid, e.b};
    const double wts[3] = {len / 6.0, 4.0 * len / 6.0, len / 6.0};
    for (int k = 0; k < 3; ++k) {
      const double z2 = std::norm(zetaRelative(e, pts[k]));  // |zeta_r|^2 = 2 mean(zeta_r^2)
      const double f = -0.25 * rho * g * z2 * wts[k];
      out.waterline.head<3>() += f * e.normal;
      out.waterline.tail<3>() += f * (pts[k] - G).cross(e.normal);
    }
  }
  // Rotation term: the first-order force acts on a hull rotated by alpha (Pinkster: R1 M x''),
  // mean(alpha x F1) and mean(alpha x M1).
  out.rotation.head<3>() = meanCross(alpha, first_order_force.head<3>());
  out.rotation.tail<3>() = meanCross(alpha, first_order_force.tail<3>());
  // Hydrostatic term (seed eq. 5, first term): rotations phi, theta about G lower the waterplane
  // by d (phi^2 + theta^2) / 2 (d = -z_G the depth of G), adding the buoyancy rho g A_w of that
  // layer; mean(phi^2) = |xi_4|^2 / 2. It acts at the centre of flotation.
  const double d = -G.z();
  const double fz = rho * g * waterplane_area_ * d * 0.25 * (std::norm(xi[3]) + std::norm(xi[4]));
  Vec3 flotation = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) flotation -= p.normal[i].z() * p.area[i] * p.centroid[i];
  if (waterplane_area_ > 0) flotation /= waterplane_area_;
  flotation.z() = 0.0;
  out.hydrostatic[2] = fz;
  out.hydrostatic.tail<3>() = (flotation - G).cross(Vec3(0, 0, fz));
  return out;
}

}  // namespace bhydro::bem
