// Fluid velocity on the panels of the constant-panel solver: normal component from the body
// boundary condition, tangential component by a least-squares fit of the centroid potentials in
// each panel's tangent plane (docs/theory-bem.md, sec. 8.1).
#include "bhydro/bem_panel_velocities.h"
#include "bhydro/waves.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace bhydro::bem {
namespace {

// Vertices of the panel list welded by position (PanelMesh keeps positions, not indices): the
// key is the position rounded to a grid far finer than any panel.
std::vector<std::array<std::size_t, 3>> weldVertices(const PanelMesh& m, std::size_t& vertex_count) {
  double scale = 0.0;
  for (double s : m.size) scale = std::max(scale, s);
  const double q = 1e-7 * std::max(scale, 1e-9);
  std::map<std::tuple<long long, long long, long long>, std::size_t> index;
  std::vector<std::array<std::size_t, 3>> tri(m.count());
  for (std::size_t i = 0; i < m.count(); ++i)
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = m.vertices[i][k];
      const auto key = std::make_tuple(std::llround(p.x() / q), std::llround(p.y() / q), std::llround(p.z() / q));
      const auto it = index.emplace(key, index.size()).first;
      tri[i][k] = it->second;
    }
  vertex_count = index.size();
  return tri;
}

// Orthonormal tangent basis of a plane of unit normal n.
void tangentBasis(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = n.cross(a).normalized();
  t2 = n.cross(t1);
}

}  // namespace

PanelGradient::PanelGradient(const PanelMesh& panels, double max_normal_angle) : panels_(&panels) {
  const std::size_t n = panels.count();
  std::size_t nv = 0;
  const auto tri = weldVertices(panels, nv);
  std::vector<std::vector<std::size_t>> at_vertex(nv);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t v : tri[i]) at_vertex[v].push_back(i);
  const double cos_max = std::cos(max_normal_angle);
  stencil_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> nb;
    for (std::size_t v : tri[i])
      for (std::size_t j : at_vertex[v])
        if (j != i && panels.normal[j].dot(panels.normal[i]) >= cos_max) nb.push_back(j);
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    const Vec3& ni = panels.normal[i];
    const Vec3& xi = panels.centroid[i];
    Vec3 t1, t2;
    tangentBasis(ni, t1, t2);
    // Weighted least squares: rows sqrt(w_j) [a, b, a^2/2, a b, b^2/2], w_j = 1/|d_j|^2.
    const Eigen::Index m = Eigen::Index(nb.size());
    auto solveFit = [&](int unknowns, Eigen::MatrixXd& pinv) {
      if (m < unknowns) return false;
      Eigen::MatrixXd A(m, unknowns);
      for (Eigen::Index r = 0; r < m; ++r) {
        const Vec3 d = panels.centroid[nb[std::size_t(r)]] - xi;
        const double a = d.dot(t1), b = d.dot(t2);
        const double w = 1.0 / std::max(a * a + b * b, 1e-300);
        const double sw = std::sqrt(w);
        A(r, 0) = sw * a;
        A(r, 1) = sw * b;
        if (unknowns == 5) {
          A(r, 2) = sw * 0.5 * a * a;
          A(r, 3) = sw * a * b;
          A(r, 4) = sw * 0.5 * b * b;
        }
      }
      // Columns scaled to unit norm so that the rank test does not depend on the panel size.
      Eigen::VectorXd scale = A.colwise().norm().transpose();
      for (int c = 0; c < unknowns; ++c) {
        if (!(scale[c] > 0)) return false;
        A.col(c) /= scale[c];
      }
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
      const Eigen::VectorXd s = svd.singularValues();
      if (s[unknowns - 1] < 1e-3 * s[0]) return false;
      // pinv = diag(1/scale) V S^-1 U^T, then the row weights sqrt(w_j).
      pinv = svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
      for (int c = 0; c < unknowns; ++c) pinv.row(c) /= scale[c];
      for (Eigen::Index r = 0; r < m; ++r) {
        const Vec3 d = panels.centroid[nb[std::size_t(r)]] - xi;
        const double a = d.dot(t1), b = d.dot(t2);
        pinv.col(r) *= 1.0 / std::sqrt(std::max(a * a + b * b, 1e-300));
      }
      return true;
    };
    Eigen::MatrixXd pinv;
    // The quadratic fit needs a few more neighbours than unknowns to average the error out.
    bool ok = m >= 7 && solveFit(5, pinv);
    if (!ok) {
      ++linear_fits_;
      ok = solveFit(2, pinv);
    }
    if (!ok) continue;  // isolated panel: tangential velocity left at zero
    for (Eigen::Index r = 0; r < m; ++r) {
      const std::size_t j = nb[std::size_t(r)];
      stencil_[i].push_back({j, pinv(0, r) * t1 + pinv(1, r) * t2, (panels.centroid[j] - xi).dot(ni)});
    }
  }
  edge_ = EdgeVelocity(panels, tri, at_vertex, max_normal_angle);
}

std::vector<Eigen::MatrixXcd> PanelGradient::velocity(const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& vn) const {
  const std::size_t n = panels_->count();
  const Eigen::Index cols = phi.cols();
  std::vector<Eigen::MatrixXcd> out(std::size_t(cols), Eigen::MatrixXcd::Zero(Eigen::Index(n), 3));
  for (Eigen::Index k = 0; k < cols; ++k) {
    Eigen::MatrixXcd& v = out[std::size_t(k)];
    for (std::size_t i = 0; i < n; ++i) {
      const Complex pi = phi(Eigen::Index(i), k), vi = vn(Eigen::Index(i), k);
      Eigen::Vector3cd g = vi * panels_->normal[i].cast<Complex>();
      for (const Term& t : stencil_[i]) g += (phi(Eigen::Index(t.panel), k) - pi - vi * t.dn) * t.c.cast<Complex>();
      v.row(Eigen::Index(i)) = g.transpose();
    }
  }
  return out;
}

Eigen::MatrixXcd PanelGradient::velocity(const Eigen::VectorXcd& phi, const Eigen::VectorXcd& vn) const {
  return velocity(Eigen::MatrixXcd(phi), Eigen::MatrixXcd(vn)).front();
}

Eigen::MatrixXcd incidentVelocityAt(const BemSolver& solver, double omega, double heading, const std::vector<Vec3>& points) {
  const double g = solver.options().gravity, h = solver.options().depth;
  const bool finite = std::isfinite(h);
  // phi_I = -(i g / w) f(z) e^{i k (x cos b + y sin b)}, f = e^{Kz} in deep water and
  // cosh k(z + h) / cosh kh in finite depth (BemSolver::incidentPotential);
  // grad phi_I = phi_I (i k cos b, i k sin b, k tanh k(z + h)), k = K = w^2 / g in deep water
  // (tanh -> 1) and k tanh kh = K in finite depth.
  const double k = finite ? solveDispersion(omega, h, g) : omega * omega / g;
  const double cb = std::cos(heading), sb = std::sin(heading);
  const Complex ikc(0.0, k * cb), iks(0.0, k * sb);
  Eigen::MatrixXcd v(Eigen::Index(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& c = points[i];
    const double f = finite ? std::exp(k * c.z()) * (1.0 + std::exp(-2.0 * k * (c.z() + h))) / (1.0 + std::exp(-2.0 * k * h))
                            : std::exp(k * c.z());
    const Complex phi = Complex(0.0, -g / omega) * f * std::exp(Complex(0.0, k * (c.x() * cb + c.y() * sb)));
    const double kz = finite ? k * std::tanh(k * (c.z() + h)) : k;
    v.row(Eigen::Index(i)) << phi * ikc, phi * iks, phi * kz;
  }
  return v;
}

Eigen::MatrixXcd incidentVelocity(const BemSolver& solver, double omega, double heading) {
  return incidentVelocityAt(solver, omega, heading, solver.panels().centroid);
}

PanelVelocities panelVelocities(const BemSolver& solver, const PanelGradient& gradient, const FrequencyResult& r) {
  PanelVelocities out;
  out.omega = r.omega;
  const Eigen::MatrixXcd n6 = solver.generalisedNormals().cast<Complex>();
  out.radiation = gradient.velocity(r.radiation_potential, n6);
  const std::size_t nh = r.headings.size();
  Eigen::MatrixXcd vn(r.diffraction_potential.rows(), Eigen::Index(nh));
  for (std::size_t h = 0; h < nh; ++h) {
    // dphi_D/dn = -dphi_I/dn on the hull.
    vn.col(Eigen::Index(h)) = -solver.incidentNormalVelocity(r.omega, r.headings[h]);
    out.incident.push_back(incidentVelocity(solver, r.omega, r.headings[h]));
  }
  if (nh > 0) out.diffraction = gradient.velocity(r.diffraction_potential, vn);
  const EdgeVelocity& edge = gradient.edge();
  if (!edge.points().empty()) {
    out.edge_radiation = edge.velocity(r.radiation_potential, n6);
    if (nh > 0) out.edge_diffraction = edge.velocity(r.diffraction_potential, vn);
    std::vector<Vec3> at;
    for (const EdgePoint& q : edge.points()) at.push_back(q.position);
    for (std::size_t h = 0; h < nh; ++h) out.edge_incident.push_back(incidentVelocityAt(solver, r.omega, r.headings[h], at));
  }
  return out;
}

PanelPressures panelPressures(const BemSolver& solver, const FrequencyResult& r) {
  // p = -rho dPhi/dt with Phi = Re{phi e^{-i w t}}: amplitude i w rho phi (docs/theory-bem.md, sec. 1).
  const Complex f(0.0, r.omega * solver.options().density);
  PanelPressures p;
  p.radiation = f * r.radiation_potential;
  p.diffraction = f * r.diffraction_potential;
  p.incident.resize(r.diffraction_potential.rows(), Eigen::Index(r.headings.size()));
  for (std::size_t h = 0; h < r.headings.size(); ++h)
    p.incident.col(Eigen::Index(h)) = f * solver.incidentPotential(r.omega, r.headings[h]);
  return p;
}

}  // namespace bhydro::bem
