// The seam through which every force reaches a floating body (in the spirit of Jolt's step
// listeners): hydrostatics and Froude-Krylov, radiation, diffraction, roll damping, drag and
// moorings all implement ForceModel, and the Bullet adapter calls each at every substep.
// A ForceModel is pure physics: it sees a body state and the wave field, never Bullet.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bhydro/types.h"
#include "bhydro/waves.h"

namespace bhydro {

struct ForceContext {
  double time = 0.0;           // s, at the start of the substep
  double dt = 0.0;             // s, the substep
  const WaveField* waves = nullptr;
  BodyState state;             // CG pose and velocities, world axes
  double mass = 0.0;           // kg, the body's own (dry) mass
};

class ForceModel {
 public:
  virtual ~ForceModel() = default;
  // The force component's name in outputs ("froude_krylov", "spring", ...).
  virtual std::string name() const = 0;
  // The wrench on the body over this substep: world axes, moment about the CG.
  virtual Wrench compute(const ForceContext& context) = 0;
  // Called after the substep with the state at its end (for models with memory).
  virtual void endStep(const ForceContext& /*context_at_end*/) {}
  // Extra output channels of the model beyond its wrench (CSV columns NAME.<channel>, e.g. a
  // compartment's "hold.volume"); names fixed once the model is built, values after each substep.
  virtual std::vector<std::string> channelNames() const { return {}; }
  virtual void channelValues(std::vector<double>& /*out: appended, in channelNames() order*/) const {}
};

}  // namespace bhydro
