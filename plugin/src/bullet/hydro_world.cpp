#include "bhydro/hydro_world.h"

#include <btBulletDynamicsCommon.h>

#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/froude_krylov_model.h"

namespace bhydro {
namespace {

Vec3 toEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
btVector3 toBullet(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Quat toEigen(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
btQuaternion toBullet(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }

// Rotation of a 6x6 quantity (force and moment, or translation and rotation): diag(R, R).
Mat6 blockRotation(const Mat3& R) {
  Mat6 T = Mat6::Zero();
  T.topLeftCorner<3, 3>() = R;
  T.bottomRightCorner<3, 3>() = R;
  return T;
}

}  // namespace

BodyState FloatingBody::state() const {
  BodyState s;
  const btTransform& t = body_->getCenterOfMassTransform();
  s.pose.position = toEigen(t.getOrigin());
  s.pose.orientation = toEigen(t.getRotation());
  s.linear_velocity = toEigen(body_->getLinearVelocity());
  s.angular_velocity = toEigen(body_->getAngularVelocity());
  return s;
}

Pose FloatingBody::meshPose() const {
  // world <- body <- mesh
  const BodyState s = state();
  Pose p;
  p.orientation = s.pose.orientation * mesh_to_body_.orientation;
  p.position = s.pose.position + s.pose.orientation * mesh_to_body_.position;
  return p;
}

void FloatingBody::setAddedMass(const Mat6& a) {
  if (!a.allFinite()) throw Error("body '" + name_ + "': added mass is not finite");
  // Mesh axes -> body axes: A_b = T A_m T^T with T = diag(R, R), R the mesh-to-body rotation.
  const Mat6 T = blockRotation(mesh_to_body_.orientation.toRotationMatrix());
  added_mass_body_ = T * (0.5 * (a + a.transpose())) * T.transpose();
  has_added_mass_ = !a.isZero();
}

void FloatingBody::addForceModel(std::unique_ptr<ForceModel> model) {
  if (!model) throw Error("body '" + name_ + "': null force model");
  models_.push_back(std::move(model));
}

HydroWorld::HydroWorld(btDiscreteDynamicsWorld* world, WaveField waves) : world_(world), waves_(std::move(waves)) {
  if (!world_) throw Error("HydroWorld needs a Bullet dynamics world");
  world_->setInternalTickCallback(&HydroWorld::preTick, this, true);
  world_->setInternalTickCallback(&HydroWorld::postTick, this, false);
}

HydroWorld::~HydroWorld() {
  for (auto& b : owned_bodies_) world_->removeRigidBody(b.get());
  world_->setInternalTickCallback(nullptr, nullptr, true);
  world_->setInternalTickCallback(nullptr, nullptr, false);
  for (auto& b : owned_bodies_) delete b->getMotionState();
}

FloatingBody& HydroWorld::addBody(const FloatingBodyDef& def) {
  if (findBody(def.name)) throw Error("two bodies are named '" + def.name + "'");
  if (!(def.mass > 0.0) || !std::isfinite(def.mass)) {
    std::ostringstream s;
    s << "body '" << def.name << "': mass must be positive, got " << def.mass << " kg";
    throw Error(s.str());
  }
  if (!def.inertia.allFinite()) throw Error("body '" + def.name + "': inertia is not finite");
  // Principal axes: Bullet takes a diagonal inertia in the body's centre-of-mass frame.
  const Mat3 I = 0.5 * (def.inertia + def.inertia.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
  Vec3 principal = eig.eigenvalues();
  Mat3 axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1.0;
  if (!(principal.minCoeff() > 0.0)) throw Error("body '" + def.name + "': inertia must be positive definite");
  if ((I - Mat3(I.diagonal().asDiagonal())).norm() <= 1e-12 * I.norm()) {
    // Already diagonal: keep the mesh axes (so that roll, pitch, yaw mean the mesh's).
    axes.setIdentity();
    principal = I.diagonal();
  }
  auto fb = std::make_unique<FloatingBody>();
  fb->name_ = def.name;
  fb->mass_ = def.mass;
  // body axes = axes^T (mesh - cg)
  const Quat q_axes(axes);
  fb->mesh_to_body_.orientation = q_axes.conjugate();
  fb->mesh_to_body_.position = -(q_axes.conjugate() * def.cg);
  fb->hull_ = def.mesh;
  for (auto& v : fb->hull_.vertices) v = fb->mesh_to_body_.toWorld(v);

  btCollisionShape* shape = nullptr;
  if (def.collisions) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const auto& v : fb->hull_.vertices) hull->addPoint(toBullet(v), false);
    hull->recalcLocalAabb();
    hull->optimizeConvexHull();
    Vec3 lo, hi;
    fb->hull_.boundingBox(lo, hi);
    hull->setMargin(std::min(0.02, 0.02 * (hi - lo).minCoeff()));
    shape = hull.get();
    owned_shapes_.push_back(std::move(hull));
  } else {
    auto empty = std::make_unique<btEmptyShape>();
    shape = empty.get();
    owned_shapes_.push_back(std::move(empty));
  }
  // CG pose in the world: world <- mesh <- body.
  const Quat body_orientation = def.mesh_pose.orientation * q_axes;
  const Vec3 cg_world = def.mesh_pose.toWorld(def.cg);
  btTransform start(toBullet(body_orientation), toBullet(cg_world));
  auto* motion = new btDefaultMotionState(start);
  btRigidBody::btRigidBodyConstructionInfo info(def.mass, motion, shape, toBullet(principal));
  info.m_friction = def.friction;
  info.m_restitution = def.restitution;
  // Hydrodynamic damping comes from the force models, never from Bullet's ad-hoc damping.
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearVelocity(toBullet(def.linear_velocity));
  body->setAngularVelocity(toBullet(def.angular_velocity));
  // Equations (1b) of the seed paper include w x I w: let Bullet integrate it implicitly.
  body->setFlags(body->getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  body->setActivationState(DISABLE_DEACTIVATION);  // bodies in water never sleep
  world_->addRigidBody(body.get());
  fb->body_ = body.get();
  owned_bodies_.push_back(std::move(body));
  if (def.add_froude_krylov) {
    WettedSurfaceOptions options;
    options.terms = def.pressure_terms;
    fb->addForceModel(std::make_unique<FroudeKrylovModel>(fb->hull_, options));
  }
  if (!def.added_mass.isZero()) fb->setAddedMass(def.added_mass);
  bodies_.push_back(std::move(fb));
  return *bodies_.back();
}

FloatingBody& HydroWorld::attachBody(const std::string& name, btRigidBody* body, TriangleMesh hull,
                                     bool add_froude_krylov) {
  if (!body) throw Error("attachBody('" + name + "'): null Bullet body");
  if (findBody(name)) throw Error("two bodies are named '" + name + "'");
  if (!(body->getInvMass() > 0.0)) throw Error("body '" + name + "' is static or kinematic: it cannot float");
  auto fb = std::make_unique<FloatingBody>();
  fb->name_ = name;
  fb->mass_ = 1.0 / body->getInvMass();
  fb->hull_ = std::move(hull);
  fb->body_ = body;
  body->setActivationState(DISABLE_DEACTIVATION);
  if (add_froude_krylov) fb->addForceModel(std::make_unique<FroudeKrylovModel>(fb->hull_));
  bodies_.push_back(std::move(fb));
  return *bodies_.back();
}

FloatingBody* HydroWorld::findBody(const std::string& name) const {
  for (const auto& b : bodies_)
    if (b->name() == name) return b.get();
  return nullptr;
}

void HydroWorld::step(double frame_dt, int substeps) {
  if (!(frame_dt > 0.0) || !std::isfinite(frame_dt)) {
    std::ostringstream s;
    s << "time step must be positive and finite, got dt = " << frame_dt << " s";
    throw Error(s.str());
  }
  if (substeps < 1) throw Error("substeps must be >= 1");
  world_->stepSimulation(frame_dt, substeps, frame_dt / substeps);
  if (!error_.empty()) throw Error(error_);
}

void HydroWorld::preTick(btDynamicsWorld* world, double dt) {
  auto* self = static_cast<HydroWorld*>(world->getWorldUserInfo());
  self->applyForces(dt);
}

ForceContext HydroWorld::contextFor(const FloatingBody& b, double dt) const {
  ForceContext c;
  c.time = time_;
  c.dt = dt;
  c.waves = &waves_;
  c.state = b.state();
  c.mass = b.mass_;
  return c;
}

void HydroWorld::postTick(btDynamicsWorld* world, double dt) {
  auto* self = static_cast<HydroWorld*>(world->getWorldUserInfo());
  self->time_ += dt;
  ++self->substep_count_;
  if (self->error_.empty()) {
    for (auto& b : self->bodies_) {
      const ForceContext c = self->contextFor(*b, dt);
      for (auto& m : b->models_) m->endStep(c);
    }
  }
  if (self->observer_) self->observer_(*self);
}

// Added mass, implicitly. With M the rigid-body mass matrix (world axes, about G), A = A(inf)
// rotated to the world, and G the generalised force of gravity and every force model at the
// start of the substep, the acceleration must be a = (M + A)^-1 G. Bullet will produce M^-1 G,
// so the wrench added is C = M a - G = -A (M + A)^-1 G: the -A(inf) a term of Cummins' equation
// (seed paper eq. 4) with a taken from the same step, not the previous one. Unlike an explicit
// -A a_previous, this stays stable when A exceeds M (light buoys, plates). Contacts are solved by
// Bullet afterwards with the body's own inertia.
Wrench HydroWorld::addedMassCorrection(const FloatingBody& b, const BodyState& s, const Wrench& forces) const {
  const Mat3 R = s.pose.orientation.normalized().toRotationMatrix();
  const Mat6 T = blockRotation(R);
  const Mat6 A = T * b.added_mass_body_ * T.transpose();
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = b.mass_ * Mat3::Identity();
  const btVector3 inv = b.body_->getInvInertiaDiagLocal();
  const Vec3 I_body(inv.x() > 0 ? 1.0 / inv.x() : 0.0, inv.y() > 0 ? 1.0 / inv.y() : 0.0,
                    inv.z() > 0 ? 1.0 / inv.z() : 0.0);
  M.bottomRightCorner<3, 3>() = R * I_body.asDiagonal() * R.transpose();
  Vec6 G;
  G << forces.force + b.mass_ * toEigen(world_->getGravity()), forces.moment;
  const Vec6 C = -A * (M + A).ldlt().solve(G);
  Wrench w;
  w.force = C.head<3>();
  w.moment = C.tail<3>();
  return w;
}

void HydroWorld::applyForces(double dt) {
  if (!error_.empty()) return;
  for (auto& b : bodies_) {
    const ForceContext c = contextFor(*b, dt);
    if (!c.state.pose.position.allFinite() || !c.state.pose.orientation.coeffs().allFinite() ||
        !c.state.linear_velocity.allFinite() || !c.state.angular_velocity.allFinite()) {
      std::ostringstream s;
      s << "body '" << b->name() << "' has a non-finite position or velocity at t = " << time_
        << " s (the step dt = " << dt << " s may be unstable for it)";
      error_ = s.str();
      return;
    }
    Wrench total;
    b->last_wrenches_.clear();
    for (auto& m : b->models_) {
      const Wrench w = m->compute(c);
      if (!w.force.allFinite() || !w.moment.allFinite()) {
        std::ostringstream s;
        s << "body '" << b->name() << "': force component '" << m->name() << "' became non-finite at t = " << time_
          << " s (the body state is non-finite or the step dt = " << dt << " s is unstable)";
        error_ = s.str();
        return;
      }
      total += w;
      bool merged = false;
      for (auto& [name, sum] : b->last_wrenches_)
        if (name == m->name()) {
          sum += w;
          merged = true;
        }
      if (!merged) b->last_wrenches_.emplace_back(m->name(), w);
    }
    if (b->has_added_mass_) {
      const Wrench am = addedMassCorrection(*b, c.state, total);
      total += am;
      b->last_wrenches_.emplace_back("added_mass", am);
    }
    checkRuntimeLimits(*b, c.state, total);
    if (!error_.empty()) return;
    // Impulse of the wrench over the substep (see the header for why not applyCentralForce).
    b->body_->applyCentralImpulse(toBullet(total.force * dt));
    b->body_->applyTorqueImpulse(toBullet(total.moment * dt));
  }
}

void HydroWorld::checkRuntimeLimits(const FloatingBody& b, const BodyState& s, const Wrench& total) {
  if (b.hull_radius_ < 0.0) {
    double r = 0.0;
    for (const auto& v : b.hull_.vertices) r = std::max(r, v.norm());
    const_cast<FloatingBody&>(b).hull_radius_ = r;
  }
  const double r = b.hull_radius_;
  const btMatrix3x3 inv = b.body_->getInvInertiaTensorWorld();
  auto angular = [&](const Vec3& m) { return toEigen(inv * toBullet(m)); };
  // The acceleration of the hull point farthest from the CG, bounded by |a| + |alpha| r.
  auto pointAcceleration = [&](const Wrench& w, const Vec3& extra) {
    return (w.force / b.mass_ + extra).norm() + angular(w.moment).norm() * r;
  };
  const Vec3 gravity = toEigen(world_->getGravity());
  const double speed = s.linear_velocity.norm() + s.angular_velocity.norm() * r;
  const double accel = pointAcceleration(total, gravity);
  const bool too_fast = limits_.max_speed > 0.0 && speed > limits_.max_speed;
  const bool too_hard = limits_.max_acceleration > 0.0 && accel > limits_.max_acceleration;
  if (!too_fast && !too_hard) return;
  std::string culprit = "none";
  double largest = -1.0;
  for (const auto& [name, w] : b.last_wrenches_) {
    const double a = pointAcceleration(w, Vec3::Zero());
    if (a > largest) {
      largest = a;
      culprit = name;
    }
  }
  std::ostringstream m;
  m << "body '" << b.name() << "' at t = " << time_ << " s: ";
  if (too_fast)
    m << "moves at " << speed << " m/s (CG and spin at the hull radius " << r << " m), beyond the limit of "
      << limits_.max_speed << " m/s";
  else
    m << "its hull accelerates at " << accel << " m/s^2 (" << accel / kDefaultGravity << " g), beyond the limit of "
      << limits_.max_acceleration / kDefaultGravity << " g";
  m << "; the largest force component is '" << culprit << "' (" << largest
    << " m/s^2 on the hull): the simulation is unstable or its input is not physical (dt, mass, inertia, CG, database)";
  error_ = m.str();
}

}  // namespace bhydro
