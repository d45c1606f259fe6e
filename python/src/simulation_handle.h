// The object behind bhydro.Simulation: a scene's Simulation and what the renderer keeps between
// frames (render_bindings.cpp), destroyed before the simulation it reads.
#pragma once

#include <memory>
#include <string>

#include "bhydro/scene.h"

namespace bhydro::python {

struct SimulationHandle {
  std::unique_ptr<Simulation> sim;
  std::shared_ptr<void> renderer;  // render_bindings.cpp's cache (context, renderer, camera rig)
  FloatingBody& body(const pybind11::object& name_or_index) const;
};

}  // namespace bhydro::python
