// Coupled radiation and diffraction of bodies solved together (bhydro/coupled_radiation.h).
#include "bhydro/coupled_radiation.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <memory>

#include "bhydro/diffraction_model.h"
#include "bhydro/error.h"
#include "bhydro/radiation_models.h"
#include "bhydro/state_space_fit.h"

namespace bhydro {
namespace {

// The memory force on one body from another body's motion: the one-body memory model of the
// kernel K_ab fed with the *source* body's velocity (its frame, heading-fixed, is the source's;
// for the small relative yaw of bodies that move together the difference is second order).
class CrossRadiationModel : public ForceModel {
 public:
  CrossRadiationModel(std::unique_ptr<ForceModel> inner, const FloatingBody* source)
      : inner_(std::move(inner)), source_(source) {}
  std::string name() const override { return "radiation_memory"; }
  Wrench compute(const ForceContext& context) override { return inner_->compute(fromSource(context)); }
  void endStep(const ForceContext& context) override { inner_->endStep(fromSource(context)); }

 private:
  ForceContext fromSource(ForceContext c) const {
    c.state = source_->state();
    c.mass = source_->mass();
    return c;
  }
  std::unique_ptr<ForceModel> inner_;
  const FloatingBody* source_;
};

std::unique_ptr<ForceModel> memoryModel(const RetardationKernel& kernel, const std::string& method,
                                        const RadiationModelOptions& options) {
  if (method == "convolution") return std::make_unique<RadiationConvolutionModel>(kernel, options);
  return std::make_unique<RadiationStateSpaceModel>(fitRadiationStateSpace(kernel), options);
}

}  // namespace

void addCoupledHydrodynamics(HydroWorld& world, const std::vector<FloatingBody*>& bodies,
                             const bem::MultiBodyBemResult& r, const CoupledHydrodynamicsOptions& o) {
  const std::size_t n = bodies.size();
  if (n != r.bodyCount())
    throw Error("coupled hydrodynamics: " + std::to_string(n) + " bodies for a solution of " +
                std::to_string(r.bodyCount()));
  if (o.radiation != "convolution" && o.radiation != "state_space" && o.radiation != "none")
    throw Error("coupled hydrodynamics: radiation must be \"convolution\", \"state_space\" or \"none\", got \"" +
                o.radiation + "\"");
  if (!r.has_added_mass_inf) throw Error("coupled hydrodynamics: the solution has no A(inf)");
  if (o.radiation != "none" && r.omega.size() < 3)
    throw Error("coupled hydrodynamics: radiation needs at least 3 frequencies");
  for (FloatingBody* b : bodies)
    if (!b) throw Error("coupled hydrodynamics: null body");
  world.setCoupledAddedMass(bodies, r.added_mass_inf);
  if (o.radiation != "none") {
    // One time grid for every block (computeCoupledRetardationKernels).
    const auto kernels = computeCoupledRetardationKernels(r.omega, r.damping, o.kernel);
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) {
        RadiationModelOptions options;
        options.database_to_body = bodies[a]->meshToBody().orientation;
        const RetardationKernel& k = kernels[a][b];
        std::unique_ptr<ForceModel> model = memoryModel(k, o.radiation, options);
        if (a == b)
          bodies[a]->addForceModel(std::move(model));
        else
          bodies[a]->addForceModel(std::make_unique<CrossRadiationModel>(std::move(model), bodies[b]));
      }
  }
  if (o.diffraction && !r.heading.empty()) {
    for (std::size_t a = 0; a < n; ++a) {
      const HydroDatabase db = bem::bodyDatabase(r, a, bodies[a]->meshPose().position);
      auto diffraction = std::make_unique<DiffractionModel>(db, world.waves());
      diffraction->setPhaseOrigin(bodies[a]->meshToBody().toWorld(Vec3::Zero()));
      bodies[a]->addForceModel(std::move(diffraction));
    }
  }
}

std::vector<bem::MultiBodyHull> multiBodyHulls(const HydroWorld& world) {
  std::vector<bem::MultiBodyHull> hulls;
  for (const auto& b : world.bodies()) {
    bem::MultiBodyHull h;
    h.name = b->name();
    h.hull = b->hull();
    const BodyState s = b->state();
    for (auto& v : h.hull.vertices) v = s.pose.toWorld(v);
    h.reference_point = s.pose.position;
    h.mass.topLeftCorner<3, 3>() = b->mass() * Mat3::Identity();
    // Bullet's body frame is the principal axes of inertia (hydro_world.h).
    const btVector3 inv = b->rigidBody()->getInvInertiaDiagLocal();
    const Mat3 R = s.pose.orientation.toRotationMatrix();
    h.mass.bottomRightCorner<3, 3>() = R * Vec3(1 / inv.x(), 1 / inv.y(), 1 / inv.z()).asDiagonal() * R.transpose();
    hulls.push_back(h);
  }
  return hulls;
}

}  // namespace bhydro
