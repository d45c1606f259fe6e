// harbour_leak: a small workboat (the "ferry" generator at 9 m) swept sideways onto a submerged
// rock ledge in front of a quay wall is holed by the blow (the "damage" key: a contact impulse
// above the threshold opens a hole at the contact point, damage_contacts.h), fills and sinks to
// the harbour bed (issue 10).
#include <cmath>

#include "bhydro/ferry_compartments.h"
#include "demo_registry.h"

namespace bhydro::demos {
namespace {

using nlohmann::json;

FerrySpec workboat() {
  FerrySpec f;
  f.length = 9.0;
  f.beam = 2.6;
  f.draft = 0.6;
  f.depth = 1.0;
  f.car_deck_height = 0.25;
  f.entrance_length = 2.0;
  f.run_length = 0.8;
  f.transom_fraction = 0.8;
  f.nx = 20;
  f.ny = 4;
  f.nz = 3;
  return f;
}

json scene() {
  const FerrySpec f = workboat();
  const double rho = 1025.0, depth = 4.5;
  const double mass = rho * ferryWaterplaneArea(f) * f.draft;
  // Her hull space: the middle body, keel to deck, 0.02 m inside the shell (a contact point on
  // the shell is then within FloodingModel::openHole's reach of it).
  const double x0 = -0.5 * f.length + f.run_length, x1 = 0.5 * f.length - f.entrance_length, e = 0.02;
  const double z_top = f.depth + f.car_deck_height - f.draft;
  json s;
  s["comment"] = "Demo 'harbour_leak' (demos/harbour_leak.cpp): a workboat holed on a submerged ledge sinks to the bed.";
  s["water"] = {{"density", rho}, {"depth", depth}};
  s["waves"] = {{"type", "regular"}, {"amplitude", 0.12}, {"period", 4.0}, {"heading_deg", 90.0}, {"ramp_s", 2.0}};
  s["dt"] = 0.01;
  s["duration"] = 35.0;
  s["output_interval"] = 0.05;
  s["bodies"] = json::array(
      {{{"name", "workboat"},
        {"mesh", {{"generator", "ferry"}, {"length", f.length}, {"beam", f.beam}, {"draft", f.draft}, {"depth", f.depth},
                  {"car_deck_height", f.car_deck_height}, {"entrance_length", f.entrance_length},
                  {"run_length", f.run_length}, {"transom_fraction", f.transom_fraction}, {"nx", f.nx},
                  {"ny", f.ny}, {"nz", f.nz}}},
        {"position", vec3(0.0, -3.0, 0.0)},
        {"mass", mass},
        {"cg", vec3(0.0, 0.0, -0.1)},
        {"gyration", vec3(0.4 * f.beam, 0.26 * f.length, 0.27 * f.length)},
        // Swept towards the quay (+y) at 1.4 m/s.
        {"velocity", vec3(0.0, 1.4, 0.0)},
        {"color", vec3(0.85, 0.25, 0.15)},
        {"damping", {{"linear", 0.15}, {"angular", 0.3}}},
        {"compartments", json::array({{{"name", "hull_space"},
                                       {"box", {{"min", vec3(x0 + e, -0.5 * f.beam + e, -f.draft + e)},
                                                {"max", vec3(x1 - e, 0.5 * f.beam - e, z_top - e)}}}}})},
        {"damage", {{"impulse_threshold", 4000.0}, {"hole_area", 0.5}}}}});
  // The quay wall, its rock ledge 0.2 m under calm water, and the bed.
  s["static"] = json::array({{{"name", "seabed"}, {"shape", "plane"}, {"position", vec3(0.0, 0.0, -depth)},
                              {"color", vec3(0.62, 0.58, 0.48)}},
                             {{"name", "ledge"}, {"shape", "box"}, {"size", vec3(30.0, 2.0, depth - 0.2)},
                              {"position", vec3(0.0, 1.0, -0.5 * (depth + 0.2))}, {"color", vec3(0.40, 0.38, 0.34)}},
                             {{"name", "quay"}, {"shape", "box"}, {"size", vec3(30.0, 6.0, depth + 1.5)},
                              {"position", vec3(0.0, 5.0, -0.5 * depth + 0.75)}, {"color", vec3(0.55, 0.53, 0.50)}}});
  s["render"] = {{"camera", {{"mode", "orbit"}, {"target", vec3(0.0, -2.0, -0.5)}, {"radius", 16.0},
                             {"height", 5.0}, {"period_s", 200.0}, {"start_deg", 230.0}, {"fov_deg", 45.0}}},
                 {"traces", json::array({{{"body", "workboat"}, {"quantity", "heave"}}})},
                 {"sun_elevation_deg", 35.0},
                 {"sun_azimuth_deg", 120.0}};
  return s;
}

const bool registered =
    registerDemo({"harbour_leak", "A workboat holed on a submerged ledge by the quay fills and sinks to the bed", scene});

}  // namespace
}  // namespace bhydro::demos
