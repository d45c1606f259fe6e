// Capsize (issue 10, "Checks"): the `flooding` demo's ferry (demos/scenes/flooding.json) at a
// reduced resolution capsizes with its collision gash open and stays upright with it closed,
// in the same beam sea.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bhydro/scene.h"

namespace bhydro {
namespace {

struct Outcome {
  double max_tilt_deg = 0.0;   // largest angle between the deck normal and the vertical
  double water = 0.0;          // m^3 in all compartments at the end
  double car_deck_water = 0.0; // m^3 on the car deck at the end
  double capsize_time = -1.0;  // s, when the tilt first passed 90 degrees
};

Outcome run(bool gash_open) {
  const std::string dir = std::string(BHYDRO_SOURCE_DIR) + "/demos/scenes";
  std::ifstream in(dir + "/flooding.json");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json scene = nlohmann::json::parse(text.str());
  // Coarse: 16 columns, 2 panels across, 2 rows below the waterline (about 300 triangles), and
  // a step of 0.05 s (the heave period is 4.7 s).
  auto& mesh = scene["bodies"][0]["mesh"];
  mesh["nx"] = 16;
  mesh["ny"] = 2;
  mesh["nz"] = 2;
  scene["dt"] = 0.05;
  scene["duration"] = 60.0;
  if (!gash_open) scene["bodies"][0]["openings"][0]["opens_at"] = 1e9;
  Simulation sim(parseScene(scene.dump(), "flooding.json (coarse)", dir));
  FloatingBody& ferry = *sim.hydro().bodies()[0];
  const auto* flooding = ferry.findForceModel<FloodingModel>();
  Outcome o;
  const int steps = static_cast<int>(std::lround(sim.scene().duration / sim.scene().dt));
  for (int i = 0; i < steps; ++i) {
    sim.step();
    const Vec3 deck_normal = ferry.meshPose().orientation * Vec3::UnitZ();
    const double tilt = std::acos(std::clamp(deck_normal.z(), -1.0, 1.0)) * 180.0 / kPi;
    o.max_tilt_deg = std::max(o.max_tilt_deg, tilt);
    if (tilt > 90.0 && o.capsize_time < 0.0) o.capsize_time = sim.time();
    if (o.capsize_time > 0.0 && sim.time() > o.capsize_time + 5.0) break;  // capsized: enough
  }
  o.water = flooding->waterVolume();
  for (std::size_t c = 0; c < flooding->compartmentCount(); ++c)
    if (flooding->definition().compartments[c].name == "car_deck") o.car_deck_water = flooding->compartment(c).volume;
  return o;
}

TEST(FloodingCapsizeTest, HoledFerryCapsizesIntactOneStaysUpright) {
  const Outcome holed = run(true);
  EXPECT_GT(holed.max_tilt_deg, 90.0);
  EXPECT_GT(holed.capsize_time, 5.0);        // after the gash opens
  EXPECT_GT(holed.car_deck_water, 100.0);    // with water on her car deck
  const Outcome intact = run(false);
  EXPECT_LT(intact.max_tilt_deg, 25.0);
  EXPECT_EQ(intact.water, 0.0);
  EXPECT_EQ(intact.car_deck_water, 0.0);
}

}  // namespace
}  // namespace bhydro
