// The fleet demo's scene for any number of bodies (demos/fleet.cpp): the demo uses 260, the
// many-bodies benchmark (bench/many_bodies_bench.cpp) 10 to 1000.
#pragma once

#include <nlohmann/json.hpp>

namespace bhydro::demos {

// `bodies` crates, barrels and small Wigley hulls (650-970 triangles each) in rows, in a
// 100-component directional sea at 240 Hz, over a sea bed.
nlohmann::json fleetScene(int bodies);

}  // namespace bhydro::demos
