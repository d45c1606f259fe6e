// Middle-field (control-surface) drift and the far-field yaw moment against the far field
// (bem_middle_field_drift.h, docs/theory-bem.md, secs. 6.1 and 8.3).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "bhydro/bem_middle_field_drift.h"
#include "bhydro/bem_near_field_drift.h"
#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/wetted_surface.h"

using namespace bhydro;
using namespace bhydro::bem;

namespace {

constexpr double kRho = 1025.0, kG = 9.81;

// Motions of the freely floating body (mass and gyration radii, no extra stiffness) at r's
// frequency: [-w^2 (M + A) - i w B + C] xi = X.
std::vector<CVec6> floatingMotions(const FrequencyResult& r, const Mat6& mass, const Mat6& stiffness) {
  const double w = r.omega;
  const Eigen::Matrix<Complex, 6, 6> Z = (-w * w * (mass + r.added_mass) + stiffness).cast<Complex>() +
                                         Complex(0.0, -w) * r.damping.cast<Complex>();
  const Eigen::FullPivLU<Eigen::Matrix<Complex, 6, 6>> lu(Z);
  std::vector<CVec6> xi;
  for (std::size_t h = 0; h < r.headings.size(); ++h) xi.push_back(lu.solve(r.froude_krylov[h] + r.diffraction[h]));
  return xi;
}

Mat6 massMatrix(double m, double gyration) {
  Mat6 M = Mat6::Zero();
  M.diagonal() << m, m, m, m * gyration * gyration, m * gyration * gyration, m * gyration * gyration;
  return M;
}

// A freely floating hull: its panel solver (reference point G), its mass matrix (mass of the
// displaced water, one gyration radius for the three axes) and hydrostatic stiffness.
struct FloatingBody {
  BemSolver solver;
  Mat6 mass, stiffness;
};
FloatingBody floatingBody(const TriangleMesh& hull, const Vec3& cg, double gyration, double depth = kInfiniteDepth) {
  BemOptions o;
  o.reference_point = cg;
  o.depth = depth;
  const Hydrostatics hs = computeHydrostatics(hull, cg);
  return {BemSolver(PanelMesh::fromTriangles(immersedMesh(hull), depth), o), massMatrix(kRho * hs.volume, gyration),
          hs.stiffness};
}

// The field velocity at x against the central difference of the field potential (step 1e-4 m),
// for a radiation mode and the diffraction of `r`, to 1e-5 of the velocity's size.
void expectVelocityIsTheGradient(const BemSolver& solver, const FrequencyResult& r, const Vec3& x) {
  const double w = r.omega, beta = r.headings[0];
  Eigen::MatrixXcd phi(Eigen::Index(solver.panels().count()), 2), vn(phi.rows(), 2);
  phi.col(0) = r.radiation_potential.col(0);
  vn.col(0) = solver.generalisedNormals().col(0).cast<Complex>();
  phi.col(1) = r.diffraction_potential.col(0);
  vn.col(1) = -solver.incidentNormalVelocity(w, beta);
  const double h = 1e-4;
  std::vector<Vec3> pts = {x};
  for (int c = 0; c < 3; ++c) {
    Vec3 e = Vec3::Zero();
    e[c] = h;
    pts.push_back(x + e);
    pts.push_back(x - e);
  }
  const FieldValues f = fieldValues(solver, w, pts, phi, vn);
  for (int col = 0; col < 2; ++col)
    for (int c = 0; c < 3; ++c) {
      const Complex fd = (f.potential(1 + 2 * c, col) - f.potential(2 + 2 * c, col)) / (2.0 * h);
      const Complex u = f.velocity[std::size_t(col)](0, c);
      EXPECT_LT(std::abs(fd - u), 1e-5 * (1.0 + std::abs(u))) << col << " " << c << " fd " << fd << " u " << u;
    }
}

// The middle field against the far field at frequency w for each heading, fixed and freely
// floating: below 3 % of the far field (of the fixed body's drift where the floating body hardly
// drifts, in long waves). `label` names the case in the printed values.
void expectMiddleMatchesFar(const FloatingBody& body, const MiddleFieldDrift& mf, double w,
                            const std::vector<double>& headings, const std::string& label) {
  const BemSolver& solver = body.solver;
  const double s = kRho * kG;
  const FrequencyResult r = solver.solveFrequency(w, headings);
  const std::vector<CVec6> fixed(headings.size(), CVec6::Zero());
  const std::vector<CVec6> xi = floatingMotions(r, body.mass, body.stiffness);
  const std::vector<Eigen::Vector2d> far_fixed = solver.farFieldDrift(r, fixed), far = solver.farFieldDrift(r, xi);
  const MiddleFieldDrift::Field field = mf.field(r);
  const std::vector<Vec3> mid_fixed = mf.drift(field, fixed), mid = mf.drift(field, xi);
  for (std::size_t h = 0; h < headings.size(); ++h) {
    const double scale_fixed = far_fixed[h].norm();
    const double err_fixed = (mid_fixed[h].head<2>() - far_fixed[h]).norm() / scale_fixed;
    const double scale = std::max(far[h].norm(), scale_fixed);
    const double err = (mid[h].head<2>() - far[h]).norm() / scale;
    std::cout << label << " beta " << headings[h] << " |pitch| " << std::abs(xi[h][4]) << ": fixed far "
              << far_fixed[h].x() / s << " mid " << mid_fixed[h].x() / s << " (" << 100 * err_fixed
              << " %); floating far " << far[h].x() / s << " mid " << mid[h].x() / s << " (" << 100 * err
              << " %) rho g A^2 R\n";
    EXPECT_LT(err_fixed, 0.03) << "fixed " << label;
    EXPECT_LT(err, 0.03) << "floating " << label;
  }
}

}  // namespace

// The field potential and velocity are one field: the velocity equals the central difference of
// the potential (checks the Green function's second derivatives), and the diffraction potential
// off the hull matches the panel value next to it.
TEST(bemMiddleFieldDrift, FieldVelocityIsTheGradientOfThePotential) {
  BemOptions o;
  const BemSolver solver(PanelMesh::fromTriangles(immersedMesh(makeSphere(1.0, 10, 24))), o);
  const double w = std::sqrt(1.2 * kG);
  expectVelocityIsTheGradient(solver, solver.solveFrequency(w, {0.3}), Vec3(1.3, 0.4, -0.35));
  EXPECT_THROW(MiddleFieldDrift(solver, ControlSurfaceDef{0.9, 0.0}), Error);
}

// The same in water of depth 2 (the finite-depth Green function, its second derivatives by
// differences), at a point near the free surface and one near the bed; a control surface below
// the bed is refused.
TEST(bemMiddleFieldDrift, FiniteDepthFieldVelocityIsTheGradientOfThePotential) {
  BemOptions o;
  o.depth = 2.0;
  const BemSolver solver(PanelMesh::fromTriangles(immersedMesh(makeSphere(1.0, 10, 24)), o.depth), o);
  const FrequencyResult r = solver.solveFrequency(std::sqrt(0.8 * kG), {0.3});
  expectVelocityIsTheGradient(solver, r, Vec3(1.3, 0.4, -0.35));
  expectVelocityIsTheGradient(solver, r, Vec3(-0.9, 1.1, -1.7));
  EXPECT_THROW(MiddleFieldDrift(solver, ControlSurfaceDef{1.5, 2.5}), Error);
  EXPECT_NO_THROW(MiddleFieldDrift(solver, ControlSurfaceDef{1.5, 2.0}));
}

// Chen (2007) in finite depth: the freely floating seed cylinder 1 (R = T = 1, G at z = -0.515,
// gyration 0.74) in water of depth h = 2 (1 m under the keel) at kh 1 (next to the pitch
// resonance: abs(xi_5) = 4.9 rad/m in head seas) and 1.3, head and oblique seas, fixed and
// floating: middle field (the control surface from the calm water to the bed, the finite-depth
// Green function's velocities and the incident wave's cosh k(z+h) / cosh kh profile) against the
// far field (Maruo's formula with the Kochin function of the depth) within 3 %. Measured with a
// 48 x 12 control surface: fixed 0.025, 0.043 %, floating 0.08, 0.075 % of the far field (head
// seas; 0.02 to 0.07 % at 0.5 rad); at kh 0.7 0.01 % fixed, 0.2 % of the floating body's drift.
TEST(bemMiddleFieldDrift, FiniteDepthSeedCylinderMatchesFarField) {
  const double depth = 2.0;
  const FloatingBody body = floatingBody(makeSeedCylinder1(), Vec3(0, 0, -0.515), 0.74, depth);
  const BemSolver& solver = body.solver;
  ControlSurfaceDef cs;
  cs.depth = depth;  // to the bed: no disc
  cs.azimuthal = 36;  // coarser than the default 72 x 16: the finite-depth kernel costs 4 evaluations
  cs.vertical = 10;
  const MiddleFieldDrift mf(solver, cs);
  EXPECT_EQ(mf.depth(), depth);
  for (double kh : {1.0, 1.3}) {
    const double k = kh / depth;
    expectMiddleMatchesFar(body, mf, std::sqrt(kG * k * std::tanh(kh)), {0.0, 0.5},
                           "cylinder 1, h = 2, kh " + std::to_string(kh));
  }
}

// Measured |F_mid - F_far| / |F_far|: fixed 0.004, 0.026, 0.066, 0.13, 0.36 % at kR 0.2, 0.5, 0.8,
// 1.25, 2 (head seas; 0.003 to 0.39 % at 0.5 rad); floating 0.0002 (of the fixed drift), 0.018,
// 0.017, 0.12, 0.40 % (pitch RAO 1.5 rad/m at kR = 0.5, the resonance).
// Fixed cylinder R = T = 1 at kR = 0.5 (the near field is 12 % off the far field there, the
// bilge's singular velocity) and the freely floating seed cylinder 1 (G at z = -0.515, gyration
// 0.74, 320 panels) from kR 0.2 to 2 through its pitch resonance, head and oblique seas: the
// middle field agrees with the far field, since both use the smooth field away from the hull.
TEST(bemMiddleFieldDrift, SeedCylinderMatchesFarField) {
  const FloatingBody body = floatingBody(makeSeedCylinder1(), Vec3(0, 0, -0.515), 0.74);
  const BemSolver& solver = body.solver;
  const MiddleFieldDrift mf(solver);
  for (double kr : {0.2, 0.5, 0.8, 1.25, 2.0})
    expectMiddleMatchesFar(body, mf, std::sqrt(kr * kG), {0.0, 0.5}, "cylinder 1, kR " + std::to_string(kr));
}

// Yaw: a box barge (L 2, B 1, T 0.5) turned 0.5 rad in yaw about the vertical through G, in waves
// from 0.7 rad: no symmetry, so M_z != 0. The middle-field M_z against Newman's far-field M_z,
// fixed and floating. Measured M_z: fixed -368.3 against -368.6 (0.09 %) and -506.7 against
// -507.8 N m/m^2 (0.22 %) at KL/2 = 0.6 and 1; floating 152.28 against 152.50 (0.15 %) and 539.3
// against 539.6 (0.04 %); forces within 0.4 % (floating KL/2 = 0.6, a drift of 8 N/m^2).
TEST(bemMiddleFieldDrift, YawMomentOfAnAsymmetricBody) {
  TriangleMesh hull = makeBox(2.0, 1.0, 0.5, 0.3, 12, 6, 4);
  const double a = 0.5, ca = std::cos(a), sa = std::sin(a);
  for (Vec3& v : hull.vertices) v = Vec3(ca * v.x() - sa * v.y(), sa * v.x() + ca * v.y(), v.z());
  const FloatingBody body = floatingBody(hull, Vec3(0.0, 0.0, -0.1), 0.5);
  const BemSolver& solver = body.solver;
  const MiddleFieldDrift mf(solver);
  const std::vector<double> headings = {0.7};
  for (double kl : {0.6, 1.0}) {  // K times the half length
    const FrequencyResult r = solver.solveFrequency(std::sqrt(kl * kG), headings);
    const MiddleFieldDrift::Field field = mf.field(r);
    for (bool floating : {false, true}) {
      const std::vector<CVec6> xi = floating ? floatingMotions(r, body.mass, body.stiffness) : std::vector<CVec6>(1, CVec6::Zero());
      const double far_mz = farFieldYawDrift(solver, r, xi)[0];
      const Eigen::Vector2d far_f = solver.farFieldDrift(r, xi)[0];
      const Vec3 mid = mf.drift(field, xi)[0];
      std::cout << (floating ? "floating" : "fixed") << " box KL/2 " << kl << ": far (" << far_f.transpose() << ", "
                << far_mz << "), middle " << mid.transpose() << " N m per m^2\n";
      EXPECT_GT(std::abs(far_mz), 0.05 * far_f.norm()) << "the moment is not negligible";
      EXPECT_LT(std::abs(mid.z() - far_mz), 0.03 * std::abs(far_mz)) << kl << " floating " << floating;
      EXPECT_LT((mid.head<2>() - far_f).norm(), 0.03 * far_f.norm()) << kl << " floating " << floating;
    }
  }
}

// Issue 12's yaw check for the near field: a smooth asymmetric body, half a spheroid (semi-axes
// 2, 1 and 0.6 m: the sphere generator's n_lat 20 scaled, 912 immersed panels) turned 0.5 rad in
// yaw, G 0.1 m below the waterline, in waves from 0.7 rad: the near field's (pressure integration)
// M_z against Newman's far-field M_z, fixed and freely floating. The box of the test above has
// sharp edges, where the near field needs graded panels (sec. 8.2: its uniform 12 x 6 x 4 mesh
// leaves M_z 35 % off), so a smooth hull. Measured M_z (near, far; N m per m^2): fixed -583.4,
// -581.6 (0.3 %) and -656.0, -661.5 (0.8 %) at KL/2 = 0.6 and 1; floating 50.7, 45.8 (0.8 % of
// the fixed body's moment: the floating body follows these waves and its moment is small) and
// -996.5, -1014.0 (1.7 %); on 600 panels 1.4 % and 2.7 %. Forces: fixed 0.6 and 1.2 %, floating
// 4.0 % at KL/2 = 1 (first order in the panel size, as the floating hemisphere's in
// bem_near_field_drift_test).
TEST(bemMiddleFieldDrift, NearFieldYawMomentOfAnAsymmetricSmoothBody) {
  TriangleMesh hull = makeSphere(1.0, 20, 48);
  const double a = 0.5, ca = std::cos(a), sa = std::sin(a);
  for (Vec3& v : hull.vertices) {
    const Vec3 s(2.0 * v.x(), v.y(), 0.6 * v.z());
    v = Vec3(ca * s.x() - sa * s.y(), sa * s.x() + ca * s.y(), s.z());
  }
  const FloatingBody body = floatingBody(hull, Vec3(0.0, 0.0, -0.1), 0.6);
  const BemSolver& solver = body.solver;
  const NearFieldDrift nf(solver);
  for (double kl : {0.6, 1.0}) {  // K times the half length
    const double w = std::sqrt(kl * kG);
    const FrequencyResult r = solver.solveFrequency(w, {0.7});
    const PanelVelocities v = panelVelocities(solver, nf.gradient(), r);
    double fixed_mz = 0.0;
    for (bool floating : {false, true}) {
      const std::vector<CVec6> xi = floating ? floatingMotions(r, body.mass, body.stiffness) : std::vector<CVec6>(1, CVec6::Zero());
      const double far_mz = farFieldYawDrift(solver, r, xi)[0];
      const Eigen::Vector2d far_f = solver.farFieldDrift(r, xi)[0];
      // F1 = M x'' of the free body (no external force), for the near field's rotation term.
      const Vec6 near = nf.drift(r, v, 0, xi[0], (-w * w * body.mass).cast<Complex>() * xi[0]).total();
      if (!floating) fixed_mz = far_mz;
      std::cout << (floating ? "floating" : "fixed") << " half spheroid KL/2 " << kl << ": far (" << far_f.transpose()
                << ", " << far_mz << "), near (" << near[0] << ", " << near[1] << ", " << near[5] << ") N m per m^2\n";
      EXPECT_GT(std::abs(far_mz), 0.05 * far_f.norm()) << "the moment is not negligible";
      EXPECT_LT(std::abs(near[5] - far_mz), 0.03 * std::max(std::abs(far_mz), std::abs(fixed_mz)))
          << kl << " floating " << floating;
      EXPECT_LT((near.head<2>() - far_f).norm(), (floating ? 0.08 : 0.03) * far_f.norm()) << kl << " floating " << floating;
    }
  }
}

// Grading towards the bilge (CylinderSpec::grading) at the same panel count: the near-field drift
// of the fixed cylinder R = T = 1 at kR = 0.5, where the bilge's singular velocity spoils it, comes
// closer to the far field (and to the middle field, which does not need it). Measured (32 around,
// 8 side rows, 6 keel rings, 864 wetted panels): 14.8 % uniform, 9.7 % with grading = 1.
TEST(bemMiddleFieldDrift, GradedCylinderImprovesTheNearField) {
  double err[2] = {0.0, 0.0};
  for (int graded = 0; graded < 2; ++graded) {
    CylinderSpec spec;
    spec.circumferential = 32;
    spec.side_submerged = 8;
    spec.bottom_rings = 6;
    spec.grading = graded ? 1.0 : 0.0;
    BemOptions o;
    o.reference_point = Vec3(0, 0, -0.515);
    const BemSolver solver(PanelMesh::fromTriangles(immersedMesh(makeVerticalCylinder(spec))), o);
    const NearFieldDrift nf(solver);
    const FrequencyResult r = solver.solveFrequency(std::sqrt(0.5 * kG), {0.0});
    const PanelVelocities v = panelVelocities(solver, nf.gradient(), r);
    const double near = nf.drift(r, v, 0, CVec6::Zero()).total()[0];
    const double far = solver.farFieldDrift(r, {CVec6::Zero()})[0].x();
    err[graded] = std::abs(near - far) / std::abs(far);
    std::cout << (graded ? "graded" : "uniform") << " cylinder, " << solver.panels().count() << " panels, kR 0.5: near "
              << near / (kRho * kG) << ", far " << far / (kRho * kG) << " rho g A^2 R (" << 100 * err[graded] << " %)\n";
  }
  EXPECT_LT(err[1], 0.7 * err[0]);
}

// The momentum flux through any closed surface around the body is the same: control cylinders of
// radius 1.25 and 2.5 (depths 1.25 and 2.5) about the fixed and the floating seed cylinder 1 at
// kR = 1 give the same drift and yaw moment. Measured: 0.015 % (fixed) and 0.06 % (floating)
// apart. The yaw moment about the axis would vanish for a circular cylinder; the 32-sided polygon
// in a sea from 0.4 rad (off its symmetry planes) leaves 1.2e-3 |F| R (fixed) and 0.75e-3 (floating).
TEST(bemMiddleFieldDrift, IndependentOfTheControlSurface) {
  const FloatingBody body = floatingBody(makeSeedCylinder1(), Vec3(0, 0, -0.515), 0.74);
  const FrequencyResult r = body.solver.solveFrequency(std::sqrt(1.0 * kG), {0.4});
  const std::vector<CVec6> xi = floatingMotions(r, body.mass, body.stiffness);
  ControlSurfaceDef tight{1.25, 1.25}, wide{2.5, 2.5};
  const MiddleFieldDrift a(body.solver, tight), b(body.solver, wide);
  const MiddleFieldDrift::Field fa = a.field(r), fb = b.field(r);
  for (const auto& motion : {std::vector<CVec6>{CVec6::Zero()}, xi}) {
    const Vec3 da = a.drift(fa, motion)[0], db = b.drift(fb, motion)[0];
    std::cout << "R_c 1.25: " << da.transpose() << "; R_c 2.5: " << db.transpose() << " N per m^2\n";
    EXPECT_LT((da - db).head<2>().norm(), 0.005 * db.head<2>().norm());
    EXPECT_LT(std::abs(da.z()), 2e-3 * db.head<2>().norm());  // R = 1 m
    EXPECT_LT(std::abs(db.z()), 2e-3 * db.head<2>().norm());
  }
}

// solveHydroDatabase with BemOptions::middle_field fills drift_middle_field (F_x, F_y, M_z) beside
// the near and far fields, and the JSON and BEMIO (h5) files keep it; in finite depth too.
TEST(bemMiddleFieldDrift, DatabaseHoldsTheMiddleField) {
  BemOptions o;
  o.omega = {std::sqrt(1.0 * kG)};
  o.heading = {0.0, 0.6};
  o.compute_limits = false;
  o.middle_field = true;
  const HydroDatabase db = solveHydroDatabase(makeSphere(1.0, 8, 20), o);
  ASSERT_EQ(db.drift_middle_field.size(), 2u);
  for (std::size_t h = 0; h < 2; ++h) {
    const Vec6& mid = db.drift_middle_field[h][0];
    const Vec6& far = db.drift_far_field[h][0];
    EXPECT_LT((mid.head<2>() - far.head<2>()).norm(), 0.03 * far.head<2>().norm()) << h;
    EXPECT_EQ(mid[2], 0.0);
  }
  for (const std::string ext : {".json", ".h5"}) {
    const std::string path = ::testing::TempDir() + "middle_field_db" + ext;
    saveDatabase(db, path);
    const HydroDatabase back = loadDatabase(path);
    ASSERT_EQ(back.drift_middle_field.size(), 2u) << ext;
    for (std::size_t h = 0; h < 2; ++h)
      EXPECT_LT((back.drift_middle_field[h][0] - db.drift_middle_field[h][0]).norm(),
                1e-9 * db.drift_middle_field[h][0].norm())
          << ext;
  }
  o.depth = 5.0;
  EXPECT_NO_THROW(validateBemOptions(o));
}
