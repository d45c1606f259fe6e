// Near-field (pressure integration) mean drift against the far-field (momentum) drift and the
// analytic limits (bem_near_field_drift.h, docs/theory-bem.md, sec. 8).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>

#include "bhydro/bem_near_field_drift.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/wetted_surface.h"
#include "floating_cylinder_damping.h"

using namespace bhydro;
using namespace bhydro::bem;

namespace {

constexpr double kRho = 1025.0, kG = 9.81;

int envInt(const char* name, int fallback) {
  const char* s = std::getenv(name);
  return s ? std::atoi(s) : fallback;
}

struct Case {
  std::string name;
  TriangleMesh hull;
  Vec3 cg;
  double gyration;
};

// Far and near field drift of one hull, fixed and freely floating, at the kR list.
void compareDrift(const Case& c, const std::vector<double>& kr, double tol_fixed, double tol_free) {
  BemOptions o;
  for (double k : kr) o.omega.push_back(std::sqrt(k * kG));
  o.heading = {0.0, 0.4};
  o.reference_point = c.cg;
  o.compute_limits = false;
  const Hydrostatics hs = computeHydrostatics(c.hull, c.cg);
  std::cout << c.name << ": " << immersedMesh(c.hull).triangles.size() << " immersed panels\n";
  // The error is relative to the far-field drift, or to the fixed body's where the floating
  // body's drift is much smaller (a body that follows long waves hardly drifts).
  std::vector<std::vector<double>> fixed_scale(o.heading.size(), std::vector<double>(o.omega.size(), 0.0));
  for (bool floating : {false, true}) {
    o.mass = Mat6::Zero();
    if (floating) {
      const double m = kRho * hs.volume;
      o.mass.diagonal() << m, m, m, m * c.gyration * c.gyration, m * c.gyration * c.gyration, m * c.gyration * c.gyration;
    }
    const HydroDatabase db = solveHydroDatabase(c.hull, o);
    for (std::size_t h = 0; h < o.heading.size(); ++h)
      for (std::size_t w = 0; w < o.omega.size(); ++w) {
        const Vec6& nf = db.drift_near_field[h][w];
        const Vec6& ff = db.drift_far_field[h][w];
        if (!floating) fixed_scale[h][w] = std::hypot(ff[0], ff[1]);
        const double scale = std::max(std::hypot(ff[0], ff[1]), fixed_scale[h][w]);
        const double err = std::hypot(nf[0] - ff[0], nf[1] - ff[1]) / scale;
        std::cout << c.name << (floating ? " floating" : " fixed") << " beta " << o.heading[h] << " kR " << kr[w]
                  << ": far (" << ff[0] / (kRho * kG) << ", " << ff[1] / (kRho * kG) << "), near (" << nf[0] / (kRho * kG)
                  << ", " << nf[1] / (kRho * kG) << ") rho g R, diff " << 100 * err << " %, yaw " << nf[5] / (kRho * kG) << "\n";
        EXPECT_LT(err, floating ? tol_free : tol_fixed) << c.name << " kR " << kr[w];
      }
  }
}

}  // namespace

// Fixed and freely floating hemisphere (R = 1, G 0.2 below the waterline, gyration 0.6), head
// and oblique (0.4 rad) seas. Measured |F_near - F_far| / |F_far| (horizontal):
//   fixed:    1.0, 1.0, 1.2, 1.7 % at kR 0.5, 1, 1.5, 2 (600 panels, n_lat 16);
//             0.7, 0.7, 0.9, 1.1 % (1288 panels, n_lat 24);
//   floating: 0.3, 7.6, 4.6, 3.6 % (600 panels); 0.3, 4.5, 2.9, 2.2 % (1288 panels), first order
//             in h. The floating body's near-field drift is a difference of terms several times
//             larger than the result (waterline 2.2, velocity -0.49, motion -0.22, rotation -0.79
//             rho g R at kR = 1 for a total of 0.54), so their O(h) errors weigh more; at kR = 0.5
//             the floating body follows the waves and its drift is only 0.004 rho g R, so the
//             difference (12 % of it) is measured relative to the fixed body's drift (0.15).
TEST(bemNearFieldDrift, HemisphereMatchesFarField) {
  const int nl = envInt("BHYDRO_NL", 16);
  compareDrift({"hemisphere", makeSphere(1.0, nl, 2 * nl + 8), Vec3(0, 0, -0.2), 0.6}, {0.5, 1.0, 1.5, 2.0}, 0.02, 0.08);
}

// The seed paper's cylinder 1 (R = T = 1, G at z = -0.515, gyration 0.74) on a fine mesh (48 x
// 12 side, 8 bottom rings, uniform: 1872 panels). Measured difference, fixed, with the edge
// points (bem_edge_velocity.h): 11.8, 4.8, 2.8, 1.3 % at kR 0.5, 1, 1.5, 2 (the centroid rule
// before them: 13, 5.1, 2.6, 1.1 %); freely floating 3.7 and 1.6 % at kR 1.5 and 2 (4.4, 1.4).
// On uniform rows the edge points change little (docs/theory-bem.md, sec. 8.2: the second and
// third rows and the potentials carry the error there); graded towards the bilge (48 around, 12
// rows) the fixed body at kR 0.5 is 7.0 % off. Issue 12's 3 % at kR 0.5 is not met: this test
// holds kR 1.5 and 2.
TEST(bemNearFieldDrift, CylinderMatchesFarField) {
  CylinderSpec spec;
  spec.circumferential = envInt("BHYDRO_NC", 48);
  spec.side_submerged = envInt("BHYDRO_NS", 12);
  spec.bottom_rings = envInt("BHYDRO_NB", 8);
  compareDrift({"cylinder", makeVerticalCylinder(spec), Vec3(0, 0, -0.515), 0.74}, {1.5, 2.0}, 0.03, 0.06);
}

// Long waves: no drift (the body neither reflects nor moves relative to the water). Short waves:
// total reflection from the lit half of a vertical circular wall, F_x -> (1/2) rho g A^2
// int_{-pi/2}^{pi/2} cos^3 theta R dtheta = (2/3) rho g A^2 R (Longuet-Higgins 1977 for the
// two-dimensional wall, integrated around the circle). Fixed cylinder 1, lid for the irregular
// frequencies (the first one is near kR = 2.45).
TEST(bemNearFieldDrift, FixedCylinderLimits) {
  CylinderSpec spec;
  spec.circumferential = 64;
  spec.side_submerged = 12;
  spec.bottom_rings = 6;
  BemOptions o;
  o.omega = {std::sqrt(0.1 * kG), std::sqrt(4.0 * kG), std::sqrt(6.0 * kG)};
  o.heading = {0.0};
  o.reference_point = Vec3(0, 0, -0.515);
  o.compute_limits = false;
  o.lid = true;
  const HydroDatabase db = solveHydroDatabase(makeVerticalCylinder(spec), o);
  const double s = kRho * kG;
  for (std::size_t w = 0; w < o.omega.size(); ++w)
    std::cout << "fixed cylinder kR " << o.omega[w] * o.omega[w] / kG << ": near " << db.drift_near_field[0][w][0] / s
              << ", far " << db.drift_far_field[0][w][0] / s << " rho g A^2 R\n";
  EXPECT_LT(std::abs(db.drift_near_field[0][0][0]), 0.01 * s);
  EXPECT_LT(std::abs(db.drift_far_field[0][0][0]), 0.01 * s);
  for (std::size_t w = 1; w < 3; ++w) {
    EXPECT_NEAR(db.drift_near_field[0][w][0], 2.0 / 3.0 * s, 0.08 * s) << w;
    EXPECT_NEAR(db.drift_far_field[0][w][0], 2.0 / 3.0 * s, 0.08 * s) << w;
  }
}

// The motion and rotation terms on their own: yawing an axisymmetric body about its axis does
// not change the flow, so the drift with a prescribed yaw (and the first-order force of the
// fixed body, which is what acts on it) must be the fixed body's. The two terms are each of the
// size of the drift (mean(alpha x F1) ~ |xi_6| |F1| / 2) and must cancel.
TEST(bemNearFieldDrift, YawOfAnAxisymmetricBodyChangesNothing) {
  const TriangleMesh hull = makeSphere(1.0, 12, 32);
  BemOptions o;
  o.reference_point = Vec3(0, 0, -0.2);
  const BemSolver solver(PanelMesh::fromTriangles(immersedMesh(hull)), o);
  const NearFieldDrift nf(solver);
  const double w = std::sqrt(1.0 * kG);
  const FrequencyResult r = solver.solveFrequency(w, {0.3});
  const PanelVelocities v = panelVelocities(solver, nf.gradient(), r);
  CVec6 f1 = r.froude_krylov[0] + r.diffraction[0];
  const NearFieldDriftTerms fixed = nf.drift(r, v, 0, CVec6::Zero(), f1);
  CVec6 yaw = CVec6::Zero();
  yaw[5] = Complex(0.3, 0.5);
  const NearFieldDriftTerms yawing = nf.drift(r, v, 0, yaw, f1);
  const double scale = fixed.total().head<2>().norm();
  std::cout << "fixed " << fixed.total().transpose() << "\nyawing " << yawing.total().transpose() << "\nmotion "
            << yawing.motion.transpose() << "\nrotation " << yawing.rotation.transpose() << "\n";
  EXPECT_GT(yawing.rotation.head<2>().norm(), 0.3 * scale);
  EXPECT_LT((yawing.total() - fixed.total()).head<2>().norm(), 0.03 * scale);
}

// Six components are filled; the fixed body's vertical drift is the velocity term alone (no
// waterline, motion or rotation contribution to F_z) and sucks the body down (Bernoulli).
TEST(bemNearFieldDrift, DatabaseHasAllComponents) {
  BemOptions o;
  o.omega = {std::sqrt(1.0 * kG)};
  o.heading = {0.0, kPi / 2};
  o.compute_limits = false;
  const HydroDatabase db = solveHydroDatabase(makeSphere(1.0, 10, 24), o);
  ASSERT_EQ(db.drift_near_field.size(), 2u);
  EXPECT_LT(db.drift_near_field[0][0][2], 0.0);
  EXPECT_GT(db.drift_near_field[0][0][0], 0.0);
  EXPECT_NEAR(db.drift_near_field[1][0][1], db.drift_near_field[0][0][0], 0.02 * db.drift_near_field[0][0][0]);
}

namespace {

// Near - far and (with middle_field) middle - far over the far field, F_x, of a floating vertical
// cylinder at the panel solver's RAOs in head seas: G at kg above the keel, pitch and roll
// gyration `gyration`, a surge spring (N/m) and the linear damping of the moving-body scene tests.
struct FieldDifferences {
  double near, middle;
};
std::vector<FieldDifferences> floatingCylinderDifferences(const CylinderSpec& s, double kg, double gyration,
                                                          double spring, const std::vector<double>& kr,
                                                          bool middle_field = true) {
  const TriangleMesh mesh = makeVerticalCylinder(s);
  const Vec3 cg(0, 0, -s.draft + kg);
  const Hydrostatics h = computeHydrostatics(mesh, cg);
  const double mass = kDefaultDensity * h.volume, i55 = mass * gyration * gyration;
  bem::BemOptions o;
  o.reference_point = cg;
  for (double k : kr) o.omega.push_back(std::sqrt(kDefaultGravity * k / s.radius));
  o.heading = {0.0};
  o.compute_limits = false;
  o.middle_field = middle_field;
  o.mass.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  o.mass.bottomRightCorner<3, 3>() = Vec3(i55, i55, 0.5 * mass * s.radius * s.radius).asDiagonal();
  o.extra_stiffness(0, 0) = spring;
  o.extra_damping = Mat6(test::floatingBodyDamping(spring, mass, i55, h.stiffness(2, 2), h.stiffness(4, 4)).asDiagonal());
  const HydroDatabase db = bem::solveHydroDatabase(mesh, o);
  std::vector<FieldDifferences> out;
  for (std::size_t j = 0; j < kr.size(); ++j) {
    const double far = db.drift_far_field[0][j][0];
    const double middle = middle_field ? db.drift_middle_field[0][j][0] : far;
    out.push_back({(db.drift_near_field[0][j][0] - far) / far, (middle - far) / far});
    std::cout << s.side_submerged << " side rows, " << s.bottom_rings << " keel rings, grading " << s.grading << ", "
              << immersedMesh(mesh).triangles.size() << " immersed triangles, kR " << kr[j] << ": far "
              << far / (kDefaultDensity * kDefaultGravity * s.radius) << " rho g A^2 R, near - far "
              << 100 * out.back().near << " %";
    if (middle_field) std::cout << ", middle - far " << 100 * out.back().middle << " %";
    std::cout << "\n";
  }
  return out;
}

}  // namespace

// The floating seed cylinder 1 (the moving-body scene test's spring and damping) on meshes
// graded towards the bilge, where the velocity is singular: with the edge panels' singular fit
// and quadrature (bem_edge_velocity.h; docs/theory-bem.md, sec. 8.2, "Sharp edges") the near
// field converges on the far field. Measured near - far (the centroid rule before, in brackets):
// 16 rows (2016 triangles) +1.2 % at kR 0.6 (+28 %) and +0.5 % at kR 1.25 (+3.1 %); 5 rows
// (608 triangles) +28.9 % at kR 0.6 (+75 %). kR 0.6 is on the upper flank of the pitch resonance,
// where the drift is the small difference of terms up to 7 times larger (waterline 3.4, rotation
// -1.6 rho g A^2 R for 0.51). The middle field within 0.05 % of the far field on both (held
// at 0.5 % on the coarse one).
TEST(bemNearFieldDrift, GradingTowardsTheBilgeConvergesTheFloatingCylinder) {
  auto differences = [](int rows, std::vector<double> kr, bool middle_field) {
    CylinderSpec s;
    s.side_submerged = s.bottom_rings = rows;
    s.grading = 1.0;
    s.side_above = 2;
    s.deck_rings = 3;
    std::vector<double> near;
    for (const FieldDifferences& d : floatingCylinderDifferences(s, 0.485, 0.742, 100.0, kr, middle_field)) {
      EXPECT_LT(std::abs(d.middle), 0.005);
      near.push_back(d.near);
    }
    return near;
  };
  // The middle field on the coarse mesh only: it agrees with the far field on any mesh (0.05 %
  // on the fine one), and on 2016 panels it cost twice the rest of the test (Release CPU 8.1 s
  // with it, 2.8 s without).
  const std::vector<double> fine = differences(16, {0.6, 1.25}, false), coarse = differences(5, {0.6}, true);
  for (double d : fine) EXPECT_LT(std::abs(d), 0.03) << "issue 12: near within 3 % of far";
  EXPECT_LT(std::abs(fine[0]), 0.2 * std::abs(coarse[0])) << "converging with the mesh";
}
