// Several bodies in one panel solve (plugin/src/core/bem/multibody.cpp): far apart they are each
// alone; close together the 12 x 12 added mass is symmetric across bodies, the Haskind relation
// holds per body and the damping balances the energy radiated to infinity.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bhydro/bem_multibody.h"
#include "bhydro/mesh_generators.h"

namespace bhydro::bem {
namespace {

// A vertical cylinder of radius 1 m and draft 1 m, coarse, with its CG 0.3 m below the water.
MultiBodyHull cylinderAt(const std::string& name, const Vec3& where) {
  CylinderSpec s;
  s.radius = 1.0;
  s.draft = 1.0;
  s.freeboard = 0.5;
  s.circumferential = 16;
  s.side_submerged = 3;
  s.side_above = 1;
  s.bottom_rings = 2;
  s.deck_rings = 1;
  MultiBodyHull h;
  h.name = name;
  h.hull = makeVerticalCylinder(s);
  for (auto& v : h.hull.vertices) v += where;
  h.reference_point = where + Vec3(0, 0, -0.3);
  return h;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

TEST(BemMultiBody, BodiesFiftyDiametersApartEqualEachAlone) {
  BemOptions o;
  o.omega = {0.6, 1.0, 1.4};
  o.heading = {0.0, kPi / 3};
  o.lid = true;
  const MultiBodyHull a = cylinderAt("a", Vec3(0, 0, 0)), b = cylinderAt("b", Vec3(100.0, 0, 0));  // 50 D
  const MultiBodyBemResult both = solveMultiBody({a, b}, o);
  const MultiBodyBemResult alone_a = solveMultiBody({a}, o), alone_b = solveMultiBody({b}, o);
  double worst = 0.0;
  for (std::size_t w = 0; w < o.omega.size(); ++w) {
    for (std::size_t k = 0; k < 2; ++k) {
      const MultiBodyBemResult& alone = k == 0 ? alone_a : alone_b;
      const double ea = relative(both.block(both.added_mass[w], k, k), alone.added_mass[w]);
      const double eb = relative(both.block(both.damping[w], k, k), alone.damping[w]);
      double ex = 0.0;
      for (std::size_t h = 0; h < o.heading.size(); ++h)
        ex = std::max(ex, (both.excitation[h][w].segment<6>(Eigen::Index(6 * k)) - alone.excitation[h][w]).norm() /
                              alone.excitation[h][w].norm());
      worst = std::max({worst, ea, eb, ex});
      EXPECT_LT(ea, 1e-3) << "A, body " << k << ", w = " << o.omega[w];
      EXPECT_LT(eb, 1e-3) << "B, body " << k << ", w = " << o.omega[w];
      EXPECT_LT(ex, 1e-3) << "X, body " << k << ", w = " << o.omega[w];
    }
  }
  std::cout << "largest relative difference, 50 D apart vs alone: " << worst << "\n";
  EXPECT_LT(relative(both.block(both.added_mass_inf, 0, 0), alone_a.added_mass_inf), 1e-3);
}

TEST(BemMultiBody, CloseBodiesSymmetricHaskindAndEnergyBalance) {
  BemOptions o;
  o.omega = {0.9, 1.5};
  for (int h = 0; h < 36; ++h) o.heading.push_back(-kPi + 2 * kPi * h / 36.0);
  o.lid = true;
  // Two cylinders 3 m apart (a 1 m gap), the second off the x axis: no symmetry plane shared.
  const MultiBodyBemResult r =
      solveMultiBody({cylinderAt("a", Vec3(0, 0, 0)), cylinderAt("b", Vec3(2.4, 1.8, 0))}, o);
  ASSERT_EQ(r.added_mass[0].rows(), 12);
  for (std::size_t w = 0; w < o.omega.size(); ++w) {
    const double omega = o.omega[w], k = omega * omega / o.gravity;
    const Eigen::MatrixXd& A = r.added_mass[w];
    const Eigen::MatrixXd& B = r.damping[w];
    // The interaction blocks are large enough to matter, and A_ab = A_ba^T.
    EXPECT_GT(r.block(A, 0, 1).norm(), 0.02 * r.block(A, 0, 0).norm());
    EXPECT_LT((r.block(A, 0, 1) - r.block(A, 1, 0).transpose()).norm(), 1e-3 * r.block(A, 0, 1).norm());
    EXPECT_LT((r.block(B, 0, 1) - r.block(B, 1, 0).transpose()).norm(), 1e-3 * r.block(B, 0, 1).norm());
    // Haskind per body: the diffraction excitation against the radiation potentials.
    for (std::size_t h = 0; h < o.heading.size(); h += 5)
      for (std::size_t body = 0; body < 2; ++body) {
        const Eigen::VectorXcd x = r.excitation[h][w].segment<6>(Eigen::Index(6 * body));
        const Eigen::VectorXcd xh = r.haskind[h][w].segment<6>(Eigen::Index(6 * body));
        EXPECT_LT((x - xh).norm(), 0.01 * x.norm()) << "body " << body << ", heading " << o.heading[h];
      }
    // Energy: B = (k w / (2 pi rho g^2)) int_0^2pi Re(X X^H) dbeta in deep water (Newman 1976;
    // Falnes 2002, eq. 5.146 with J = rho g^2 / 4w), summed over the bodies' DOFs.
    Eigen::MatrixXd far = Eigen::MatrixXd::Zero(12, 12);
    const double dbeta = 2 * kPi / o.heading.size();
    for (std::size_t h = 0; h < o.heading.size(); ++h) {
      const Eigen::VectorXcd& x = r.excitation[h][w];
      far += (x * x.adjoint()).real() * dbeta;
    }
    far *= k * omega / (2 * kPi * o.density * o.gravity * o.gravity);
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

}  // namespace
}  // namespace bhydro::bem
