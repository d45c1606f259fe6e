// The ferry hull generator (plugin/src/core/mesh/mesh_generators.cpp): closed and outward, its
// volume against the exact integral of its half-breadth, port-starboard symmetry panel by panel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bhydro/error.h"
#include "bhydro/mesh_generators.h"

namespace bhydro {
namespace {

TEST(FerryHullTest, ClosedOutwardAndAtTheGivenExtents) {
  TriangleMesh hull = makeFerryHull(FerrySpec{});
  MeshValidationOptions strict;
  strict.require_closed = true;
  const MeshReport report = validateMesh(hull, strict);
  EXPECT_TRUE(report.closed);
  EXPECT_FALSE(report.flipped);
  EXPECT_TRUE(report.non_manifold_edges.empty());
  Vec3 lo, hi;
  hull.boundingBox(lo, hi);
  const FerrySpec s;
  EXPECT_NEAR(lo.x(), -60.0, 1e-12);
  EXPECT_NEAR(hi.x(), 60.0, 1e-12);
  EXPECT_NEAR(hi.y(), 10.0, 1e-12);
  EXPECT_NEAR(lo.z(), -s.draft, 1e-12);
  EXPECT_NEAR(hi.z(), s.depth - s.draft + s.car_deck_height, 1e-12);
  // Divergence theorem: sum of S n over a closed surface vanishes.
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < hull.triangleCount(); ++i) sum += hull.areaNormal(i);
  EXPECT_LT(sum.norm(), 1e-12 * hull.totalArea());
}

TEST(FerryHullTest, VolumeApproachesTheExactIntegralOfTheHalfBreadth) {
  // Wall-sided: V = A_wp (depth + car_deck_height), A_wp = B (L_m + 2/3 L_e + L_r (1 - (1 - t)/3)).
  // The stations are chords of the parabolic ends, so the mesh volume lies below V by the
  // trapezoid error, -(L_e^3 / 12 n^2) max|b''| at most: 1 % at the default 48 columns,
  // 0.1 % at 160, and the error falls as 1 / n^2.
  FerrySpec s;
  const double exact = ferryWaterplaneArea(s) * (s.depth + s.car_deck_height);
  EXPECT_NEAR(exact, 20.0 * (70.0 + 20.0 + 20.0 * (1.0 - 0.4 / 3.0)) * 14.0, 1e-9);
  const double coarse = makeFerryHull(s).signedVolume();
  s.nx = 160;
  const double fine = makeFerryHull(s).signedVolume();
  EXPECT_LT(coarse, exact);
  EXPECT_LT(fine, exact);
  EXPECT_LT((exact - coarse) / exact, 1e-2);
  EXPECT_LT((exact - fine) / exact, 1e-3);
  EXPECT_GT((exact - coarse) / (exact - fine), 0.7 * (160.0 * 160.0) / (48.0 * 48.0));
}

TEST(FerryHullTest, PortAndStarboardAreMirrorImagesPanelByPanel) {
  const TriangleMesh hull = makeFerryHull(FerrySpec{});
  std::vector<std::array<double, 4>> port, starboard;  // centroid x, |y|, z and area
  for (std::size_t i = 0; i < hull.triangleCount(); ++i) {
    const Vec3 c = hull.centroid(i);
    if (std::abs(c.y()) < 1e-12) continue;  // none: a triangle on the centre plane
    (c.y() > 0 ? port : starboard).push_back({c.x(), std::abs(c.y()), c.z(), hull.area(i)});
  }
  ASSERT_EQ(port.size(), starboard.size());
  // Each port triangle has a starboard twin: the mirrored centroid and the same area.
  std::vector<bool> used(starboard.size(), false);
  for (const auto& p : port) {
    bool found = false;
    for (std::size_t j = 0; j < starboard.size() && !found; ++j) {
      const auto& q = starboard[j];
      if (used[j]) continue;
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) + std::abs(p[3] - q[3]) < 1e-9)
        used[j] = found = true;
    }
    EXPECT_TRUE(found) << "no twin of the port triangle at x = " << p[0] << ", |y| = " << p[1] << ", z = " << p[2];
  }
}

TEST(FerryHullTest, HalfBreadthFollowsTheParabolicEnds) {
  const FerrySpec s;
  EXPECT_DOUBLE_EQ(ferryHalfBreadth(s, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(ferryHalfBreadth(s, 60.0), 0.0);                 // stem
  EXPECT_DOUBLE_EQ(ferryHalfBreadth(s, -60.0), 6.0);                // transom, t B/2
  EXPECT_DOUBLE_EQ(ferryHalfBreadth(s, 45.0), 10.0 * (1 - 0.25));   // half way along the entrance
  EXPECT_DOUBLE_EQ(ferryHalfBreadth(s, 61.0), 0.0);
}

TEST(FerryHullTest, RejectsImpossibleParameters) {
  FerrySpec s;
  s.depth = 4.0;  // below the draft
  EXPECT_THROW(makeFerryHull(s), Error);
  s = FerrySpec{};
  s.entrance_length = 80.0;
  s.run_length = 50.0;  // no middle body
  EXPECT_THROW(makeFerryHull(s), Error);
  s = FerrySpec{};
  s.transom_fraction = 1.5;
  EXPECT_THROW(makeFerryHull(s), Error);
}

}  // namespace
}  // namespace bhydro

namespace bhydro {
namespace {

// Distinct values of one coordinate of a mesh's vertices (within 1e-12), sorted.
std::vector<double> distinct(const TriangleMesh& m, int axis) {
  std::vector<double> v;
  for (const Vec3& p : m.vertices) v.push_back(p[axis]);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }), v.end());
  return v;
}

// grading = 1: cosine spacing of the cylinder's wetted side rows, z_j = -T + T (1 - cos(pi j/n))/2,
// so the row at the bilge is T (1 - cos(pi/n))/2 high (0.0955 T for n = 5 against 0.2 T), the
// keel's rings r_m = R sin(pi m / 2 M) (outer ring R (1 - cos(pi / 2M)) wide); closed and outward,
// the same panel count.
TEST(GradedGenerators, CylinderRowsFollowTheCosineSpacing) {
  CylinderSpec s;
  s.side_submerged = 5;
  s.bottom_rings = 4;
  const std::size_t uniform_count = makeVerticalCylinder(s).triangles.size();
  s.grading = 1.0;
  TriangleMesh hull = makeVerticalCylinder(s);
  EXPECT_EQ(hull.triangles.size(), uniform_count);
  MeshValidationOptions strict;
  strict.require_closed = true;
  const MeshReport report = validateMesh(hull, strict);
  EXPECT_TRUE(report.closed);
  EXPECT_FALSE(report.flipped);
  const std::vector<double> z = distinct(hull, 2);
  ASSERT_GE(z.size(), 7u);
  for (int j = 0; j <= 5; ++j) EXPECT_NEAR(z[std::size_t(j)], -1.0 + 0.5 * (1.0 - std::cos(kPi * j / 5.0)), 1e-12) << j;
  // Radii of the keel's vertices.
  std::vector<double> r;
  for (const Vec3& p : hull.vertices)
    if (std::abs(p.z() + 1.0) < 1e-12) r.push_back(std::hypot(p.x(), p.y()));
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), r.end());
  ASSERT_EQ(r.size(), 5u);
  for (int m = 0; m <= 4; ++m) EXPECT_NEAR(r[std::size_t(m)], std::sin(kPi * m / 8.0), 1e-9) << m;
  s.grading = 1.5;
  EXPECT_THROW(makeVerticalCylinder(s), Error);
}

// The graded box keeps its extents and faces (the nodes move along them), is symmetric about
// x = 0 and y = 0 (the node positions are), and half grading lies between uniform and cosine.
TEST(GradedGenerators, BoxFacesGradedTowardsTheirEdges) {
  TriangleMesh box = makeBox(2.0, 1.0, 0.5, 0.3, 6, 4, 4, 0.5);
  MeshValidationOptions strict;
  strict.require_closed = true;
  EXPECT_TRUE(validateMesh(box, strict).closed);
  const std::vector<double> x = distinct(box, 0);
  ASSERT_EQ(x.size(), 7u);
  for (int i = 0; i <= 6; ++i) {
    const double s = i / 6.0;
    EXPECT_NEAR(x[std::size_t(i)], -1.0 + 2.0 * (0.5 * s + 0.25 * (1.0 - std::cos(kPi * s))), 1e-12) << i;
    EXPECT_NEAR(x[std::size_t(i)], -x[std::size_t(6 - i)], 1e-12);
  }
  EXPECT_THROW(makeBox(2.0, 1.0, 0.5, 0.3, 6, 4, 4, -0.1), Error);
}

}  // namespace
}  // namespace bhydro
