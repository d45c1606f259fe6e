// The bridge between the physics and the renderer: builds frame descriptions
// (bhydro_render/frame.h) from a Simulation, so that the renderer itself never sees one. A
// SceneLook is captured once per clip; a Frame per picture, either from the Simulation's
// current state or from recorded body states (a replay) and the scene.
#pragma once

#include <memory>
#include <vector>

#include "bhydro/scene.h"
#include "bhydro_render/frame.h"

namespace bhydro::render {

// The parts of the simulation that stay the same over a clip: body names, hulls (body axes),
// mesh frames and colours, static bodies, the wave field, the water depth, and the title (the
// scene's render.title, else the scene file's name without its directory and extension).
std::shared_ptr<const SceneLook> captureLook(const Simulation& sim);

// The current state of every body (CG pose, velocities), in the look's order.
std::vector<BodyState> bodyStates(const Simulation& sim);

// A frame at time t with the bodies in `states`, and what follows from the scene and the poses
// alone: the mooring lines (point-to-point springs) and the declared openings to the sea open
// at t. This is all a replay of a CSV has.
Frame frameFromStates(const std::shared_ptr<const SceneLook>& look, const SceneDef& scene, double t,
                      std::vector<BodyState> states);

// Adds to `frame` what only the running simulation knows: the water in flooded compartments
// (drawn at the frame's poses), the holes collisions opened, and, when the Froude-Krylov models
// record them (enablePressureRecording), the triangle pressures and the waterline.
void addSimulationState(const Simulation& sim, Frame& frame);

// Appends the water of every non-empty compartment of `flooding` with its body at `body_pose`
// (world axes) to `water`.
void appendCompartmentWater(const FloodingModel& flooding, const Pose& body_pose, TriangleMesh& water);

// The CSV column of every compartment's water volume, per body ("" for a body without
// compartments): NAME.COMPARTMENT.volume, as CsvRecorder writes it.
std::vector<std::vector<std::string>> compartmentVolumeColumns(const Simulation& sim);

// The frame of the simulation now: frameFromStates() of its current states, then
// addSimulationState().
Frame captureFrame(const Simulation& sim, const std::shared_ptr<const SceneLook>& look);

// Asks every body's Froude-Krylov model to record its triangle pressures and waterline, which
// the pressure view draws. Recording is output only: the forces are the same.
void enablePressureRecording(Simulation& sim);

}  // namespace bhydro::render
