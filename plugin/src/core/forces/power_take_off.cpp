#include "bhydro/power_take_off.h"

#include <cmath>
#include <sstream>

#include "bhydro/error.h"

namespace bhydro {

BodyState worldState() { return BodyState{}; }

PowerTakeOff::PowerTakeOff(const PowerTakeOffDef& def, PtoMotion motion, const Vec3& anchor_world,
                           const Vec3& axis_world, const BodyState& a, const BodyState& b)
    : def_(def) {
  if (!(def.stiffness >= 0.0) || !(def.damping >= 0.0) || !std::isfinite(def.stiffness) ||
      !std::isfinite(def.damping)) {
    std::ostringstream s;
    s << "power take-off: stiffness and damping must be finite and >= 0, got k = " << def.stiffness
      << ", c = " << def.damping;
    throw Error(s.str());
  }
  if (!(axis_world.norm() > 0.0) || !axis_world.allFinite()) throw Error("power take-off: the axis must be non-zero");
  geometry_.motion = motion;
  const Quat qa = a.pose.orientation.normalized(), qb = b.pose.orientation.normalized();
  geometry_.anchor_in_a = qa.conjugate() * (anchor_world - a.pose.position);
  geometry_.anchor_in_b = qb.conjugate() * (anchor_world - b.pose.position);
  geometry_.axis_in_b = qb.conjugate() * axis_world.normalized();
  geometry_.rest_rotation = qb.conjugate() * qa;
}

void PowerTakeOff::kinematics(const BodyState& a, const BodyState& b, double& x_rel, double& v_rel) const {
  const Quat qa = a.pose.orientation.normalized(), qb = b.pose.orientation.normalized();
  const Vec3 n = qb * geometry_.axis_in_b;  // the axis turns with B
  if (geometry_.motion == PtoMotion::kTranslation) {
    // x = (p_A - p_B) . n, the anchor points' separation along B's axis (zero at the start);
    // dx/dt = (v_pA - v_pB) . n + (p_A - p_B) . (w_B x n) exactly.
    const Vec3 ra = qa * geometry_.anchor_in_a, rb = qb * geometry_.anchor_in_b;
    const Vec3 d = (a.pose.position + ra) - (b.pose.position + rb);
    const Vec3 vd = (a.linear_velocity + a.angular_velocity.cross(ra)) - (b.linear_velocity + b.angular_velocity.cross(rb));
    x_rel = d.dot(n);
    v_rel = vd.dot(n) + d.dot(b.angular_velocity.cross(n));
  } else {
    // The rotation of A relative to B since the start, q = q_B^-1 q_A q_rest^-1, as an angle
    // about the axis (its twist: 2 atan2(q_vec . u, q_w)); the rate (w_A - w_B) . n.
    const Quat q = qb.conjugate() * qa * geometry_.rest_rotation.conjugate();
    x_rel = 2.0 * std::atan2(q.vec().dot(geometry_.axis_in_b), q.w());
    if (x_rel > kPi) x_rel -= 2.0 * kPi;
    if (x_rel < -kPi) x_rel += 2.0 * kPi;
    v_rel = (a.angular_velocity - b.angular_velocity).dot(n);
  }
}

PtoResult PowerTakeOff::compute(const BodyState& a, const BodyState& b) const {
  PtoResult r;
  kinematics(a, b, r.x_rel, r.v_rel);
  r.damping_force = -def_.damping * r.v_rel;
  r.force = -def_.stiffness * r.x_rel + r.damping_force;
  r.power = def_.damping * r.v_rel * r.v_rel;
  const Vec3 n = b.pose.orientation.normalized() * geometry_.axis_in_b;
  if (geometry_.motion == PtoMotion::kTranslation) {
    // Equal and opposite forces at the two anchor points.
    const Vec3 f = r.force * n;
    const Vec3 ra = a.pose.orientation.normalized() * geometry_.anchor_in_a;
    const Vec3 rb = b.pose.orientation.normalized() * geometry_.anchor_in_b;
    r.on_a.force = f;
    r.on_a.moment = ra.cross(f);
    r.on_b.force = -f;
    r.on_b.moment = rb.cross(-f);
  } else {
    r.on_a.moment = r.force * n;
    r.on_b.moment = -r.force * n;
  }
  return r;
}

}  // namespace bhydro
