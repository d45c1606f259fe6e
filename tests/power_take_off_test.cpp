// The linear power take-off (plugin/src/core/forces/power_take_off.cpp): its relative coordinate
// and rate for a slider and a hinge, F = -k x - c v, P = c v^2, equal and opposite wrenches.
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/error.h"
#include "bhydro/mesh.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/power_take_off.h"

namespace bhydro {
namespace {

BodyState at(const Vec3& p) {
  BodyState s;
  s.pose.position = p;
  return s;
}

TEST(PowerTakeOff, SliderRelativeMotionForceAndPower) {
  const PowerTakeOffDef def{1000.0, 500.0};
  // A above B, the axis z, the anchor 1 m to the side of A's CG.
  BodyState a = at(Vec3(0, 0, 1)), b = at(Vec3(0, 0, -2));
  const PowerTakeOff pto(def, PtoMotion::kTranslation, Vec3(1, 0, 0), Vec3(0, 0, 2), a, b);
  a.pose.position.z() += 0.3;
  a.linear_velocity = Vec3(0.7, 0, 0.2);  // the sideways part does not count
  b.linear_velocity = Vec3(0, 0, -0.1);
  const PtoResult r = pto.compute(a, b);
  EXPECT_NEAR(r.x_rel, 0.3, 1e-12);
  EXPECT_NEAR(r.v_rel, 0.3, 1e-12);
  EXPECT_NEAR(r.force, -1000.0 * 0.3 - 500.0 * 0.3, 1e-9);
  EXPECT_NEAR(r.power, 500.0 * 0.09, 1e-9);
  EXPECT_LT((r.on_a.force + r.on_b.force).norm(), 1e-12);
  EXPECT_NEAR(r.on_a.force.z(), r.force, 1e-9);
  // At the anchor, 1 m in +x of A's CG: moment r x F = (1, 0, 0) x (0, 0, F) = (0, -F, 0).
  EXPECT_NEAR(r.on_a.moment.y(), -r.force, 1e-9);
  // The world as B.
  const PowerTakeOff to_world(def, PtoMotion::kTranslation, Vec3::Zero(), Vec3::UnitZ(), at(Vec3::Zero()), worldState());
  EXPECT_NEAR(to_world.compute(at(Vec3(0, 0, -0.25)), worldState()).x_rel, -0.25, 1e-12);
}

TEST(PowerTakeOff, HingeAngleAboutItsAxis) {
  const PowerTakeOffDef def{2e4, 1e4};
  BodyState a = at(Vec3(2, 0, 0)), b = at(Vec3(-2, 0, 0));
  const PowerTakeOff pto(def, PtoMotion::kRotation, Vec3::Zero(), Vec3::UnitY(), a, b);
  // A turned 0.2 rad about y and 0.05 about x (the second is not the hinge's); rates likewise.
  a.pose.orientation = Quat(Eigen::AngleAxisd(0.2, Vec3::UnitY()));
  a.angular_velocity = Vec3(0.05, 0.4, 0);
  const PtoResult r = pto.compute(a, b);
  EXPECT_NEAR(r.x_rel, 0.2, 1e-12);
  EXPECT_NEAR(r.v_rel, 0.4, 1e-12);
  EXPECT_NEAR(r.on_a.moment.y(), -2e4 * 0.2 - 1e4 * 0.4, 1e-9);
  EXPECT_LT((r.on_a.moment + r.on_b.moment).norm(), 1e-12);
  EXPECT_TRUE(r.on_a.force.isZero());
  EXPECT_NEAR(r.power, 1e4 * 0.16, 1e-9);
}

TEST(PowerTakeOff, BadDefinitionsAreErrors) {
  EXPECT_THROW(PowerTakeOff({-1.0, 0.0}, PtoMotion::kTranslation, Vec3::Zero(), Vec3::UnitZ(), worldState(), worldState()),
               Error);
  EXPECT_THROW(PowerTakeOff({0.0, 1.0}, PtoMotion::kTranslation, Vec3::Zero(), Vec3::Zero(), worldState(), worldState()),
               Error);
}

// The ring float's generator: closed, outward, the volume of the ring.
TEST(PowerTakeOff, AnnulusGeneratorIsAClosedRing) {
  AnnulusSpec s;
  s.inner_radius = 2.0;
  s.outer_radius = 4.0;
  s.draft = 1.5;
  s.freeboard = 1.0;
  s.circumferential = 64;
  TriangleMesh m = makeAnnularCylinder(s);
  MeshValidationOptions closed;
  closed.require_closed = true;
  closed.fix_orientation = false;
  const MeshReport report = validateMesh(m, closed);
  EXPECT_TRUE(report.closed);
  // The 64-gon ring's area times the height; positive, so the triangles face out.
  const double ring = 0.5 * 64 * std::sin(2 * kPi / 64) * (16.0 - 4.0);
  EXPECT_NEAR(m.signedVolume(), ring * 2.5, 1e-9 * ring);
}

}  // namespace
}  // namespace bhydro
