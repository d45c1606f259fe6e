// The difference-frequency QTF by the panel solver (bhydro/bem_qtf.h).
#include "bhydro/bem_qtf.h"

#include <algorithm>
#include <cmath>

#include "bhydro/error.h"
#include "bhydro/wetted_surface.h"
#include "database_hooks.h"
#include "frequency_parallel.h"

namespace bhydro::bem {
namespace {

using Vec3c = Eigen::Vector3cd;

Vec3c cross(const Vec3c& a, const Vec3c& b) {  // not Eigen's, which conjugates complex operands
  return Vec3c(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

}  // namespace

// The first-order quantities of one frequency and heading that the near-field terms multiply
// (bem_near_field_drift.h, the same definitions), stacked so that each quadratic term of the
// mean drift becomes one column of a matrix product over pairs of frequencies.
struct DifferenceQtfBuilder::FirstOrder {
  // Rows [velocity; displacement; velocity rate; relative_zeta] (`left`) and [velocity; velocity
  // rate; displacement; relative_zeta] (`right`): 3N + 3N + 3N + 3E entries, the surface rows
  // component-major (x of every row, then y, then z; N rows: the panels, then the edge points of
  // the panels next to sharp edges, bem_edge_velocity.h), E the waterline edges (3 Simpson points
  // each). velocity grad Phi (incident + disturbance), displacement X = xi_t + alpha x (c - G),
  // velocity rate grad dPhi/dt = -i w grad Phi, relative_zeta the relative wave elevation.
  Eigen::VectorXcd left, right;
  Vec3c alpha = Vec3c::Zero(), force = Vec3c::Zero(), moment = Vec3c::Zero();  // rotation, F1, M1
  Complex roll = 0.0, pitch = 0.0;
};

DifferenceQtfBuilder::DifferenceQtfBuilder(const BemSolver& solver, const std::vector<double>& omega,
                                           const std::vector<double>& headings)
    : solver_(&solver),
      near_field_(std::make_unique<NearFieldDrift>(solver)),
      waterline_(waterlineEdges(solver.panels())),
      omega_(omega),
      headings_(headings),
      first_(omega.size(), std::vector<FirstOrder>(headings.size())) {
  const BemOptions& o = solver.options();
  const PanelMesh& p = solver.panels();
  // Surface rows: the panels (centroid rule; weight 0 on the panels next to sharp edges), then
  // the edge points that carry those (bem_edge_velocity.h), as NearFieldDrift integrates.
  const EdgeVelocity& edge = near_field_->gradient().edge();
  const Eigen::Index n = Eigen::Index(p.count() + edge.points().size()), ne = Eigen::Index(3 * waterline_.size());
  const double rho = o.density, g = o.gravity;
  const Vec3 G = o.reference_point;
  Eigen::MatrixXd n6(n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool panel = i < Eigen::Index(p.count());
    const EdgePoint* q = panel ? nullptr : &edge.points()[std::size_t(i) - p.count()];
    const Vec3& nn = panel ? p.normal[std::size_t(i)] : q->normal;
    const Vec3& x = panel ? p.centroid[std::size_t(i)] : q->position;
    const double a = panel ? (edge.isEdgePanel(std::size_t(i)) ? 0.0 : p.area[std::size_t(i)]) : q->weight;
    n6.row(i) << nn.transpose(), (x - G).cross(nn).transpose();
    n6.row(i) *= a;
  }
  // Weights of the stacked rows (FirstOrder) for each of the 6 force and moment components:
  // T_ij = sum_rows weight * left_i * conj(right_j), which is
  //   velocity   (rho / 2) |grad Phi|^2  -> rho/4 a_p n6_p v_i . conj(v_j),
  //   motion     rho X . grad Phi_t      -> rho/4 a_p n6_p (X_i . conj(R_j) + R_i . conj(X_j)),
  //   waterline  -rho g / 2 zeta_r^2     -> -rho g w_k / 4 [n; (x_k - G) x n] zeta_i conj(zeta_j)
  // (3 Simpson points per edge, exact for the products of the linear zeta_r).
  weight_.setZero(9 * n + ne, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::RowVectorXd w = 0.25 * rho * n6.row(i);
    for (Eigen::Index block = 0; block < 9; ++block) weight_.row(block * n + i) = w;
  }
  for (std::size_t e = 0; e < waterline_.size(); ++e) {
    const WaterlineEdge& w = waterline_[e];
    const double len = (w.b - w.a).norm();
    const Vec3 pts[3] = {w.a, 0.5 * (w.a + w.b), w.b};
    const double wts[3] = {len / 6.0, 4.0 * len / 6.0, len / 6.0};
    for (int k = 0; k < 3; ++k) {
      const double f = -0.25 * rho * g * wts[k];
      Vec6 row;
      row << f * w.normal, f * (pts[k] - G).cross(w.normal);
      weight_.row(9 * n + Eigen::Index(3 * e + std::size_t(k))) = row.transpose();
    }
  }
  // Hydrostatic term's layer (rho g A_w d) at the centre of flotation (NearFieldDrift's).
  flotation_ = Vec3::Zero();
  for (std::size_t i = 0; i < p.count(); ++i) flotation_ -= p.normal[i].z() * p.area[i] * p.centroid[i];
  if (near_field_->waterplaneArea() > 0) flotation_ /= near_field_->waterplaneArea();
  flotation_.z() = 0.0;
  layer_ = rho * g * near_field_->waterplaneArea() * (-G.z());
}

DifferenceQtfBuilder::~DifferenceQtfBuilder() = default;

const PanelGradient& DifferenceQtfBuilder::gradient() const { return near_field_->gradient(); }

void DifferenceQtfBuilder::add(std::size_t w, const FrequencyResult& r, const PanelVelocities& v,
                               const std::vector<CVec6>& motions) {
  const BemOptions& o = solver_->options();
  const PanelMesh& p = solver_->panels();
  const EdgeVelocity& edge = near_field_->gradient().edge();
  const std::size_t nh = headings_.size(), np = p.count(), n = np + edge.points().size();
  if (w >= omega_.size() || r.headings.size() != nh || motions.size() != nh)
    throw Error("bem QTF: frequency " + std::to_string(w) + " of " + std::to_string(omega_.size()) +
                " with one motion vector per heading (" + std::to_string(nh) + ") is needed");
  const double om = omega_[w], g = o.gravity;
  const Vec3 G = o.reference_point;
  const Eigen::Index N = Eigen::Index(n), ne = Eigen::Index(3 * waterline_.size());
  const Eigen::Matrix<Complex, 6, 6> Z = (-om * om * o.mass + o.extra_stiffness).cast<Complex>() +
                                         Complex(0.0, -om) * o.extra_damping.cast<Complex>();
  for (std::size_t h = 0; h < nh; ++h) {
    const CVec6& xi = motions[h];
    const CVec6 u = Complex(0.0, -om) * xi;
    FirstOrder& f = first_[w][h];
    Eigen::MatrixXcd vel_dist = v.diffraction[h];
    for (int j = 0; j < 6; ++j) vel_dist += u[j] * v.radiation[std::size_t(j)];
    // The surface rows' velocities: the panels', then the edge points' (the constructor's rows).
    Eigen::MatrixXcd velocity(N, 3);
    velocity.topRows(Eigen::Index(np)) = v.incident[h] + vel_dist;
    if (n > np) {
      if (v.edge_incident.size() <= h || v.edge_diffraction.size() <= h || v.edge_radiation.size() != 6)
        throw Error("bem QTF: the edge points' velocities are missing");
      Eigen::MatrixXcd at_points = v.edge_incident[h] + v.edge_diffraction[h];
      for (int j = 0; j < 6; ++j) at_points += u[j] * v.edge_radiation[std::size_t(j)];
      velocity.bottomRows(Eigen::Index(n - np)) = at_points;
    }
    f.alpha = xi.tail<3>();
    Eigen::MatrixXcd displacement(N, 3);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& x = i < np ? p.centroid[i] : edge.points()[i - np].position;
      displacement.row(Eigen::Index(i)) = (xi.head<3>() + cross(f.alpha, (x - G).cast<Complex>())).transpose();
    }
    const CVec6 F1 = Z * xi;
    f.force = F1.head<3>();
    f.moment = F1.tail<3>();
    f.roll = xi[3];
    f.pitch = xi[4];
    // zeta_r = (i w / g)(phi_I + phi_dist) - (xi_3 + xi_4 y - xi_5 x) at the waterline points, the
    // disturbance extrapolated from the panel's centroid with its gradient (NearFieldDrift).
    const Eigen::VectorXcd phi_dist = r.diffraction_potential.col(Eigen::Index(h)) + r.radiation_potential * u;
    const double cb = std::cos(headings_[h]), sb = std::sin(headings_[h]), K = r.wavenumber;
    Eigen::VectorXcd zeta(ne);
    for (std::size_t e = 0; e < waterline_.size(); ++e) {
      const WaterlineEdge& edge = waterline_[e];
      const Vec3 pts[3] = {edge.a, 0.5 * (edge.a + edge.b), edge.b};
      const std::size_t i = edge.panel;
      for (int k = 0; k < 3; ++k) {
        const Vec3& x = pts[k];
        const Complex phi_inc = Complex(0.0, -g / om) * std::exp(Complex(0.0, K * (x.x() * cb + x.y() * sb)));
        const Vec3c d = (x - p.centroid[i]).cast<Complex>();
        const Complex phi_d = phi_dist[Eigen::Index(i)] + (vel_dist.row(Eigen::Index(i)) * d)(0, 0);
        const Complex body = xi[2] + xi[3] * (x.y() - G.y()) - xi[4] * (x.x() - G.x());
        zeta[Eigen::Index(3 * e + std::size_t(k))] = Complex(0.0, om / g) * (phi_inc + phi_d) - body;
      }
    }
    const Eigen::MatrixXcd rate = Complex(0.0, -om) * velocity;
    auto stack = [&](const Eigen::MatrixXcd& second, const Eigen::MatrixXcd& third) {
      Eigen::VectorXcd s(9 * N + ne);
      for (Eigen::Index c = 0; c < 3; ++c) {
        s.segment(c * N, N) = velocity.col(c);
        s.segment(3 * N + c * N, N) = second.col(c);
        s.segment(6 * N + c * N, N) = third.col(c);
      }
      s.tail(ne) = zeta;
      return s;
    };
    f.left = stack(displacement, rate);
    f.right = stack(rate, displacement);
  }
}

DifferenceQtf DifferenceQtfBuilder::finish() const {
  const BemOptions& o = solver_->options();
  const std::size_t nw = omega_.size(), nh = headings_.size();
  DifferenceQtf q = emptyDifferenceQtf(omega_, headings_);
  q.source = "bhydro bem --qtf (" + o.source + ")";
  q.density = o.density;
  q.gravity = o.gravity;
  q.reference_point = o.reference_point;
  q.validate();
  const Vec3 G = o.reference_point;
  const Eigen::Index rows = weight_.rows();
  // T_ij = (a_i conj(b_j) + b_i conj(a_j)) / 4 for each product a b of the mean drift
  // (a = b: a_i conj(a_j) / 2): the panel and waterline terms as six matrix products over all
  // pairs at once, (weight_k .* left)^T conj(right), one per heading and component, on all threads.
  std::vector<Eigen::MatrixXcd> left(nh, Eigen::MatrixXcd(rows, Eigen::Index(nw)));
  std::vector<Eigen::MatrixXcd> right_conj(nh, Eigen::MatrixXcd(rows, Eigen::Index(nw)));
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t w = 0; w < nw; ++w) {
      left[h].col(Eigen::Index(w)) = first_[w][h].left;
      right_conj[h].col(Eigen::Index(w)) = first_[w][h].right.conjugate();
    }
  std::vector<Eigen::MatrixXcd> sums(6 * nh);
  detail::forEachFrequency(6 * nh, detail::concurrentFrequencies(6 * nh, 0), [&](std::size_t task) {
    const std::size_t h = task / 6;
    const Eigen::Index k = Eigen::Index(task % 6);
    const Eigen::MatrixXcd weighted = left[h].array().colwise() * weight_.col(k).cast<Complex>().array();
    sums[task].noalias() = weighted.transpose() * right_conj[h];
  });
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t i = 0; i < nw; ++i)
      for (std::size_t j = i; j < nw; ++j) {
        const FirstOrder& a = first_[i][h];
        const FirstOrder& b = first_[j][h];
        CVec6 t;
        for (int k = 0; k < 6; ++k) t[k] = sums[6 * h + std::size_t(k)](Eigen::Index(i), Eigen::Index(j));
        // Rotation: alpha x F1 and alpha x M1.
        t.head<3>() += 0.25 * (cross(a.alpha, b.force.conjugate()) + cross(b.alpha.conjugate(), a.force));
        t.tail<3>() += 0.25 * (cross(a.alpha, b.moment.conjugate()) + cross(b.alpha.conjugate(), a.moment));
        // Hydrostatic: rho g A_w d (xi_4^2 + xi_5^2) / 2 at the centre of flotation.
        const Complex fz = 0.25 * layer_ * (a.roll * std::conj(b.roll) + a.pitch * std::conj(b.pitch));
        t[2] += fz;
        t.tail<3>() += cross((flotation_ - G).cast<Complex>(), Vec3c(0.0, 0.0, fz));
        // The diagonal is real by construction: drop the rounding of its imaginary part.
        if (i == j) t = t.real().cast<Complex>();
        q.values[h][i][j] = t;
        q.values[h][j][i] = t.conjugate();
      }
  return q;
}

DifferenceQtf differenceQtf(const BemSolver& solver, const std::vector<double>& omega,
                            const std::vector<double>& headings, const std::vector<std::vector<CVec6>>& motions) {
  const std::size_t nw = omega.size(), nh = headings.size();
  if (!motions.empty()) {
    bool ok = motions.size() == nh;
    for (const auto& m : motions) ok = ok && m.size() == nw;
    if (!ok) throw Error("bem QTF: motions must be [" + std::to_string(nh) + " headings][" + std::to_string(nw) + " frequencies]");
  }
  emptyDifferenceQtf(omega, headings).validate();  // the grid's errors before any solve
  DifferenceQtfBuilder builder(solver, omega, headings);
  // Each frequency is solved once and writes only its own slot: frequencies in parallel as
  // solveHydroDatabase does (frequency_parallel.h), one after the other on the reference path.
  if (!solver.options().reference_path) solver.prepareAssembly();
  const std::size_t threads =
      solver.options().reference_path ? 1 : detail::concurrentFrequencies(nw, solver.panels().count());
  detail::forEachFrequency(nw, threads, [&](std::size_t w) {
    const FrequencyResult r = solver.solveFrequency(omega[w], headings);
    std::vector<CVec6> xi(nh, CVec6::Zero());
    if (!motions.empty())
      for (std::size_t h = 0; h < nh; ++h) xi[h] = motions[h][w];
    builder.add(w, r, panelVelocities(solver, builder.gradient(), r), xi);
  });
  return builder.finish();
}

namespace {

BemSolver databaseSolver(const TriangleMesh& hull, const BemOptions& o) {
  std::vector<WaterlineSegment> waterline;
  const TriangleMesh wet = immersedMesh(hull, &waterline);
  BemSolver solver(PanelMesh::fromTriangles(wet, o.depth), o);
  if (o.lid) {
    // As solveHydroDatabase: null-field points spaced 1.5 median panel sizes.
    std::vector<double> sizes = solver.panels().size;
    std::nth_element(sizes.begin(), sizes.begin() + std::ptrdiff_t(sizes.size() / 2), sizes.end());
    solver.setLidPoints(lidPoints(waterline, 1.5 * sizes[sizes.size() / 2]));
  }
  return solver;
}

}  // namespace

DifferenceQtf solveDifferenceQtf(const TriangleMesh& hull, const BemOptions& o,
                                 const std::vector<std::vector<CVec6>>& motions) {
  validateBemOptions(o);
  const BemSolver solver = databaseSolver(hull, o);
  return differenceQtf(solver, o.omega, o.heading, motions);
}

HydroDatabase solveHydroDatabaseWithQtf(const TriangleMesh& hull, const BemOptions& o, DifferenceQtf& qtf) {
  emptyDifferenceQtf(o.omega, o.heading).validate();
  std::unique_ptr<DifferenceQtfBuilder> builder;
  detail::DatabaseHooks hooks;
  hooks.prepared = [&](const BemSolver& solver) {
    builder = std::make_unique<DifferenceQtfBuilder>(solver, o.omega, o.heading);
  };
  hooks.frequency = [&](std::size_t w, const FrequencyResult& r, const PanelVelocities& v,
                        const std::vector<CVec6>& xi) { builder->add(w, r, v, xi); };
  hooks.finished = [&] { qtf = builder->finish(); };
  return detail::solveHydroDatabase(hull, o, nullptr, hooks);
}

}  // namespace bhydro::bem
