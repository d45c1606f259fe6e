// Several bodies in one panel solve (plugin/src/core/bem/multibody.cpp): far apart they are each
// alone; close together the 12 x 12 added mass is symmetric across bodies, the Haskind relation
// holds per body and the damping balances the energy radiated to infinity. The mean drift per
// body: one body is the one-body solver's, far apart each alone, and close together the bodies'
// near-field drifts sum to the far-field drift of the group (momentum conservation).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bhydro/bem_multibody.h"
#include "bhydro/bem_solver.h"
#include "bhydro/mesh_generators.h"

namespace bhydro::bem {
namespace {

// A vertical cylinder of radius 1 m and draft 1 m, coarse, with its CG 0.3 m below the water.
MultiBodyHull cylinderAt(const std::string& name, const Vec3& where, int around = 16) {
  CylinderSpec s;
  s.radius = 1.0;
  s.draft = 1.0;
  s.freeboard = 0.5;
  s.circumferential = around;
  s.side_submerged = around * 3 / 16;
  s.side_above = 1;
  s.bottom_rings = around / 8;
  s.deck_rings = 1;
  MultiBodyHull h;
  h.name = name;
  h.hull = makeVerticalCylinder(s);
  for (auto& v : h.hull.vertices) v += where;
  h.reference_point = where + Vec3(0, 0, -0.3);
  return h;
}

// Panels around each cylinder in the close-bodies case. The reciprocity A_ab = A_ba^T holds for
// the exact solution; the collocation solution departs from it by its discretisation error:
// measured 1.2 % (w = 0.9) and 1.6 % (1.5) with 16 around, 0.40 % and 0.50 % with 32 around
// (4 times the panels), so the bound is 2.5 % at the test's 16.
const int kAround = 16;
const double kReciprocity = 0.025;

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

// The largest relative difference of body k's A, B and X (all headings) between a joint solve
// and the body alone, over the frequencies.
double differenceFromAlone(const MultiBodyBemResult& both, std::size_t k, const MultiBodyBemResult& alone) {
  double worst = 0.0;
  for (std::size_t w = 0; w < both.omega.size(); ++w) {
    worst = std::max(worst, relative(both.block(both.added_mass[w], k, k), alone.added_mass[w]));
    worst = std::max(worst, relative(both.block(both.damping[w], k, k), alone.damping[w]));
    for (std::size_t h = 0; h < both.heading.size(); ++h)
      worst = std::max(worst, (both.excitation[h][w].segment<6>(Eigen::Index(6 * k)) - alone.excitation[h][w]).norm() /
                                  alone.excitation[h][w].norm());
  }
  return worst;
}

// The largest difference of body k's near-field drift between a joint solve and the body alone
// (over headings and frequencies; components `from` .. `from + count - 1`), relative to the
// largest drift force alone.
double driftDifferenceFromAlone(const MultiBodyBemResult& both, std::size_t k, const MultiBodyBemResult& alone,
                                int from = 0, int count = 6) {
  double worst = 0.0, scale = 0.0;
  for (std::size_t h = 0; h < both.heading.size(); ++h)
    for (std::size_t w = 0; w < both.omega.size(); ++w) {
      const Eigen::VectorXd mine = both.drift_near_field[h][w].segment<6>(Eigen::Index(6 * k));
      worst = std::max(worst, (mine - alone.drift_near_field[h][w]).segment(from, count).cwiseAbs().maxCoeff());
      scale = std::max(scale, alone.drift_near_field[h][w].head<3>().norm());
    }
  return worst / scale;
}

TEST(BemMultiBody, BodiesFiftyDiametersApartEqualEachAlone) {
  BemOptions o;
  o.omega = {0.4, 0.6};  // kR = 1.6 and 3.7 at R = 100 m
  o.heading = {0.0, kPi / 3};
  o.lid = true;
  const MultiBodyHull a = cylinderAt("a", Vec3(0, 0, 0)), b = cylinderAt("b", Vec3(100.0, 0, 0));  // 50 D
  const MultiBodyBemResult both = solveMultiBody({a, b}, o);
  const MultiBodyBemResult alone_a = solveMultiBody({a}, o), alone_b = solveMultiBody({b}, o);
  const double da = differenceFromAlone(both, 0, alone_a), db = differenceFromAlone(both, 1, alone_b);
  std::cout << "50 D apart vs alone, w = 0.4, 0.6: largest relative difference " << std::max(da, db) << "\n";
  EXPECT_LT(da, 1e-3);
  EXPECT_LT(db, 1e-3);
  EXPECT_LT(relative(both.block(both.added_mass_inf, 0, 0), alone_a.added_mass_inf), 1e-3);
  // The mean drift of these small bodies in long waves is mostly vertical (F_z 190 and 410 N/m^2
  // at w = 0.4, 0.6); their own horizontal drift is second order in their weak scattering
  // (F_x 0.13 and 1.5 N/m^2), while the wave the other body reflects back is first order in its
  // scattering: the up-wave body's horizontal drift (and the moment it makes, M_y) changes by
  // 3.0e-3 of the largest force (85 % of its own F_x at w = 0.6; the down-wave body's by 9.6e-4),
  // a real interaction that falls as the bodies move apart (1.5e-3 at 400 m). F_z is within 1e-3.
  const double drift_a = driftDifferenceFromAlone(both, 0, alone_a), drift_b = driftDifferenceFromAlone(both, 1, alone_b);
  const double vertical_a = driftDifferenceFromAlone(both, 0, alone_a, 2, 1);
  const double vertical_b = driftDifferenceFromAlone(both, 1, alone_b, 2, 1);
  std::cout << "50 D apart vs alone: near-field drift differs by " << drift_a << ", " << drift_b
            << " of the largest drift force; F_z by " << vertical_a << ", " << vertical_b << "\n";
  EXPECT_LT(vertical_a, 1e-3);
  EXPECT_LT(vertical_b, 1e-3);
  EXPECT_LT(drift_b, 1e-3);
  EXPECT_LT(drift_a, 5e-3);
  const MultiBodyBemResult four_hundred = solveMultiBody({a, cylinderAt("b", Vec3(400.0, 0, 0))}, o);
  const double drift_a_400 = driftDifferenceFromAlone(four_hundred, 0, alone_a, 0, 2);
  std::cout << "horizontal drift of the up-wave body: " << driftDifferenceFromAlone(both, 0, alone_a, 0, 2)
            << " at 100 m, " << drift_a_400 << " at 400 m\n";
  EXPECT_LT(drift_a_400, 0.7 * driftDifferenceFromAlone(both, 0, alone_a, 0, 2));
  // In shorter waves each body's scattered wave still reaches the other at 50 D (it decays only
  // like (k R)^-1/2): a real interaction, which falls as the bodies move apart.
  BemOptions shorter = o;
  shorter.omega = {1.4};
  const MultiBodyHull far_b = cylinderAt("b", Vec3(400.0, 0, 0));
  const double at_100 = differenceFromAlone(solveMultiBody({a, b}, shorter), 0, solveMultiBody({a}, shorter));
  const double at_400 = differenceFromAlone(solveMultiBody({a, far_b}, shorter), 0, solveMultiBody({a}, shorter));
  std::cout << "w = 1.4: difference from alone " << at_100 << " at 100 m, " << at_400 << " at 400 m\n";
  EXPECT_LT(at_100, 0.03);
  EXPECT_LT(at_400, 0.7 * at_100);
}

TEST(BemMultiBody, CloseBodiesSymmetricHaskindAndEnergyBalance) {
  BemOptions o;
  o.omega = {0.9, 1.5};
  for (int h = 0; h < 36; ++h) o.heading.push_back(-kPi + 2 * kPi * h / 36.0);
  o.lid = true;
  // Two cylinders 3 m apart (a 1 m gap), the second off the x axis: no symmetry plane shared.
  const MultiBodyBemResult r =
      solveMultiBody({cylinderAt("a", Vec3(0, 0, 0), kAround), cylinderAt("b", Vec3(2.4, 1.8, 0), kAround)}, o);
  ASSERT_EQ(r.added_mass[0].rows(), 12);
  for (std::size_t w = 0; w < o.omega.size(); ++w) {
    const double omega = o.omega[w], k = omega * omega / o.gravity;
    const Eigen::MatrixXd& A = r.added_mass[w];
    const Eigen::MatrixXd& B = r.damping[w];
    // The interaction blocks are large enough to matter, and A_ab = A_ba^T.
    EXPECT_GT(r.block(A, 0, 1).norm(), 0.02 * r.block(A, 0, 0).norm());
    EXPECT_LT((r.block(A, 0, 1) - r.block(A, 1, 0).transpose()).norm(), kReciprocity * r.block(A, 0, 1).norm());
    EXPECT_LT((r.block(B, 0, 1) - r.block(B, 1, 0).transpose()).norm(), kReciprocity * r.block(B, 0, 1).norm());
    // Haskind per body: the diffraction excitation against the radiation potentials.
    for (std::size_t h = 0; h < o.heading.size(); h += 5)
      for (std::size_t body = 0; body < 2; ++body) {
        const Eigen::VectorXcd x = r.excitation[h][w].segment<6>(Eigen::Index(6 * body));
        const Eigen::VectorXcd xh = r.haskind[h][w].segment<6>(Eigen::Index(6 * body));
        EXPECT_LT((x - xh).norm(), 0.01 * x.norm()) << "body " << body << ", heading " << o.heading[h];
      }
    // Energy: B = (w^3 / (4 pi rho g^3)) int_0^2pi Re(X X^H) dbeta in deep water (Newman 1977,
    // eq. 6.180, for the matrix of several bodies' modes), summed over the bodies' DOFs.
    Eigen::MatrixXd far = Eigen::MatrixXd::Zero(12, 12);
    const double dbeta = 2 * kPi / o.heading.size();
    for (std::size_t h = 0; h < o.heading.size(); ++h) {
      const Eigen::VectorXcd& x = r.excitation[h][w];
      far += (x * x.adjoint()).real() * dbeta;
    }
    far *= k * omega / (4 * kPi * o.density * o.gravity * o.gravity);
    EXPECT_NEAR(far.trace(), B.trace(), 0.02 * B.trace()) << "w = " << omega;
    for (int body = 0; body < 2; ++body) {
      const int i = 6 * body + 2;  // heave
      EXPECT_NEAR(far(i, i), B(i, i), 0.02 * B(i, i)) << "heave of body " << body << ", w = " << omega;
    }
    std::cout << "w = " << omega << ": trace B = " << B.trace() << ", from |X|^2: " << far.trace()
              << "; |A_ab - A_ba^T| / |A_ab| = "
              << (r.block(A, 0, 1) - r.block(A, 1, 0).transpose()).norm() / r.block(A, 0, 1).norm() << "\n";
  }
}

// The reciprocity error of the collocation solution, |A_ab - A_ba^T| / |A_ab| for the two close
// cylinders, against the panels around each (w = 0.9 and 1.5 rad/s; A(inf) from the limit solve):
//   16 around: 1.19 %, 1.57 % (A(inf) 1.48 %)      24: 0.61 %, 0.77 % (0.81 %)
//   32 around: 0.40 %, 0.50 % (0.55 %)             48: 0.21 %, 0.27 % (0.28 %)
//   64 around: 0.15 %, 0.19 % (0.17 %)
// i.e. of order h^1.5 (h the panel size; from 16 to 64 around the error falls 8 times for a
// fourfold h, h^1.4 from 32 to 64): a discretisation error that vanishes with the mesh, not a
// bias of the formulation. 1e-3 would take about 100 around (some 4000 panels for the pair),
// beyond a unit test. Checked here at 16 and 32 around on the harder frequency: the rate above 1.3 and the
// error at 32 below 0.6 %, never symmetrised (averaging A_ab and A_ba^T would hide exactly this).
TEST(BemMultiBody, ReciprocityErrorFallsWithThePanelSize) {
  BemOptions o;
  o.omega = {1.5};
  o.heading = {0.0};
  o.lid = true;
  o.drift = false;
  auto asymmetry = [&](int around, double* at_inf) {
    const MultiBodyBemResult r =
        solveMultiBody({cylinderAt("a", Vec3(0, 0, 0), around), cylinderAt("b", Vec3(2.4, 1.8, 0), around)}, o);
    *at_inf = relative(r.block(r.added_mass_inf, 0, 1), r.block(r.added_mass_inf, 1, 0).transpose());
    return relative(r.block(r.added_mass[0], 0, 1), r.block(r.added_mass[0], 1, 0).transpose());
  };
  double inf16 = 0.0, inf32 = 0.0;
  const double e16 = asymmetry(16, &inf16), e32 = asymmetry(32, &inf32);
  const double order = std::log(e16 / e32) / std::log(2.0), order_inf = std::log(inf16 / inf32) / std::log(2.0);
  std::cout << "|A_ab - A_ba^T| / |A_ab| at w = 1.5: " << e16 << " (16 around), " << e32 << " (32 around): order "
            << order << "; A(inf): " << inf16 << ", " << inf32 << ": order " << order_inf << "\n";
  EXPECT_GT(order, 1.3);
  EXPECT_GT(order_inf, 1.3);
  EXPECT_LT(e32, 0.006);
  EXPECT_LT(inf32, 0.006);
}

// One body in the multi-body solve: its drift (near field on its hull, far field) is the one-body
// solver's (solveHydroDatabase, another code path), freely floating with its RAOs.
TEST(BemMultiBody, OneBodysDriftIsTheOneBodySolversDrift) {
  BemOptions o;
  o.omega = {0.9, 1.5};
  o.heading = {0.0, kPi / 3};
  o.lid = true;
  MultiBodyHull a = cylinderAt("a", Vec3(0, 0, 0));
  const double mass = o.density * kPi;  // floats at its 1 m draft
  a.mass.diagonal() << mass, mass, mass, 0.4 * mass, 0.4 * mass, 0.5 * mass;
  const MultiBodyBemResult joint = solveMultiBody({a}, o);
  BemOptions one = o;
  one.reference_point = a.reference_point;
  one.mass = a.mass;
  const HydroDatabase alone = solveHydroDatabase(a.hull, one);
  ASSERT_EQ(joint.drift_near_field.size(), 2u);
  for (std::size_t h = 0; h < 2; ++h)
    for (std::size_t w = 0; w < 2; ++w) {
      const double scale = alone.drift_near_field[h][w].head<3>().norm();
      ASSERT_GT(scale, 0.0);
      // The same equations (the joint solve's panels in another order): round-off.
      EXPECT_LT((joint.drift_near_field[h][w] - alone.drift_near_field[h][w]).cwiseAbs().maxCoeff(), 1e-8 * scale);
      EXPECT_NEAR(joint.drift_far_field_group[h][w].x(), alone.drift_far_field[h][w][0], 1e-8 * scale);
      EXPECT_NEAR(joint.drift_far_field_group[h][w].y(), alone.drift_far_field[h][w][1], 1e-8 * scale);
    }
}

// Two fixed hemispheres of radius 1 m whose centres are 3 m apart. The far field sees the group
// only, the near field each hull: by momentum conservation the two bodies' near-field F_x, F_y
// sum to the group's far-field drift, within the near field's accuracy on a hemisphere (about
// 1 - 2 % at kR = 0.5 - 2 alone with 600 panels: tests/bem_near_field_drift_test.cpp).
TEST(BemMultiBody, BodiesNearFieldDriftsSumToTheGroupsFarField) {
  BemOptions o;
  o.omega = {2.2, 3.1};  // kR = 0.5, 1
  o.heading = {0.0, kPi / 3};
  o.lid = true;
  auto hemisphere = [](const std::string& name, const Vec3& c) {
    MultiBodyHull h;
    h.name = name;
    h.hull = makeSphere(1.0, 16, 32, c);
    h.reference_point = c;
    return h;
  };
  const MultiBodyBemResult r = solveMultiBody({hemisphere("a", Vec3(0, 0, 0)), hemisphere("b", Vec3(2.4, 1.8, 0))}, o);
  for (std::size_t h = 0; h < o.heading.size(); ++h)
    for (std::size_t w = 0; w < o.omega.size(); ++w) {
      const Eigen::VectorXd& near = r.drift_near_field[h][w];
      const Eigen::Vector2d sum = near.segment<2>(0) + near.segment<2>(6);
      const Eigen::Vector2d& far = r.drift_far_field_group[h][w];
      std::cout << "w = " << o.omega[w] << ", heading " << o.heading[h] << ": near a (" << near[0] << ", " << near[1]
                << "), b (" << near[6] << ", " << near[7] << "), sum (" << sum.x() << ", " << sum.y() << "), far ("
                << far.x() << ", " << far.y() << "): " << 100 * (sum - far).norm() / far.norm() << " %\n";
      EXPECT_LT((sum - far).norm(), 0.03 * far.norm()) << "w = " << o.omega[w] << ", heading " << o.heading[h];
    }
  // Mirror images about y = 0 in head seas: equal surge drift, opposite sway drift.
  BemOptions head = o;
  head.heading = {0.0};
  head.omega = {3.1};
  const MultiBodyBemResult m =
      solveMultiBody({hemisphere("a", Vec3(0, 1.5, 0)), hemisphere("b", Vec3(0, -1.5, 0))}, head);
  const Eigen::VectorXd& d = m.drift_near_field[0][0];
  EXPECT_NEAR(d[0], d[6], 1e-6 * std::abs(d[0]));
  EXPECT_NEAR(d[1], -d[7], 1e-6 * std::abs(d[0]));
  EXPECT_GT(std::abs(d[1]), 1e-3 * std::abs(d[0]));  // the bodies push each other sideways
}

}  // namespace
}  // namespace bhydro::bem
