// The difference-frequency QTF of the panel solver (plugin/src/core/bem/qtf.cpp): its diagonal is
// the near-field mean drift, it is Hermitian, and its off-diagonal tends to the diagonal as the
// two frequencies meet.
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/bem_qtf.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/wetted_surface.h"

namespace bhydro::bem {
namespace {

constexpr double kRho = 1025.0, kG = 9.81;

TriangleMesh coarseCylinder() {
  CylinderSpec c;  // R = T = 1
  c.circumferential = 24;
  c.side_submerged = 4;
  c.bottom_rings = 3;
  return makeVerticalCylinder(c);
}

BemOptions cylinderOptions() {
  BemOptions o;
  for (double kr : {0.4, 0.7, 1.0, 1.3}) o.omega.push_back(std::sqrt(kr * kG));
  o.heading = {0.0, 0.5};
  o.reference_point = Vec3(0.0, 0.0, -0.3);
  o.compute_limits = false;
  o.progress = false;
  return o;
}

double largest(const DifferenceQtf& q) {
  double m = 0.0;
  for (const auto& h : q.values)
    for (const auto& row : h)
      for (const CVec6& t : row) m = std::max(m, t.cwiseAbs().maxCoeff());
  return m;
}

// The diagonal T(w, w) against the near-field mean drift of solveHydroDatabase on the same hull,
// all six components, to 1e-6 of the largest drift component; T(w_j, w_i) = conj(T(w_i, w_j)).
void checkDiagonalAndSymmetry(bool floating) {
  const TriangleMesh hull = coarseCylinder();
  BemOptions o = cylinderOptions();
  if (floating) {
    const Hydrostatics hs = computeHydrostatics(hull, o.reference_point);
    const double m = kRho * hs.volume, k2 = 0.5 * 0.5;
    o.mass.diagonal() << m, m, m, m * k2, m * k2, m * k2;
    o.extra_stiffness(0, 0) = 100.0;  // a soft surge spring, N/m
  }
  const HydroDatabase db = solveHydroDatabase(hull, o);
  const DifferenceQtf q = solveDifferenceQtf(hull, o, floating ? db.rao : std::vector<std::vector<CVec6>>{});
  ASSERT_EQ(q.values.size(), o.heading.size());
  double scale = 0.0;
  for (const auto& h : db.drift_near_field)
    for (const Vec6& d : h) scale = std::max(scale, d.cwiseAbs().maxCoeff());
  ASSERT_GT(scale, 0.0);
  for (std::size_t h = 0; h < o.heading.size(); ++h)
    for (std::size_t w = 0; w < o.omega.size(); ++w) {
      const CVec6& t = q.values[h][w][w];
      for (int d = 0; d < 6; ++d) {
        EXPECT_NEAR(t[d].real(), db.drift_near_field[h][w][d], 1e-6 * scale) << "heading " << h << " w " << w << " dof " << d;
        EXPECT_NEAR(t[d].imag(), 0.0, 1e-6 * scale);
      }
    }
  const double big = largest(q);
  for (std::size_t h = 0; h < o.heading.size(); ++h)
    for (std::size_t i = 0; i < o.omega.size(); ++i)
      for (std::size_t j = 0; j < o.omega.size(); ++j)
        EXPECT_LT((q.values[h][j][i] - q.values[h][i][j].conjugate()).cwiseAbs().maxCoeff(), 1e-12 * big);
  // Off the diagonal the QTF is a genuine pair quantity: complex, and of the size of the drift.
  EXPECT_GT(std::abs(q.values[0][0][1][0].imag()), 1e-3 * scale);
  EXPECT_LT(std::abs(q.values[0][0][1][0]), 10.0 * scale);
}

TEST(BemQtfTest, FixedCylinderDiagonalIsTheNearFieldDriftAndTheQtfIsHermitian) { checkDiagonalAndSymmetry(false); }

TEST(BemQtfTest, FloatingCylinderDiagonalIsTheNearFieldDriftAndTheQtfIsHermitian) { checkDiagonalAndSymmetry(true); }

// Continuity: T(w, w + dw) -> T(w, w) as dw -> 0 (the pair formula reduces to the mean drift).
TEST(BemQtfTest, OffDiagonalTendsToTheDiagonal) {
  const TriangleMesh hull = coarseCylinder();
  BemOptions o = cylinderOptions();
  const double w = std::sqrt(1.0 * kG);
  o.omega = {w, w * 1.001, w * 1.1};
  o.heading = {0.0};
  const DifferenceQtf q = solveDifferenceQtf(hull, o);
  const double d = q.values[0][0][0][0].real();
  EXPECT_NEAR(std::abs(q.values[0][0][1][0]), d, 0.01 * std::abs(d));
  // Newman's approximation, the mean of the two drifts, is close to it for a 10 % separation
  // (the slow-drift regime), though not equal (T is complex off the diagonal).
  const double newman = 0.5 * (d + q.values[0][2][2][0].real());
  EXPECT_NEAR(std::abs(q.values[0][0][2][0]), std::abs(newman), 0.25 * std::abs(newman));
  EXPECT_GT(std::abs(q.values[0][0][2][0].imag()), 1e-4 * std::abs(d));
}

}  // namespace
}  // namespace bhydro::bem
