// Joints between floating bodies, or a body and the world, on Bullet's constraints, with an
// optional linear power take-off (bhydro/power_take_off.h) on a hinge or a slider
// (scene key "joints", docs/scene-format.md).
//
// Each joint is a Bullet constraint (btGeneric6DofSpring2Constraint locked in all six axes for
// "fixed", btHingeConstraint, btSliderConstraint, btPoint2PointConstraint for "ball"), which
// keeps the bodies' velocities consistent in Bullet's solver, plus a position projection after
// every substep (nonlinear Gauss-Seidel, E. Catto, "Modeling and Solving Constraints", GDC 2009;
// Box2D's solvePositionConstraints): a few Gauss-Newton steps, weighted by the bodies' inverse
// mass and inertia, on the joint's position error C(q_A, q_B) = 0 remove the second-order drift
// that a velocity-level solver leaves (|w|^2 r dt^2 per step), so a hinge's anchor points stay
// together to about 1e-9 m rather than 1e-4 m over a long wave run.
//
// The power take-off acts as a force model on each of its bodies (named after the joint): its
// forces go through the implicit added mass with the hydrodynamic forces. The constraint's own
// reactions are Bullet's, with the bodies' dry mass and inertia (docs/theory-radiation.md).
#pragma once

#include <optional>
#include <string>

#include "bhydro/hydro_world.h"
#include "bhydro/power_take_off.h"

namespace bhydro {

struct JointDef {
  std::string name;                 // unique; CSV columns NAME.power, ...
  std::string type;                 // "fixed", "hinge", "slider", "ball"
  std::string body_a;               // a floating body's name
  std::string body_b = "world";     // another body's name, or "world"
  Vec3 anchor = Vec3::Zero();       // m, world, at the start
  Vec3 axis = Vec3::UnitZ();        // world, at the start: the hinge's axis, the slider's direction
  std::optional<PowerTakeOffDef> pto;  // hinge and slider only
};

// Builds the joint between the named bodies of `world` at their current poses and adds it
// (a BodyCoupling) to the HydroWorld. Errors name the joint, the field and the value. `where`
// prefixes messages (e.g. "scene 'a.json': joints[0]").
BodyCoupling& addJoint(HydroWorld& world, const JointDef& def, const std::string& where);

}  // namespace bhydro
