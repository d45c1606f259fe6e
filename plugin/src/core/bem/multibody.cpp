// Several bodies in one panel solve (bhydro/bem_multibody.h).
#include "bhydro/bem_multibody.h"

#include <Eigen/Dense>
#include <memory>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/bem_near_field_drift.h"
#include "bhydro/error.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/radiation_kernel.h"
#include "bhydro/waves.h"

namespace bhydro::bem {
namespace {

// The incident wave's phase factor at `origin` relative to the world's origin, per heading and
// frequency: exp(-i k (x_o cos b + y_o sin b)) (docs/conventions.md: the wave reaches `origin`
// with phase -k (x_o cos b + y_o sin b)). A force per unit amplitude referred to the world's
// origin times it is referred to `origin`; times its conjugate, back.
std::vector<std::vector<Complex>> incidentPhase(const std::vector<double>& omega, const std::vector<double>& heading,
                                                double depth, double gravity, const Vec3& origin) {
  std::vector<std::vector<Complex>> phase(heading.size(), std::vector<Complex>(omega.size(), 1.0));
  if (origin.x() == 0.0 && origin.y() == 0.0) return phase;
  for (std::size_t w = 0; w < omega.size(); ++w) {
    const double k = std::isfinite(depth) ? solveDispersion(omega[w], depth, gravity) : omega[w] * omega[w] / gravity;
    for (std::size_t h = 0; h < heading.size(); ++h)
      phase[h][w] = std::polar(1.0, -k * (origin.x() * std::cos(heading[h]) + origin.y() * std::sin(heading[h])));
  }
  return phase;
}

template <typename Table>
Table shifted(const Table& table, const std::vector<std::vector<Complex>>& shift) {
  Table out = table;
  for (std::size_t h = 0; h < out.size(); ++h)
    for (std::size_t w = 0; w < out[h].size(); ++w) out[h][w] *= shift[h][w];
  return out;
}

void append(PanelMesh& all, const PanelMesh& one) {
  all.vertices.insert(all.vertices.end(), one.vertices.begin(), one.vertices.end());
  all.centroid.insert(all.centroid.end(), one.centroid.begin(), one.centroid.end());
  all.normal.insert(all.normal.end(), one.normal.begin(), one.normal.end());
  all.area.insert(all.area.end(), one.area.begin(), one.area.end());
  all.size.insert(all.size.end(), one.size.begin(), one.size.end());
}

double medianSize(std::vector<double> sizes) {
  std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
  return sizes[sizes.size() / 2];
}

// One body's hull alone, for its near-field drift in the joint solution: its own panels, its
// reference point and mass (the panel solve itself is the joint one: this solver only supplies
// the incident wave, the generalised normals and the options on these panels).
struct BodyDrift {
  std::unique_ptr<BemSolver> solver;
  std::unique_ptr<NearFieldDrift> near_field;
};

BodyDrift bodyDrift(PanelMesh panels, const MultiBodyHull& body, const BemOptions& o) {
  BemOptions own = o;
  own.reference_point = body.reference_point;
  own.mass = body.mass;
  own.extra_stiffness = own.extra_damping = Mat6::Zero();
  own.use_symmetry = false;
  own.solver = BemLinearSolver::dense;
  own.lid = false;
  BodyDrift d;
  d.solver = std::make_unique<BemSolver>(std::move(panels), own);
  d.near_field = std::make_unique<NearFieldDrift>(*d.solver);
  return d;
}

}  // namespace

MultiBodyBemResult solveMultiBody(const std::vector<MultiBodyHull>& bodies, const BemOptions& o) {
  validateBemOptions(o);
  if (bodies.empty()) throw Error("bem: no bodies to solve");
  const std::size_t nb = bodies.size(), m = 6 * nb;
  MultiBodyBemResult r;
  r.density = o.density;
  r.gravity = o.gravity;
  r.depth = o.depth;
  r.omega = o.omega;
  r.heading = o.heading;
  r.hydrostatic_stiffness = Eigen::MatrixXd::Zero(Eigen::Index(m), Eigen::Index(m));
  r.mass = Eigen::MatrixXd::Zero(Eigen::Index(m), Eigen::Index(m));
  PanelMesh all;
  std::vector<std::size_t> first(nb + 1, 0);  // panels of body b: [first[b], first[b + 1])
  std::vector<Vec3> lid;
  std::vector<BodyDrift> drift;  // per body, with BemOptions::drift
  const bool with_drift = o.drift && !o.heading.empty();
  bool every_mass = true;
  for (std::size_t b = 0; b < nb; ++b) {
    const MultiBodyHull& body = bodies[b];
    const std::string where = "bem: body " + std::to_string(b + 1) + " ('" + body.name + "')";
    PanelMesh one;
    std::vector<WaterlineSegment> waterline;
    try {
      one = PanelMesh::fromTriangles(immersedMesh(body.hull, &waterline), o.depth);
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    if (one.count() == 0) throw Error(where + " has no immersed panel");
    if (o.lid) {
      const std::vector<Vec3> points = lidPoints(waterline, 1.5 * medianSize(one.size));
      lid.insert(lid.end(), points.begin(), points.end());
    }
    append(all, one);
    first[b + 1] = all.count();
    if (with_drift) drift.push_back(bodyDrift(one, body, o));
    const Hydrostatics hs = computeHydrostatics(body.hull, body.reference_point, o.density, o.gravity);
    r.hydrostatic_stiffness.block<6, 6>(Eigen::Index(6 * b), Eigen::Index(6 * b)) = hs.stiffness;
    r.mass.block<6, 6>(Eigen::Index(6 * b), Eigen::Index(6 * b)) = body.mass;
    every_mass &= !body.mass.isZero();
    r.volume.push_back(hs.volume);
    r.center_of_buoyancy.push_back(hs.center_of_buoyancy);
    r.names.push_back(body.name);
    r.reference_points.push_back(body.reference_point);
  }
  BemSolver solver(all, o);
  solver.setLidPoints(lid);
  const std::size_t n = all.count();
  // Generalised normals of the 6B modes: body b's n_j (rotations about its reference point) on
  // its own panels, zero on the others'.
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(Eigen::Index(n), Eigen::Index(m));
  for (std::size_t b = 0; b < nb; ++b)
    for (std::size_t i = first[b]; i < first[b + 1]; ++i) {
      const Vec3& nn = all.normal[i];
      const Vec3 rn = (all.centroid[i] - bodies[b].reference_point).cross(nn);
      normals.block<1, 6>(Eigen::Index(i), Eigen::Index(6 * b)) << nn.x(), nn.y(), nn.z(), rn.x(), rn.y(), rn.z();
    }
  Eigen::MatrixXd na = normals;
  for (std::size_t i = 0; i < n; ++i) na.row(Eigen::Index(i)) *= all.area[i];
  const Eigen::MatrixXcd nac = na.transpose().cast<Complex>();
  const double rho = o.density;
  if (o.compute_limits) {
    // A(inf) (and A(0) in deep water) of the system: -rho int phi_j n_i dS with the limit kernels.
    r.added_mass_inf = -rho * (na.transpose() * solver.solveLimitPotentials(-1.0, normals));
    r.has_added_mass_inf = true;
    if (!std::isfinite(o.depth)) {
      r.added_mass_zero = -rho * (na.transpose() * solver.solveLimitPotentials(1.0, normals));
      r.has_added_mass_zero = true;
    }
  }
  const std::size_t nh = o.heading.size(), nw = o.omega.size();
  r.froude_krylov.assign(nh, std::vector<Eigen::VectorXcd>(nw));
  r.diffraction = r.excitation = r.haskind = r.froude_krylov;
  if (every_mass) r.rao.assign(nh, std::vector<Eigen::VectorXcd>(nw));
  if (with_drift) {
    r.drift_near_field.assign(nh, std::vector<Eigen::VectorXd>(nw, Eigen::VectorXd::Zero(Eigen::Index(m))));
    r.drift_far_field_group.assign(nh, std::vector<Eigen::Vector2d>(nw, Eigen::Vector2d::Zero()));
  }
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(Eigen::Index(m), Eigen::Index(m));
  for (std::size_t w = 0; w < nw; ++w) {
    const double omega = o.omega[w];
    Eigen::MatrixXcd vn(Eigen::Index(n), Eigen::Index(m + nh));
    vn.leftCols(Eigen::Index(m)) = normals.cast<Complex>();
    std::vector<Eigen::VectorXcd> phi_i(nh), dphi_i(nh);
    for (std::size_t h = 0; h < nh; ++h) {
      phi_i[h] = solver.incidentPotential(omega, o.heading[h]);
      dphi_i[h] = solver.incidentNormalVelocity(omega, o.heading[h]);
      vn.col(Eigen::Index(m + h)) = -dphi_i[h];  // diffraction: dphi_D/dn = -dphi_I/dn on every body
    }
    const Eigen::MatrixXcd phi = solver.solvePotentials(omega, vn);
    const Eigen::MatrixXcd radiation = phi.leftCols(Eigen::Index(m));
    // A_ij + i B_ij / w = -rho int phi_j n_i dS (Newman 1977, eq. 6.150), over all bodies.
    const Eigen::MatrixXcd F = -rho * (nac * radiation);
    r.added_mass.push_back(F.real());
    r.damping.push_back(omega * F.imag());
    const Complex iwr(0.0, omega * rho);
    for (std::size_t h = 0; h < nh; ++h) {
      r.froude_krylov[h][w] = -iwr * (nac * phi_i[h]);
      r.diffraction[h][w] = -iwr * (nac * phi.col(Eigen::Index(m + h)));
      r.excitation[h][w] = r.froude_krylov[h][w] + r.diffraction[h][w];
      // Haskind: X_j = -i w rho int (phi_I n_j - phi_j dphi_I/dn) dS over the whole boundary.
      Eigen::VectorXcd x = Eigen::VectorXcd::Zero(Eigen::Index(m));
      for (std::size_t j = 0; j < m; ++j) {
        Complex s = 0.0;
        for (std::size_t i = 0; i < n; ++i)
          s += all.area[i] * (phi_i[h][Eigen::Index(i)] * normals(Eigen::Index(i), Eigen::Index(j)) -
                              radiation(Eigen::Index(i), Eigen::Index(j)) * dphi_i[h][Eigen::Index(i)]);
        x[Eigen::Index(j)] = -iwr * s;
      }
      r.haskind[h][w] = x;
      if (every_mass) r.rao[h][w] = solveCoupledMotion(r, w, h, zero, zero);
    }
    if (!with_drift) continue;
    // Mean drift in the total first-order field of the joint solve, the bodies moving with their
    // coupled RAOs (fixed without masses): u = -i w xi, the velocities of all 6B modes.
    FrequencyResult joint;
    joint.omega = omega;
    joint.wavenumber = std::isfinite(o.depth) ? solveDispersion(omega, o.depth, o.gravity) : omega * omega / o.gravity;
    joint.headings = o.heading;
    Eigen::MatrixXcd u = Eigen::MatrixXcd::Zero(Eigen::Index(m), Eigen::Index(nh));
    if (every_mass)
      for (std::size_t h = 0; h < nh; ++h) u.col(Eigen::Index(h)) = Complex(0.0, -omega) * r.rao[h][w];
    // Far field of the group (Maruo; docs/theory-bem.md, sec. 6): the Kochin function of the
    // whole disturbance, phi_D + sum_j u_j phi_j, dphi/dn = -dphi_I/dn + sum_j u_j n_j, over
    // every body's panels.
    const Eigen::MatrixXcd phi_d = phi.rightCols(Eigen::Index(nh)) + radiation * u;
    Eigen::MatrixXcd vn_d = normals.cast<Complex>() * u;
    for (std::size_t h = 0; h < nh; ++h) vn_d.col(Eigen::Index(h)) -= dphi_i[h];
    const std::vector<Eigen::Vector2d> far = solver.farFieldDrift(joint, phi_d, vn_d);
    for (std::size_t h = 0; h < nh; ++h) r.drift_far_field_group[h][w] = far[h];
    // Near field on each body's hull (Pinkster 1980; bem_near_field_drift.h) with body b's own
    // six modes as its radiation and everything else on its panels (the diffraction and the
    // other bodies' radiation, whose normal velocity on b is zero) as the diffraction potential.
    for (std::size_t b = 0; b < nb; ++b) {
      const Eigen::Index at = Eigen::Index(first[b]), count = Eigen::Index(first[b + 1] - first[b]);
      const Eigen::Index own = Eigen::Index(6 * b);
      FrequencyResult mine = joint;
      mine.radiation_potential = radiation.block(at, own, count, 6);
      Eigen::MatrixXcd u_others = u;
      u_others.middleRows(own, 6).setZero();
      mine.diffraction_potential = phi.block(at, Eigen::Index(m), count, Eigen::Index(nh)) + radiation.middleRows(at, count) * u_others;
      const BodyDrift& d = drift[b];
      const PanelVelocities vel = panelVelocities(*d.solver, d.near_field->gradient(), mine);
      for (std::size_t h = 0; h < nh; ++h) {
        const CVec6 xi = every_mass ? CVec6(r.rao[h][w].segment<6>(own)) : CVec6::Zero();
        // F1 = M x'' on a free body (its fluid force: no external force in the joint solve).
        const CVec6 f1 = (-omega * omega * bodies[b].mass).cast<Complex>() * xi;
        r.drift_near_field[h][w].segment<6>(own) = d.near_field->drift(mine, vel, h, xi, f1).total();
      }
    }
  }
  return r;
}

Eigen::VectorXcd solveCoupledMotion(const MultiBodyBemResult& r, std::size_t w, std::size_t h,
                                    const Eigen::MatrixXd& extra_stiffness, const Eigen::MatrixXd& extra_damping) {
  const double om = r.omega.at(w);
  const Eigen::MatrixXcd Z = (-om * om * (r.mass + r.added_mass.at(w)) + r.hydrostatic_stiffness + extra_stiffness)
                                 .cast<Complex>() +
                             Complex(0.0, -om) * (r.damping.at(w) + extra_damping).cast<Complex>();
  return Z.fullPivLu().solve(r.excitation.at(h).at(w));
}

HydroDatabase bodyDatabase(const MultiBodyBemResult& r, std::size_t b, const Vec3& origin) {
  if (b >= r.bodyCount()) throw Error("bem: multi-body result has no body " + std::to_string(b + 1));
  HydroDatabase db;
  db.source = "bhydro bem, body " + std::to_string(b + 1) + " ('" + r.names[b] + "') of " +
              std::to_string(r.bodyCount()) + " solved together";
  db.density = r.density;
  db.gravity = r.gravity;
  db.depth = r.depth;
  db.reference_point = r.reference_points[b] - origin;
  db.omega = r.omega;
  db.heading = r.heading;
  for (std::size_t w = 0; w < r.omega.size(); ++w) {
    db.added_mass.push_back(r.block(r.added_mass[w], b, b));
    db.damping.push_back(r.block(r.damping[w], b, b));
  }
  db.has_added_mass_inf = r.has_added_mass_inf;
  if (r.has_added_mass_inf) db.added_mass_inf = r.block(r.added_mass_inf, b, b);
  db.has_added_mass_zero = r.has_added_mass_zero;
  if (r.has_added_mass_zero) db.added_mass_zero = r.block(r.added_mass_zero, b, b);
  const Eigen::Index at = Eigen::Index(6 * b);
  const std::size_t nh = r.heading.size(), nw = r.omega.size();
  // A table a file did not hold (e.g. Froude-Krylov and diffraction apart) stays empty.
  auto table = [&](const std::vector<std::vector<Eigen::VectorXcd>>& in) { return in.empty() ? 0 : nh; };
  db.excitation.assign(table(r.excitation), std::vector<CVec6>(nw));
  db.froude_krylov.assign(table(r.froude_krylov), std::vector<CVec6>(nw));
  db.diffraction.assign(table(r.diffraction), std::vector<CVec6>(nw));
  db.rao.assign(table(r.rao), std::vector<CVec6>(nw));
  db.drift_near_field.assign(r.drift_near_field.empty() ? 0 : nh, std::vector<Vec6>(nw));
  const auto phase = incidentPhase(r.omega, r.heading, r.depth, r.gravity, origin);
  for (std::size_t w = 0; w < nw; ++w) {
    for (std::size_t h = 0; h < nh; ++h) {
      const Complex shift = phase[h][w];
      if (!db.excitation.empty()) db.excitation[h][w] = shift * r.excitation[h][w].segment<6>(at);
      if (!db.froude_krylov.empty()) db.froude_krylov[h][w] = shift * r.froude_krylov[h][w].segment<6>(at);
      if (!db.diffraction.empty()) db.diffraction[h][w] = shift * r.diffraction[h][w].segment<6>(at);
      if (!db.rao.empty()) db.rao[h][w] = shift * r.rao[h][w].segment<6>(at);
      if (!db.drift_near_field.empty()) db.drift_near_field[h][w] = r.drift_near_field[h][w].segment<6>(at);  // no phase
    }
  }
  db.hydrostatic_stiffness = r.block(r.hydrostatic_stiffness, b, b);
  db.volume = r.volume[b];
  if (b < r.center_of_buoyancy.size()) db.center_of_buoyancy = r.center_of_buoyancy[b] - origin;
  db.mass_matrix = r.block(r.mass, b, b);
  return db;
}

std::vector<Mat6> dampingBlocks(const MultiBodyBemResult& r, std::size_t a, std::size_t b) {
  std::vector<Mat6> out;
  for (const auto& d : r.damping) out.push_back(r.block(d, a, b));
  return out;
}

Eigen::MatrixXd relativeDofMatrix(std::size_t bodies, std::size_t a, std::size_t b, int dof, double value) {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(Eigen::Index(6 * bodies), Eigen::Index(6 * bodies));
  const Eigen::Index ia = Eigen::Index(6 * a + std::size_t(dof)), ib = Eigen::Index(6 * b + std::size_t(dof));
  k(ia, ia) += value;
  k(ib, ib) += value;
  k(ia, ib) -= value;
  k(ib, ia) -= value;
  return k;
}

// A joint solution as a multi-body database and back.
MultiBodyDatabase toDatabase(const MultiBodyBemResult& r, const std::string& source) {
  MultiBodyDatabase db;
  db.source = source;
  db.density = r.density;
  db.gravity = r.gravity;
  db.depth = r.depth;
  for (std::size_t b = 0; b < r.bodyCount(); ++b) {
    MultiBodyDatabase::Body body;
    body.name = r.names[b];
    body.reference_point = r.reference_points[b];
    body.cg = r.reference_points[b];
    body.volume = b < r.volume.size() ? r.volume[b] : 0.0;
    if (b < r.center_of_buoyancy.size()) body.center_of_buoyancy = r.center_of_buoyancy[b];
    if (r.hydrostatic_stiffness.size()) body.hydrostatic_stiffness = r.block(r.hydrostatic_stiffness, b, b);
    if (r.mass.size()) body.mass_matrix = r.block(r.mass, b, b);
    db.bodies.push_back(body);
  }
  db.omega = r.omega;
  db.heading = r.heading;
  db.added_mass = r.added_mass;
  db.damping = r.damping;
  db.has_added_mass_inf = r.has_added_mass_inf;
  db.added_mass_inf = r.added_mass_inf;
  db.has_added_mass_zero = r.has_added_mass_zero;
  db.added_mass_zero = r.added_mass_zero;
  db.excitation = r.excitation;
  db.froude_krylov = r.froude_krylov;
  db.diffraction = r.diffraction;
  db.rao = r.rao;
  db.drift_near_field = r.drift_near_field;
  return db;
}

MultiBodyBemResult fromDatabase(const MultiBodyDatabase& db, const Vec3& file_origin) {
  db.validate();
  MultiBodyBemResult r;
  const std::size_t nb = db.bodyCount();
  const auto n = static_cast<Eigen::Index>(db.dofCount());
  r.density = db.density;
  r.gravity = db.gravity;
  r.depth = db.depth;
  for (const auto& b : db.bodies) {
    r.names.push_back(b.name);
    r.reference_points.push_back(b.reference_point + file_origin);
    r.volume.push_back(b.volume);
    r.center_of_buoyancy.push_back(b.center_of_buoyancy + file_origin);
  }
  r.omega = db.omega;
  r.heading = db.heading;
  r.added_mass = db.added_mass;
  r.damping = db.damping;
  r.has_added_mass_zero = db.has_added_mass_zero;
  r.added_mass_zero = db.added_mass_zero;
  r.has_added_mass_inf = db.has_added_mass_inf;
  r.added_mass_inf = db.added_mass_inf;
  if (!r.has_added_mass_inf && db.omega.size() >= 3) {
    // Ogilvie's relation per block, from the block's own kernel (docs/theory-radiation.md, sec. 3).
    r.added_mass_inf = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t a = 0; a < nb; ++a)
      for (std::size_t b = 0; b < nb; ++b) {
        std::vector<Mat6> A, B;
        for (std::size_t w = 0; w < db.omega.size(); ++w) {
          A.push_back(r.block(db.added_mass[w], a, b));
          B.push_back(r.block(db.damping[w], a, b));
        }
        const RetardationKernel kernel = computeRetardationKernel(db.omega, B);
        r.added_mass_inf.block<6, 6>(Eigen::Index(6 * a), Eigen::Index(6 * b)) =
            estimateAddedMassInf(db.omega, A, kernel).value;
      }
    r.has_added_mass_inf = true;
  }
  // From the file's origin to the world's: the conjugate of the incident phase at file_origin.
  auto shift = incidentPhase(db.omega, db.heading, db.depth, db.gravity, file_origin);
  for (auto& row : shift)
    for (auto& f : row) f = std::conj(f);
  r.excitation = shifted(db.excitation, shift);
  r.froude_krylov = shifted(db.froude_krylov, shift);
  r.diffraction = shifted(db.diffraction, shift);
  r.rao = shifted(db.rao, shift);
  r.drift_near_field = db.drift_near_field;  // mean forces: no phase
  r.hydrostatic_stiffness = Eigen::MatrixXd::Zero(n, n);
  r.mass = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t b = 0; b < nb; ++b) {
    r.hydrostatic_stiffness.block<6, 6>(Eigen::Index(6 * b), Eigen::Index(6 * b)) = db.bodies[b].hydrostatic_stiffness;
    r.mass.block<6, 6>(Eigen::Index(6 * b), Eigen::Index(6 * b)) = db.bodies[b].mass_matrix;
  }
  return r;
}

}  // namespace bhydro::bem
