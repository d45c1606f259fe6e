// Coupled radiation and diffraction of bodies solved together (bhydro/coupled_radiation.h).
#include "bhydro/coupled_radiation.h"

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
    // One time grid for every block: that of the diagonal blocks' kernels (finest step, longest
    // decay), so the cross kernels are truncated no earlier than the bodies' own.
    KernelOptions ko = o.kernel;
    if (ko.time_step <= 0.0 || ko.duration <= 0.0) {
      double dt = 1e300, duration = 0.0;
      for (std::size_t a = 0; a < n; ++a) {
        const RetardationKernel k = computeRetardationKernel(r.omega, bem::dampingBlocks(r, a, a), o.kernel);
        dt = std::min(dt, k.dt);
        duration = std::max(duration, k.duration());
      }
      if (ko.time_step <= 0.0) ko.time_step = dt;
      if (ko.duration <= 0.0) ko.duration = duration;
    }
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) {
        RadiationModelOptions options;
        options.database_to_body = bodies[a]->meshToBody().orientation;
        const RetardationKernel k = computeRetardationKernel(r.omega, bem::dampingBlocks(r, a, b), ko);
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

}  // namespace bhydro
