// flooding: a 120 m ro-ro ferry (the "ferry" generator, mesh_generators.h) in beam seas, holed
// below the waterline on its weather side at t = 5 s (a collision gash into a wing of hold 2):
// the wing floods, she lists towards the damage, her car deck's side openings dip under and take
// water, the water runs to the low side over the whole car deck and she capsizes (issue 10).
#include <cmath>

#include "bhydro/ferry_compartments.h"
#include "demo_registry.h"

namespace bhydro::demos {
namespace {

using nlohmann::json;

json box(const Vec3& lo, const Vec3& hi) { return {{"min", vec3(lo.x(), lo.y(), lo.z())}, {"max", vec3(hi.x(), hi.y(), hi.z())}}; }

json scene() {
  FerrySpec f;
  f.nx = 32;
  f.ny = 4;
  f.nz = 4;
  const double rho = 1025.0;
  // Floating at her design draft: the exact displacement of the wall-sided hull, rho A_wp T.
  const double mass = rho * ferryWaterplaneArea(f) * f.draft;
  json s;
  s["comment"] = "Demo 'flooding' (demos/flooding.cpp): a ro-ro ferry holed in beam seas floods, lists, ships water "
                 "onto her car deck and capsizes.";
  s["water"] = {{"density", rho}, {"depth", 60.0}};
  // Beam seas from starboard (travelling towards +y), a little longer than her roll period.
  s["waves"] = {{"type", "regular"}, {"amplitude", 1.2}, {"period", 9.0}, {"heading_deg", 90.0}, {"ramp_s", 4.0}};
  s["dt"] = 0.02;
  s["duration"] = 40.0;
  s["output_interval"] = 0.1;
  // The standard layout (ferryCompartmentBoxes), hold 2 split by a centre-line bulkhead into
  // wings, so that flooding one of them lists her.
  json compartments = json::array();
  for (const FerryCompartmentBox& b : ferryCompartmentBoxes(f)) {
    if (b.name == "hold_2") {
      compartments.push_back({{"name", "hold_2_starboard"}, {"box", box(b.min, Vec3(b.max.x(), -0.05, b.max.z()))}});
      compartments.push_back({{"name", "hold_2_port"}, {"box", box(Vec3(b.min.x(), 0.05, b.min.z()), b.max)}});
    } else {
      compartments.push_back({{"name", b.name}, {"box", box(b.min, b.max)}});
    }
  }
  const auto boxes = ferryCompartmentBoxes(f);
  const FerryCompartmentBox& hold2 = boxes[3];
  const FerryCompartmentBox& car = boxes.back();
  const double x_hole = 0.5 * (hold2.min.x() + hold2.max.x());
  // The collision gash: 5 m wide, 3 m high in the starboard shell, 1 to 4 m below the waterline,
  // from t = 5 s.
  json openings = json::array({{{"name", "gash"}, {"from", "hold_2_starboard"}, {"to", "sea"},
                                {"position", vec3(x_hole, hold2.min.y(), -2.5)}, {"area", 15.0},
                                {"height", 3.0}, {"opens_at", 5.0}}});
  // The car deck's side openings (vents and open side shell of an open ro-ro deck), 0.2 m
  // above the car deck over most of its length, on both sides: water comes over them when the
  // sea at the side rises above them, and spills back out.
  const double z_sill = car.min.z() + 0.2;
  json edges = json::array();
  for (double side : {-1.0, 1.0})
    edges.push_back({{"name", side < 0 ? "car_deck_starboard" : "car_deck_port"},
                     {"from", "car_deck"},
                     {"to", "sea"},
                     {"a", vec3(car.min.x() + 2.0, side * car.max.y(), z_sill)},
                     {"b", vec3(car.max.x() - 2.0, side * car.max.y(), z_sill)}});
  // A tender ro-ro: KM = T/2 + I_T / V = 8.25 m above the keel, KG 8.0 m, GM 0.25 m intact
  // (her large freeboard to the upper deck keeps her upright in this sea: flooding_capsize_test).
  s["bodies"] = json::array({{{"name", "ferry"},
                              {"mesh", {{"generator", "ferry"}, {"nx", f.nx}, {"ny", f.ny}, {"nz", f.nz}}},
                              {"mass", mass},
                              {"cg", vec3(0.0, 0.0, 8.0 - f.draft)},
                              {"gyration", vec3(0.40 * f.beam, 0.25 * f.length, 0.26 * f.length)},
                              {"color", vec3(0.92, 0.92, 0.90)},
                              {"forces", {{"roll_damping", {{"linear", 4.0e7}, {"quadratic", 2.0e8}}}}},
                              {"damping", {{"linear", 0.05}, {"angular", 0.0}}},
                              {"compartments", compartments},
                              {"openings", openings},
                              {"edges", edges}}});
  s["render"] = {{"camera", {{"mode", "orbit"}, {"target", vec3(0.0, 0.0, 0.0)}, {"radius", 150.0},
                             {"height", 35.0}, {"period_s", 240.0}, {"start_deg", 240.0}, {"fov_deg", 40.0}}},
                 {"traces", json::array({{{"body", "ferry"}, {"quantity", "roll"}}})},
                 {"sun_elevation_deg", 30.0},
                 {"sun_azimuth_deg", 140.0}};
  return s;
}

const bool registered =
    registerDemo({"flooding", "A ro-ro ferry holed in beam seas floods, lists, ships water on deck, capsizes", scene});

}  // namespace
}  // namespace bhydro::demos
