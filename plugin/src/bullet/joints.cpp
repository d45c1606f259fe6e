// Joints on Bullet's constraints, their position projection and their power take-off
// (bhydro/joints.h).
#include "bhydro/joints.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <sstream>

#include "bullet_conversions.h"
#include "bhydro/error.h"

namespace bhydro {
namespace {

enum class JointType { kFixed, kHinge, kSlider, kBall };

// A right-handed frame whose column `primary` (0: x, 2: z) is the axis.
Mat3 frameAlong(const Vec3& axis, int primary) {
  const Vec3 e1 = axis.normalized();
  const Vec3 helper = std::abs(e1.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 e2 = helper.cross(e1).normalized();
  const Vec3 e3 = e1.cross(e2);
  Mat3 m;
  if (primary == 0) {
    m.col(0) = e1;
    m.col(1) = e2;
    m.col(2) = e3;
  } else {
    m.col(0) = e2;
    m.col(1) = e3;
    m.col(2) = e1;
  }
  return m;
}

// The pose of a body's centre of mass (the world: identity).
Pose poseOf(const btRigidBody* body) {
  Pose p;
  if (!body) return p;
  const btTransform& t = body->getCenterOfMassTransform();
  p.position = toEigen(t.getOrigin());
  p.orientation = toEigen(t.getRotation()).normalized();
  return p;
}

BodyState stateOf(const FloatingBody* body) { return body ? body->state() : worldState(); }

// The rotation vector of a unit quaternion (angle times axis), |angle| <= pi.
Vec3 rotationVector(Quat q) {
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  const double s = q.vec().norm();
  if (s < 1e-300) return 2.0 * q.vec();
  return 2.0 * std::atan2(s, q.w()) / s * q.vec();
}

Quat exponential(const Vec3& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-300) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

class Joint;

// The power take-off's force on one of its bodies, a ForceModel named after the joint. Both
// sides read the joint's one evaluation per substep, made from both bodies' states at the start
// of the substep (before HydroWorld applies any body's impulse), so the forces are equal and
// opposite.
class PtoSideModel : public ForceModel {
 public:
  PtoSideModel(Joint* joint, bool side_a) : joint_(joint), side_a_(side_a) {}
  std::string name() const override;
  Wrench compute(const ForceContext& context) override;
  void endStep(const ForceContext& context) override;

 private:
  Joint* joint_;
  bool side_a_;
};

class Joint : public BodyCoupling {
 public:
  Joint(HydroWorld& world, const JointDef& def, JointType type, FloatingBody* a, FloatingBody* b)
      : world_(world), def_(def), type_(type), a_(a), b_(b) {
    btRigidBody* ra = a_->rigidBody();
    btRigidBody* rb = b_ ? b_->rigidBody() : nullptr;
    // The joint frame at the start (world): origin at the anchor, the hinge's axis its z, the
    // slider's its x (Bullet's conventions for the two constraints).
    const int primary = type == JointType::kSlider ? 0 : 2;
    const Mat3 frame_rotation = frameAlong(def.axis, primary);
    Pose frame;
    frame.position = def.anchor;
    frame.orientation = Quat(frame_rotation);
    frame_in_a_ = relative(poseOf(ra), frame);
    frame_in_b_ = relative(poseOf(rb), frame);
    const btTransform fa = toBullet(frame_in_a_), fb = toBullet(frame_in_b_);
    switch (type) {
      case JointType::kFixed:
        constraint_ = rb ? std::make_unique<btGeneric6DofSpring2Constraint>(*ra, *rb, fa, fb)
                         : std::make_unique<btGeneric6DofSpring2Constraint>(*ra, fa);
        break;
      case JointType::kHinge:
        constraint_ = rb ? std::make_unique<btHingeConstraint>(*ra, *rb, fa, fb) : std::make_unique<btHingeConstraint>(*ra, fa);
        break;
      case JointType::kSlider: {
        std::unique_ptr<btSliderConstraint> s =
            rb ? std::make_unique<btSliderConstraint>(*ra, *rb, fa, fb, true) : std::make_unique<btSliderConstraint>(*ra, fa, true);
        // Free along the axis (lower > upper), no rotation about it.
        s->setLowerLinLimit(1.0);
        s->setUpperLinLimit(-1.0);
        s->setLowerAngLimit(0.0);
        s->setUpperAngLimit(0.0);
        constraint_ = std::move(s);
        break;
      }
      case JointType::kBall:
        constraint_ = rb ? std::make_unique<btPoint2PointConstraint>(*ra, *rb, fa.getOrigin(), fb.getOrigin())
                         : std::make_unique<btPoint2PointConstraint>(*ra, fa.getOrigin());
        break;
    }
    // The joined bodies do not collide with each other (a float around its spar).
    world_.dynamicsWorld()->addConstraint(constraint_.get(), true);
    if (def.pto) {
      pto_.emplace(*def.pto, type == JointType::kSlider ? PtoMotion::kTranslation : PtoMotion::kRotation, def.anchor,
                   def.axis, stateOf(a_), stateOf(b_));
      a_->addForceModel(std::make_unique<PtoSideModel>(this, true));
      if (b_) b_->addForceModel(std::make_unique<PtoSideModel>(this, false));
      evaluate();
      pto_x_ = last_.x_rel;
    }
  }
  ~Joint() override { world_.dynamicsWorld()->removeConstraint(constraint_.get()); }

  const std::string& name() const override { return def_.name; }

  void afterSubstep(double dt) override {
    projectPositions();
    if (pto_) {
      // Energy absorbed, sum of P dt with P = c v_rel^2 of the substep's force; the damper's work
      // on the bodies, sum of -F_damp (x_rel(end) - x_rel(start)) from the bodies' actual
      // displacement. Over whole periods they agree to O((w dt)^2).
      double x = 0.0, v = 0.0;
      pto_->kinematics(stateOf(a_), stateOf(b_), x, v);
      energy_ += last_.power * dt;
      work_ += -last_.damping_force * (x - pto_x_);
      pto_x_ = x;
    }
  }

  std::vector<std::string> channelNames() const override {
    if (!pto_) return {};
    return {"x_rel", "v_rel", "force", "power", "energy", "work"};
  }
  void channelValues(std::vector<double>& out) const override {
    if (!pto_) return;
    out.insert(out.end(), {last_.x_rel, last_.v_rel, last_.force, last_.power, energy_, work_});
  }

  // The power take-off's wrench on one side, evaluated once per substep.
  Wrench ptoWrench(bool side_a) {
    if (!fresh_) evaluate();
    return side_a ? last_.on_a : last_.on_b;
  }
  void endSubstep() { fresh_ = false; }
  const std::string& ptoName() const { return def_.name; }

 private:
  static Pose relative(const Pose& body, const Pose& world_frame) {
    Pose p;
    p.orientation = body.orientation.conjugate() * world_frame.orientation;
    p.position = body.orientation.conjugate() * (world_frame.position - body.position);
    return p;
  }
  static btTransform toBullet(const Pose& p) { return btTransform(bhydro::toBullet(p.orientation), bhydro::toBullet(p.position)); }

  void evaluate() {
    last_ = pto_->compute(stateOf(a_), stateOf(b_));
    fresh_ = true;
  }

  // The joint's position error for the bodies' poses: the anchor frames F_A = T_A f_A and
  // F_B = T_B f_B must coincide in the joint's constrained directions.
  Eigen::VectorXd residual(const Pose& pa, const Pose& pb) const {
    const Vec3 oa = pa.toWorld(frame_in_a_.position), ob = pb.toWorld(frame_in_b_.position);
    const Quat qa = pa.orientation * frame_in_a_.orientation, qb = pb.orientation * frame_in_b_.orientation;
    const Mat3 Ra = qa.toRotationMatrix(), Rb = qb.toRotationMatrix();
    Eigen::VectorXd c;
    switch (type_) {
      case JointType::kBall:
        c = oa - ob;
        break;
      case JointType::kHinge:  // anchors together, z axes parallel
        c.resize(5);
        c << oa - ob, Ra.col(2).dot(Rb.col(0)), Ra.col(2).dot(Rb.col(1));
        break;
      case JointType::kSlider:  // no offset across B's x axis, no relative rotation
        c.resize(5);
        c << (oa - ob).dot(Rb.col(1)), (oa - ob).dot(Rb.col(2)), rotationVector(qb.conjugate() * qa);
        break;
      case JointType::kFixed:
        c.resize(6);
        c << oa - ob, rotationVector(qb.conjugate() * qa);
        break;
    }
    return c;
  }

 private:
  // Gauss-Newton on C(q) = 0 in the bodies' generalised coordinates (dx, dtheta per body, world
  // axes; dtheta turns the orientation by exp(dtheta)), mass-weighted: dq = -W J^T (J W J^T)^+ C
  // with W = diag(m^-1 L, D I^-1 D) per body (L, D: Bullet's linear and angular factors, so a
  // locked degree of freedom never moves). The Jacobian by central differences of C.
  void projectPositions() {
    btRigidBody* ra = a_->rigidBody();
    btRigidBody* rb = b_ ? b_->rigidBody() : nullptr;
    const int n = rb ? 12 : 6;
    Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n, n);
    auto weights = [&](const btRigidBody* body, int at) {
      const Vec3 lf = toEigen(body->getLinearFactor()), af = toEigen(body->getAngularFactor());
      W.block<3, 3>(at, at) = body->getInvMass() * Mat3(lf.asDiagonal());
      const btMatrix3x3& I = body->getInvInertiaTensorWorld();
      Mat3 inv;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) inv(i, j) = I[i][j];
      W.block<3, 3>(at + 3, at + 3) = af.asDiagonal() * inv * af.asDiagonal();
    };
    weights(ra, 0);
    if (rb) weights(rb, 6);
    Pose pa = poseOf(ra), pb = poseOf(rb);
    auto perturbed = [](Pose p, int k, double h) {
      if (k < 3) {
        p.position[k] += h;
      } else {
        Vec3 d = Vec3::Zero();
        d[k - 3] = h;
        p.orientation = (exponential(d) * p.orientation).normalized();
      }
      return p;
    };
    bool moved = false;
    for (int iteration = 0; iteration < 8; ++iteration) {
      const Eigen::VectorXd c = residual(pa, pb);
      if (c.cwiseAbs().maxCoeff() < 1e-12) break;
      Eigen::MatrixXd J(c.size(), n);
      const double h = 1e-6;
      for (int k = 0; k < n; ++k) {
        const bool on_a = k < 6;
        const int local = on_a ? k : k - 6;
        const Eigen::VectorXd plus = on_a ? residual(perturbed(pa, local, h), pb) : residual(pa, perturbed(pb, local, h));
        const Eigen::VectorXd minus = on_a ? residual(perturbed(pa, local, -h), pb) : residual(pa, perturbed(pb, local, -h));
        J.col(k) = (plus - minus) / (2.0 * h);
      }
      const Eigen::MatrixXd K = J * W * J.transpose();
      const Eigen::VectorXd lambda = K.completeOrthogonalDecomposition().solve(c);
      const Eigen::VectorXd dq = -W * J.transpose() * lambda;
      if (!dq.allFinite()) break;
      for (int body = 0; body < (rb ? 2 : 1); ++body) {
        Pose& p = body == 0 ? pa : pb;
        p.position += dq.segment<3>(6 * body);
        p.orientation = (exponential(dq.segment<3>(6 * body + 3)) * p.orientation).normalized();
      }
      moved = true;
    }
    if (!moved) return;
    ra->setCenterOfMassTransform(toBullet(pa));
    if (rb) rb->setCenterOfMassTransform(toBullet(pb));
  }

  HydroWorld& world_;
  JointDef def_;
  JointType type_;
  FloatingBody* a_;
  FloatingBody* b_;  // null: the world
  Pose frame_in_a_, frame_in_b_;
  std::unique_ptr<btTypedConstraint> constraint_;
  std::optional<PowerTakeOff> pto_;
  PtoResult last_;
  bool fresh_ = false;
  double pto_x_ = 0.0;   // x_rel at the end of the last substep
  double energy_ = 0.0;  // J, sum of c v_rel^2 dt
  double work_ = 0.0;    // J, the damper's work taken from the bodies
};

std::string PtoSideModel::name() const { return joint_->ptoName(); }
Wrench PtoSideModel::compute(const ForceContext&) { return joint_->ptoWrench(side_a_); }
void PtoSideModel::endStep(const ForceContext&) { joint_->endSubstep(); }

}  // namespace

BodyCoupling& addJoint(HydroWorld& world, const JointDef& def, const std::string& where) {
  JointType type;
  if (def.type == "fixed") type = JointType::kFixed;
  else if (def.type == "hinge") type = JointType::kHinge;
  else if (def.type == "slider") type = JointType::kSlider;
  else if (def.type == "ball") type = JointType::kBall;
  else throw Error(where + ".type must be \"fixed\", \"hinge\", \"slider\" or \"ball\", got \"" + def.type + "\"");
  if (def.name.empty()) throw Error(where + ".name must not be empty");
  FloatingBody* a = world.findBody(def.body_a);
  if (!a) throw Error(where + ".bodies[0] names no floating body ('" + def.body_a + "')");
  FloatingBody* b = nullptr;
  if (def.body_b != "world") {
    b = world.findBody(def.body_b);
    if (!b) throw Error(where + ".bodies[1] names no floating body ('" + def.body_b + "'; or \"world\")");
    if (b == a) throw Error(where + ".bodies joins body '" + def.body_a + "' to itself");
  }
  if (!def.anchor.allFinite()) throw Error(where + ".anchor must be finite");
  if (!(def.axis.norm() > 1e-12) || !def.axis.allFinite()) throw Error(where + ".axis must be a non-zero vector");
  if (world.findCoupling(def.name)) throw Error(where + ".name repeats the joint name '" + def.name + "'");
  if (def.pto && type != JointType::kHinge && type != JointType::kSlider)
    throw Error(where + ".pto: a power take-off needs a \"hinge\" or a \"slider\", not a \"" + def.type + "\"");
  try {
    return world.addCoupling(std::make_unique<Joint>(world, def, type, a, b));
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
}

}  // namespace bhydro
