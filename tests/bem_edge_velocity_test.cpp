// Velocity and quadrature on the panels next to a sharp edge (bem_edge_velocity.h) against the
// flow around a right-angled corner, whose velocity is singular at the edge.
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/bem_panel_velocities.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/wetted_surface.h"

using namespace bhydro;
using namespace bhydro::bem;

namespace {

constexpr double kLength = 4.0, kBeam = 2.0, kDraft = 1.0;
constexpr int kNx = 16, kNy = 8, kNz = 6;

// The flow round the keel edge y = B/2, z = -T of the box (Newman 1977, "Marine Hydrodynamics",
// sec. 4.9; Lamb 1932, art. 63): with Y = y - B/2, Z = z + T, r and theta = atan2(Y, Z) in
// [0, 3 pi / 2] (0 on the side, 3 pi / 2 on the bottom), phi = r^(2/3) cos(2 theta / 3), which
// has no normal velocity on either face; |grad phi|^2 = (4/9) r^(-2/3).
struct CornerFlow {
  double phi(const Vec3& x) const {
    const double Y = x.y() - 0.5 * kBeam, Z = x.z() + kDraft;
    double theta = std::atan2(Y, Z);
    if (theta < 0) theta += 2 * kPi;
    return std::pow(std::hypot(Y, Z), 2.0 / 3.0) * std::cos(2.0 * theta / 3.0);
  }
  Vec3 velocity(const Vec3& x) const {
    const double Y = x.y() - 0.5 * kBeam, Z = x.z() + kDraft;
    double theta = std::atan2(Y, Z);
    if (theta < 0) theta += 2 * kPi;
    const double r = std::hypot(Y, Z), s = (2.0 / 3.0) * std::pow(r, -1.0 / 3.0);
    const double vr = s * std::cos(2.0 * theta / 3.0), vt = -s * std::sin(2.0 * theta / 3.0);
    // e_r = (sin theta, cos theta), e_theta = (cos theta, -sin theta) in (Y, Z).
    return Vec3(0.0, vr * std::sin(theta) + vt * std::cos(theta), vr * std::cos(theta) - vt * std::sin(theta));
  }
};

// The panels along the keel edge y = B/2, z = -T away from the box's ends (whose vertical
// corners are edges too, and their first columns' stencils reach them): two columns off each end.
bool onTheKeelEdgeAwayFromTheEnds(const PanelMesh& p, std::size_t i) {
  const double dx = 2.0 * kLength / kNx;
  bool touches = false;
  for (const Vec3& v : p.vertices[i]) {
    if (std::abs(v.x()) > 0.5 * kLength - dx + 1e-9) return false;
    if (std::abs(v.y() - 0.5 * kBeam) < 1e-9 && std::abs(v.z() + kDraft) < 1e-9) touches = true;
  }
  return touches;
}

}  // namespace

// Every panel that touches a sharp edge of the box has points, their weights sum to its area and
// they lie on it; a sphere has none.
TEST(bemEdgeVelocity, PointsCoverTheEdgePanels) {
  const PanelMesh p = PanelMesh::fromTriangles(immersedMesh(makeBox(kLength, kBeam, kDraft, 0.5, kNx, kNy, kNz)));
  const PanelGradient grad(p);
  const EdgeVelocity& e = grad.edge();
  std::vector<double> weight(p.count(), 0.0);
  for (const EdgePoint& q : e.points()) {
    ASSERT_LT(q.panel, p.count());
    weight[q.panel] += q.weight;
    EXPECT_LT(std::abs((q.position - p.centroid[q.panel]).dot(p.normal[q.panel])), 1e-12) << "on the panel's plane";
    EXPECT_GT(q.weight, 0.0);
  }
  std::size_t touching = 0;
  for (std::size_t i = 0; i < p.count(); ++i) {
    if (onTheKeelEdgeAwayFromTheEnds(p, i)) {
      ++touching;
      EXPECT_TRUE(e.isEdgePanel(i)) << "panel " << i;
    }
    if (e.isEdgePanel(i)) EXPECT_NEAR(weight[i], p.area[i], 1e-12 * p.area[i]) << "panel " << i;
    else EXPECT_EQ(weight[i], 0.0) << "panel " << i;
  }
  EXPECT_EQ(touching, std::size_t(2 * 2 * (kNx - 4))) << "two triangles a column on each face";
  const PanelMesh sphere = PanelMesh::fromTriangles(immersedMesh(makeSphere(1.0, 12, 24)));
  EXPECT_TRUE(PanelGradient(sphere).edge().points().empty());
}

// The integral of |grad phi|^2 ~ r^(-2/3) over the first panel row on both faces of the edge:
// exactly (L') (4/9) 3 (h_side^(1/3) + h_bottom^(1/3)) for the strip of length L' and row heights
// h. The edge points rebuild the corner flow exactly (its r^(2/3) is in their basis); the
// centroid rule with the polynomial fit misses a fixed part of it (measured: 0.525 of it here,
// and the same fraction on any mesh, the rows' contribution scaling as h^(1/3)).
TEST(bemEdgeVelocity, CornerFlowQuadraticPressureIsExact) {
  const PanelMesh p = PanelMesh::fromTriangles(immersedMesh(makeBox(kLength, kBeam, kDraft, 0.5, kNx, kNy, kNz)));
  const PanelGradient grad(p);
  const CornerFlow flow;
  Eigen::VectorXcd phi(p.count()), vn(p.count());
  for (std::size_t i = 0; i < p.count(); ++i) {
    phi[Eigen::Index(i)] = flow.phi(p.centroid[i]);
    vn[Eigen::Index(i)] = flow.velocity(p.centroid[i]).dot(p.normal[i]);
  }
  const Eigen::MatrixXcd at_points = grad.edge().velocity(Eigen::MatrixXcd(phi), Eigen::MatrixXcd(vn)).front();
  const Eigen::MatrixXcd at_centroids = grad.velocity(phi, vn);
  double edge_rule = 0.0, centroid_rule = 0.0, worst_point = 0.0;
  for (std::size_t q = 0; q < grad.edge().points().size(); ++q) {
    const EdgePoint& e = grad.edge().points()[q];
    if (!onTheKeelEdgeAwayFromTheEnds(p, e.panel)) continue;
    const Vec3 exact = flow.velocity(e.position);
    edge_rule += at_points.row(Eigen::Index(q)).squaredNorm() * e.weight;
    worst_point = std::max(worst_point, (at_points.row(Eigen::Index(q)).transpose() - exact.cast<Complex>()).norm() / exact.norm());
  }
  for (std::size_t i = 0; i < p.count(); ++i)
    if (onTheKeelEdgeAwayFromTheEnds(p, i)) centroid_rule += at_centroids.row(Eigen::Index(i)).squaredNorm() * p.area[i];
  const double strip = kLength - 4.0 * kLength / kNx;
  const double exact = strip * (4.0 / 9.0) * 3.0 * (std::cbrt(kDraft / kNz) + std::cbrt(kBeam / kNy));
  std::cout << "first rows' int |v|^2 dS: exact " << exact << ", edge points " << edge_rule << ", centroid rule "
            << centroid_rule << "; worst point velocity error " << worst_point << "\n";
  EXPECT_LT(worst_point, 1e-8);
  EXPECT_NEAR(edge_rule, exact, 1e-8 * exact);
  EXPECT_LT(centroid_rule, 0.6 * exact) << "the centroid rule under-integrates the singularity";
}
