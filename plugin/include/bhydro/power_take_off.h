// A linear power take-off (PTO) between two bodies, or a body and the world: a spring and a
// damper on the bodies' relative translation along an axis (a slider: a heaving point absorber's
// float on its spar) or their relative rotation about it (a hinge: a flap).
//
//   F = -k x_rel - c v_rel   on body A, along (or about) the axis; -F on body B
//   P = c v_rel^2            the power the damper absorbs (W), never negative
//
// (the linear PTO of WEC-Sim and of Falnes, "Ocean Waves and Oscillating Systems", 2002, ch. 3:
// mean absorbed power 1/2 c w^2 |x_rel|^2 in a regular wave). Pure physics: two body states in,
// two wrenches out; the Bullet adapter (bhydro/joints.h) calls it once per substep.
#pragma once

#include "bhydro/types.h"

namespace bhydro {

struct PowerTakeOffDef {
  double stiffness = 0.0;  // k: N/m (slider) or N m/rad (hinge), >= 0
  double damping = 0.0;    // c: N s/m (slider) or N m s/rad (hinge), >= 0
};

enum class PtoMotion { kTranslation, kRotation };

// The geometry, fixed in each body: the anchor point and the axis at the start, in each body's
// axes relative to its CG (for the world: world coordinates).
struct PtoGeometry {
  PtoMotion motion = PtoMotion::kTranslation;
  Vec3 anchor_in_a = Vec3::Zero();  // m, body A's axes, relative to its CG
  Vec3 anchor_in_b = Vec3::Zero();  // m, body B's axes (or the world)
  Vec3 axis_in_b = Vec3::UnitZ();   // unit, body B's axes (or the world): the reference axis
  Quat rest_rotation = Quat::Identity();  // q_B^-1 q_A at the start (rotation)
};

struct PtoResult {
  double x_rel = 0.0;   // m or rad: A relative to B along / about the axis, from the start
  double v_rel = 0.0;   // m/s or rad/s: its time derivative
  double force = 0.0;   // N or N m on A along the axis: -k x_rel - c v_rel
  double damping_force = 0.0;  // N or N m: -c v_rel
  double power = 0.0;   // W: c v_rel^2
  Wrench on_a, on_b;    // world axes, about each CG
};

class PowerTakeOff {
 public:
  // `a` and `b` are the states at the start (b: the world's, identity pose at the origin, at rest).
  PowerTakeOff(const PowerTakeOffDef& def, PtoMotion motion, const Vec3& anchor_world, const Vec3& axis_world,
               const BodyState& a, const BodyState& b);
  const PowerTakeOffDef& def() const { return def_; }
  const PtoGeometry& geometry() const { return geometry_; }
  // The relative coordinate and rate alone (for energy accounting).
  void kinematics(const BodyState& a, const BodyState& b, double& x_rel, double& v_rel) const;
  PtoResult compute(const BodyState& a, const BodyState& b) const;

 private:
  PowerTakeOffDef def_;
  PtoGeometry geometry_;
};

// The world as body B: identity pose at the origin, at rest.
BodyState worldState();

}  // namespace bhydro
