// Hydrodynamics of bodies solved together (bhydro/bem_multibody.h) in the time domain: the
// 6N x 6N infinite-frequency added mass solved jointly with the bodies' accelerations
// (HydroWorld::setCoupledAddedMass), the radiation memory of every body's motion on every body,
//   F_a(t) = -sum_b int_0^t K_ab(tau) v_b(t - tau) d tau,   K_ab(t) = (2/pi) int B_ab(w) cos(w t) dw
// (Cummins 1962 across bodies; docs/theory-radiation.md, "Several bodies"), by convolution or
// state space per block, and each body's diffraction from the joint solve.
#pragma once

#include <string>
#include <vector>

#include "bhydro/bem_multibody.h"
#include "bhydro/hydro_world.h"
#include "bhydro/radiation_kernel.h"

namespace bhydro {

struct CoupledHydrodynamicsOptions {
  std::string radiation = "convolution";  // "convolution", "state_space" or "none" (A(inf) only)
  bool diffraction = true;                // each body's diffraction force from the joint solve
  KernelOptions kernel;                   // time_step, duration: 0 = from the diagonal blocks' decay
};

// `bodies[b]` is body b of the solution (its hull placed in the world with the mesh axes parallel
// to the world's, as at the start of the simulation, the reference point its CG). Adds to each
// the memory models (named "radiation_memory"), the diffraction model and the group's A(inf).
void addCoupledHydrodynamics(HydroWorld& world, const std::vector<FloatingBody*>& bodies,
                             const bem::MultiBodyBemResult& solution, const CoupledHydrodynamicsOptions& options = {});

// The world's bodies where they are now, as the joint panel solve takes them
// (bem::solveMultiBody; `bhydro bem SCENE.json`): each hull in world coordinates, its CG the
// reference point, its mass and its inertia (the principal moments turned to world axes,
// R diag(I) R^T) as the mass matrix about the CG.
std::vector<bem::MultiBodyHull> multiBodyHulls(const HydroWorld& world);

}  // namespace bhydro
