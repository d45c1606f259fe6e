// The Bullet adapter: HydroWorld owns the wave field and the force models of every floating
// body and applies them inside each Bullet substep.
//
// How forces reach Bullet: Bullet applies gravity once per stepSimulation() and clears forces
// only after its last substep, so a force added with applyCentralForce() in a tick callback
// would pile up over the substeps. HydroWorld instead registers an internal *pre-tick*
// callback and, at the start of every substep of length h, changes each body's velocity by the
// impulse of its hydrodynamic wrench, (F h, M h): semi-implicit Euler, exactly as Bullet treats
// its own forces. tests/hydro_world_test.cpp proves that 1, 2 and 4 substeps per
// stepSimulation() give the same motion.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bhydro/force_model.h"
#include "bhydro/mesh.h"
#include "bhydro/waves.h"

class btDiscreteDynamicsWorld;
class btDynamicsWorld;
class btRigidBody;
class btCollisionShape;

namespace bhydro {

// A floating body as the hydrodynamics sees it. The Bullet body's centre-of-mass frame is the
// body frame: origin at the CG, axes the principal axes of inertia.
class FloatingBody {
 public:
  const std::string& name() const { return name_; }
  btRigidBody* rigidBody() const { return body_; }
  double mass() const { return mass_; }
  const TriangleMesh& hull() const { return hull_; }  // body axes

  BodyState state() const;
  // Mesh frame: the pose of the mesh's own coordinates (as loaded) in the world.
  Pose meshPose() const;
  const Pose& meshToBody() const { return mesh_to_body_; }  // mesh coordinates -> body axes

  void addForceModel(std::unique_ptr<ForceModel> model);
  const std::vector<std::unique_ptr<ForceModel>>& forceModels() const { return models_; }
  template <typename T>
  T* findForceModel() const {
    for (const auto& m : models_)
      if (auto* p = dynamic_cast<T*>(m.get())) return p;
    return nullptr;
  }
  // Infinite-frequency added mass A(inf), 6x6 about the CG in the *mesh* axes (as a
  // hydrodynamic database gives it). It enters the equations of motion implicitly
  // (docs/theory.md, "Added mass"), stable for any ratio of added to dry mass, while Bullet's
  // contact solver keeps seeing the body's own mass and inertia.
  void setAddedMass(const Mat6& added_mass_mesh_axes);
  bool hasAddedMass() const { return has_added_mass_; }
  const Mat6& addedMassBodyAxes() const { return added_mass_body_; }

  // The wrench of each component over the last substep (world axes, about the CG), by name.
  // Several models with one name (two springs) are summed.
  const std::vector<std::pair<std::string, Wrench>>& lastWrenches() const { return last_wrenches_; }

 private:
  friend class HydroWorld;
  std::string name_;
  btRigidBody* body_ = nullptr;
  double mass_ = 0.0;
  TriangleMesh hull_;
  Pose mesh_to_body_;
  bool has_added_mass_ = false;
  Mat6 added_mass_body_ = Mat6::Zero();
  std::vector<std::unique_ptr<ForceModel>> models_;
  std::vector<std::pair<std::string, Wrench>> last_wrenches_;
  double hull_radius_ = -1.0;  // m, farthest hull vertex from the CG (computed on first use)
};

// Something that joins bodies (a joint with its power take-off, bhydro/joints.h), owned by the
// HydroWorld and called after every Bullet substep, before the force models' endStep: a joint
// corrects the bodies' positions there and a power take-off accounts its energy. Its output
// channels are CSV columns NAME.<channel> (e.g. "pto.power").
class BodyCoupling {
 public:
  virtual ~BodyCoupling() = default;
  virtual const std::string& name() const = 0;
  virtual void afterSubstep(double dt) = 0;
  virtual std::vector<std::string> channelNames() const { return {}; }
  virtual void channelValues(std::vector<double>& /*out: appended, in channelNames() order*/) const {}
  // The value of one channel (NaN if the coupling has none of that name).
  double channel(const std::string& channel_name) const;
};

struct FloatingBodyDef {
  std::string name = "body";
  TriangleMesh mesh;                   // mesh coordinates
  Vec3 cg = Vec3::Zero();              // m, CG in mesh coordinates
  double mass = 1.0;                   // kg
  Mat3 inertia = Mat3::Identity();     // kg m^2, about the CG, mesh axes
  Pose mesh_pose;                      // where the mesh's origin and axes are in the world
  Vec3 linear_velocity = Vec3::Zero(); // m/s, initial, of the CG
  Vec3 angular_velocity = Vec3::Zero();// rad/s, initial
  bool collisions = true;              // give the body a convex-hull collision shape
  double friction = 0.5;
  double restitution = 0.1;
  bool add_froude_krylov = true;       // add the hydrostatic + Froude-Krylov model
  Mat6 added_mass = Mat6::Zero();      // A(inf), about the CG in mesh axes (zero: none)
  PressureTerms pressure_terms;        // its terms
};

class ThreadPool;

class HydroWorld {
 public:
  // Attaches to `world` (which it does not own) through its internal pre- and post-tick
  // callbacks, which it takes over: for work of your own at every substep use
  // setSubstepObserver().
  HydroWorld(btDiscreteDynamicsWorld* world, WaveField waves);
  ~HydroWorld();
  HydroWorld(const HydroWorld&) = delete;
  HydroWorld& operator=(const HydroWorld&) = delete;

  btDiscreteDynamicsWorld* dynamicsWorld() const { return world_; }
  const WaveField& waves() const { return waves_; }
  void setWaves(WaveField waves) { waves_ = std::move(waves); }

  // Creates a Bullet rigid body for the definition, adds it to the dynamics world (owned by
  // HydroWorld) and keeps it awake.
  FloatingBody& addBody(const FloatingBodyDef& def);
  // Makes an existing Bullet body float: `hull` in the body's centre-of-mass axes.
  FloatingBody& attachBody(const std::string& name, btRigidBody* body, TriangleMesh hull,
                           bool add_froude_krylov = true);

  std::vector<std::unique_ptr<FloatingBody>>& bodies() { return bodies_; }
  const std::vector<std::unique_ptr<FloatingBody>>& bodies() const { return bodies_; }
  FloatingBody* findBody(const std::string& name) const;

  // Infinite-frequency added mass across bodies (a multi-body database's 6N x 6N A(inf), about
  // each CG, each body's blocks in its mesh axes): the bodies' accelerations are then solved
  // jointly, (M + A) a = G over the group (docs/theory-radiation.md, "Several bodies"). The
  // group's diagonal blocks replace the bodies' own setAddedMass().
  void setCoupledAddedMass(const std::vector<FloatingBody*>& group, const Eigen::MatrixXd& added_mass_mesh_axes);

  // Takes ownership of a coupling (a joint); its name must be unique among couplings.
  BodyCoupling& addCoupling(std::unique_ptr<BodyCoupling> coupling);
  const std::vector<std::unique_ptr<BodyCoupling>>& couplings() const { return couplings_; }
  BodyCoupling* findCoupling(const std::string& name) const;

  // Advances by frame_dt in `substeps` equal Bullet substeps (stepSimulation(frame_dt,
  // substeps, frame_dt / substeps)). Throws bhydro::Error if a force turned non-finite.
  void step(double frame_dt, int substeps = 1);
  // Simulated time, s: the sum of the substeps taken so far.
  double time() const { return time_; }
  long substepCount() const { return substep_count_; }

  // Called after every substep (for recording at the substep rate).
  void setSubstepObserver(std::function<void(const HydroWorld&)> observer) { observer_ = std::move(observer); }

  // The error raised inside a substep, if any (when stepping Bullet directly).
  const std::string& error() const { return error_; }

  // Physics that refuses nonsense (docs/scene-format.md, "Runtime checks"): a substep whose
  // force models accelerate a point of a body's hull beyond max_acceleration (the wrench and
  // gravity, a + alpha x r at the hull point farthest from the CG), or a body moving faster
  // than max_speed (CG speed plus spin times that radius), stops the run with an Error naming
  // the body, the force component that contributes most and the time. 0 disables a check.
  struct RuntimeLimits {
    double max_acceleration = limits::kMaxAccelerationG * kDefaultGravity;  // m/s^2 (50 g)
    double max_speed = limits::kMaxSpeed;                                   // m/s
  };
  void setRuntimeLimits(const RuntimeLimits& limits) { limits_ = limits; }
  const RuntimeLimits& runtimeLimits() const { return limits_; }

  // Threads that compute the bodies' force models in each substep (Bullet's own step stays on
  // the calling thread): 0 = one per hardware thread (the default), 1 = the calling thread
  // alone. The results are bitwise the same for any count (docs/performance.md, "Many bodies").
  void setThreads(int threads);
  int threads() const { return threads_; }

 private:
  static void preTick(btDynamicsWorld* world, double dt);
  static void postTick(btDynamicsWorld* world, double dt);
  void applyForces(double dt);
  void computeBodyForces(std::size_t index, double dt, BodyState& state, Wrench& total, std::string& error);
  ForceContext contextFor(const FloatingBody& body, double dt) const;  // at the current time
  Wrench addedMassCorrection(const FloatingBody& body, const BodyState& state, const Wrench& forces) const;
  // The runtime limits on one body's state and total wrench; sets error_ when one is exceeded.
  void checkRuntimeLimits(const FloatingBody& body, const BodyState& state, const Wrench& total);
  struct CoupledAddedMass {
    std::vector<std::size_t> members;  // indices into bodies_
    Eigen::MatrixXd added_mass_body;   // 6N x 6N, each body's blocks in its body axes
  };
  std::vector<Wrench> coupledAddedMassCorrection(const CoupledAddedMass& group, const std::vector<BodyState>& states,
                                                 const std::vector<Wrench>& totals) const;
  Mat6 rigidMass(const FloatingBody& body, const Mat3& world_rotation) const;
  std::vector<CoupledAddedMass> coupled_added_mass_;

  btDiscreteDynamicsWorld* world_;
  WaveField waves_;
  std::vector<std::unique_ptr<FloatingBody>> bodies_;
  std::vector<std::unique_ptr<btRigidBody>> owned_bodies_;
  std::vector<std::unique_ptr<btCollisionShape>> owned_shapes_;
  double time_ = 0.0;
  long substep_count_ = 0;
  std::string error_;
  RuntimeLimits limits_;
  std::function<void(const HydroWorld&)> observer_;
  std::vector<std::unique_ptr<BodyCoupling>> couplings_;
  int threads_ = 0;                    // resolved in the constructor
  std::unique_ptr<ThreadPool> pool_;   // started at the first substep that uses it
};

}  // namespace bhydro
