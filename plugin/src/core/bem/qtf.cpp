// The difference-frequency QTF by the panel solver (bhydro/bem_qtf.h).
#include "bhydro/bem_qtf.h"

#include <algorithm>
#include <cmath>

#include "bhydro/error.h"
#include "bhydro/wetted_surface.h"

namespace bhydro::bem {
namespace {

using Vec3c = Eigen::Vector3cd;

Vec3c cross(const Vec3c& a, const Vec3c& b) {  // not Eigen's, which conjugates complex operands
  return Vec3c(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

// The first-order quantities of one frequency and heading that the near-field terms multiply
// (bem_near_field_drift.h, the same definitions).
struct FirstOrder {
  Eigen::MatrixXcd velocity;        // N x 3, grad Phi (incident + disturbance)
  Eigen::MatrixXcd displacement;    // N x 3, X = xi_t + alpha x (c - G)
  Eigen::MatrixXcd velocity_rate;   // N x 3, grad dPhi/dt = -i w grad Phi
  Eigen::VectorXcd relative_zeta;   // at the waterline's Simpson points (3 per edge)
  Vec3c alpha = Vec3c::Zero(), force = Vec3c::Zero(), moment = Vec3c::Zero();  // rotation, F1, M1
  Complex roll = 0.0, pitch = 0.0;
};

}  // namespace

DifferenceQtf differenceQtf(const BemSolver& solver, const std::vector<double>& omega,
                            const std::vector<double>& headings, const std::vector<std::vector<CVec6>>& motions) {
  const BemOptions& o = solver.options();
  const PanelMesh& p = solver.panels();
  const std::size_t nw = omega.size(), nh = headings.size(), n = p.count();
  DifferenceQtf q = emptyDifferenceQtf(omega, headings);
  q.source = "bhydro bem --qtf (" + o.source + ")";
  q.density = o.density;
  q.gravity = o.gravity;
  q.reference_point = o.reference_point;
  q.validate();
  if (!motions.empty()) {
    bool ok = motions.size() == nh;
    for (const auto& m : motions) ok = ok && m.size() == nw;
    if (!ok) throw Error("bem QTF: motions must be [" + std::to_string(nh) + " headings][" + std::to_string(nw) + " frequencies]");
  }
  const NearFieldDrift near_field(solver);  // gradient stencils and waterplane area
  const std::vector<WaterlineEdge> waterline = waterlineEdges(p);
  const double rho = o.density, g = o.gravity;
  const Vec3 G = o.reference_point;
  const Eigen::MatrixXd& n6 = solver.generalisedNormals();
  // Panel weights a_p n6_p (N x 6) and waterline weights -rho g w_k / 4 [n; (x_k - G) x n]
  // (3 Simpson points per edge, exact for the products of the linear zeta_r).
  Eigen::MatrixXd panel_weight(Eigen::Index(n), 6);
  for (std::size_t i = 0; i < n; ++i) panel_weight.row(Eigen::Index(i)) = p.area[i] * n6.row(Eigen::Index(i));
  Eigen::MatrixXd edge_weight(Eigen::Index(3 * waterline.size()), 6);
  for (std::size_t e = 0; e < waterline.size(); ++e) {
    const WaterlineEdge& w = waterline[e];
    const double len = (w.b - w.a).norm();
    const Vec3 pts[3] = {w.a, 0.5 * (w.a + w.b), w.b};
    const double wts[3] = {len / 6.0, 4.0 * len / 6.0, len / 6.0};
    for (int k = 0; k < 3; ++k) {
      const double f = -0.25 * rho * g * wts[k];
      Vec6 row;
      row << f * w.normal, f * (pts[k] - G).cross(w.normal);
      edge_weight.row(Eigen::Index(3 * e + std::size_t(k))) = row.transpose();
    }
  }
  // Hydrostatic term's layer (rho g A_w d) at the centre of flotation (NearFieldDrift's).
  Vec3 flotation = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) flotation -= p.normal[i].z() * p.area[i] * p.centroid[i];
  if (near_field.waterplaneArea() > 0) flotation /= near_field.waterplaneArea();
  flotation.z() = 0.0;
  const double layer = rho * g * near_field.waterplaneArea() * (-G.z());

  // [w][h] first-order quantities.
  std::vector<std::vector<FirstOrder>> first(nw, std::vector<FirstOrder>(nh));
  for (std::size_t w = 0; w < nw; ++w) {
    const double om = omega[w];
    const FrequencyResult r = solver.solveFrequency(om, headings);
    const PanelVelocities v = panelVelocities(solver, near_field.gradient(), r);
    const Eigen::Matrix<Complex, 6, 6> Z = (-om * om * o.mass + o.extra_stiffness).cast<Complex>() +
                                           Complex(0.0, -om) * o.extra_damping.cast<Complex>();
    for (std::size_t h = 0; h < nh; ++h) {
      const CVec6 xi = motions.empty() ? CVec6::Zero() : motions[h][w];
      const CVec6 u = Complex(0.0, -om) * xi;
      FirstOrder& f = first[w][h];
      Eigen::MatrixXcd vel_dist = v.diffraction[h];
      for (int j = 0; j < 6; ++j) vel_dist += u[j] * v.radiation[std::size_t(j)];
      f.velocity = v.incident[h] + vel_dist;
      f.velocity_rate = Complex(0.0, -om) * f.velocity;
      f.alpha = xi.tail<3>();
      f.displacement.resize(Eigen::Index(n), 3);
      for (std::size_t i = 0; i < n; ++i)
        f.displacement.row(Eigen::Index(i)) =
            (xi.head<3>() + cross(f.alpha, (p.centroid[i] - G).cast<Complex>())).transpose();
      const CVec6 F1 = Z * xi;
      f.force = F1.head<3>();
      f.moment = F1.tail<3>();
      f.roll = xi[3];
      f.pitch = xi[4];
      // zeta_r = (i w / g)(phi_I + phi_dist) - (xi_3 + xi_4 y - xi_5 x) at the waterline points, the
      // disturbance extrapolated from the panel's centroid with its gradient (NearFieldDrift).
      const Eigen::VectorXcd phi_dist = r.diffraction_potential.col(Eigen::Index(h)) + r.radiation_potential * u;
      const double cb = std::cos(headings[h]), sb = std::sin(headings[h]), K = r.wavenumber;
      f.relative_zeta.resize(Eigen::Index(3 * waterline.size()));
      for (std::size_t e = 0; e < waterline.size(); ++e) {
        const WaterlineEdge& edge = waterline[e];
        const Vec3 pts[3] = {edge.a, 0.5 * (edge.a + edge.b), edge.b};
        const std::size_t i = edge.panel;
        for (int k = 0; k < 3; ++k) {
          const Vec3& x = pts[k];
          const Complex phi_inc = Complex(0.0, -g / om) * std::exp(Complex(0.0, K * (x.x() * cb + x.y() * sb)));
          const Vec3c d = (x - p.centroid[i]).cast<Complex>();
          const Complex phi_d = phi_dist[Eigen::Index(i)] + (vel_dist.row(Eigen::Index(i)) * d)(0, 0);
          const Complex body = xi[2] + xi[3] * (x.y() - G.y()) - xi[4] * (x.x() - G.x());
          f.relative_zeta[Eigen::Index(3 * e + std::size_t(k))] = Complex(0.0, om / g) * (phi_inc + phi_d) - body;
        }
      }
    }
  }
  // T_ij = (a_i conj(b_j) + b_i conj(a_j)) / 4 for each product a b of the mean drift
  // (a = b: a_i conj(a_j) / 2), summed with the terms' weights.
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t i = 0; i < nw; ++i)
      for (std::size_t j = i; j < nw; ++j) {
        const FirstOrder& a = first[i][h];
        const FirstOrder& b = first[j][h];
        // Velocity: (rho / 2) |grad Phi|^2 -> rho/4 v_i . conj(v_j).
        const Eigen::VectorXcd speed2 = a.velocity.cwiseProduct(b.velocity.conjugate()).rowwise().sum();
        // Motion: rho X . grad Phi_t.
        const Eigen::VectorXcd motion =
            0.25 * (a.displacement.cwiseProduct(b.velocity_rate.conjugate()) +
                    a.velocity_rate.cwiseProduct(b.displacement.conjugate())).rowwise().sum();
        CVec6 t = panel_weight.transpose().cast<Complex>() * (0.25 * rho * speed2 + rho * motion);
        // Waterline: -rho g / 2 zeta_r^2 -> the edge weights times zeta_r,i conj(zeta_r,j) (the
        // weights carry -rho g / 4).
        if (!waterline.empty())
          t += edge_weight.transpose().cast<Complex>() * a.relative_zeta.cwiseProduct(b.relative_zeta.conjugate());
        // Rotation: alpha x F1 and alpha x M1.
        t.head<3>() += 0.25 * (cross(a.alpha, b.force.conjugate()) + cross(b.alpha.conjugate(), a.force));
        t.tail<3>() += 0.25 * (cross(a.alpha, b.moment.conjugate()) + cross(b.alpha.conjugate(), a.moment));
        // Hydrostatic: rho g A_w d (xi_4^2 + xi_5^2) / 2 at the centre of flotation.
        const Complex fz = 0.25 * layer * (a.roll * std::conj(b.roll) + a.pitch * std::conj(b.pitch));
        t[2] += fz;
        t.tail<3>() += cross((flotation - G).cast<Complex>(), Vec3c(0.0, 0.0, fz));
        q.values[h][i][j] = t;
        q.values[h][j][i] = t.conjugate();
      }
  // The diagonal is real by construction: drop the rounding of its imaginary part.
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t i = 0; i < nw; ++i) q.values[h][i][i] = q.values[h][i][i].real().cast<Complex>();
  return q;
}

DifferenceQtf solveDifferenceQtf(const TriangleMesh& hull, const BemOptions& o,
                                 const std::vector<std::vector<CVec6>>& motions) {
  validateBemOptions(o);
  std::vector<WaterlineSegment> waterline;
  const TriangleMesh wet = immersedMesh(hull, &waterline);
  BemSolver solver(PanelMesh::fromTriangles(wet, o.depth), o);
  if (o.lid) {
    // As solveHydroDatabase: null-field points spaced 1.5 median panel sizes.
    std::vector<double> sizes = solver.panels().size;
    std::nth_element(sizes.begin(), sizes.begin() + std::ptrdiff_t(sizes.size() / 2), sizes.end());
    solver.setLidPoints(lidPoints(waterline, 1.5 * sizes[sizes.size() / 2]));
  }
  return differenceQtf(solver, o.omega, o.heading, motions);
}

}  // namespace bhydro::bem
