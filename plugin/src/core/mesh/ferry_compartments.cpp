#include "bhydro/ferry_compartments.h"

#include <algorithm>
#include <cmath>

#include "bhydro/error.h"

namespace bhydro {

FerrySpec ferrySpecFromParams(const std::map<std::string, double>& params) {
  FerrySpec s;
  auto value = [&](const char* name, double& out) {
    const auto it = params.find(name);
    if (it != params.end()) out = it->second;
  };
  auto count = [&](const char* name, int& out) {
    const auto it = params.find(name);
    if (it != params.end()) out = static_cast<int>(std::lround(it->second));
  };
  value("length", s.length);
  value("beam", s.beam);
  value("draft", s.draft);
  value("depth", s.depth);
  value("car_deck_height", s.car_deck_height);
  value("entrance_length", s.entrance_length);
  value("run_length", s.run_length);
  value("transom_fraction", s.transom_fraction);
  count("nx", s.nx);
  count("ny", s.ny);
  count("nz", s.nz);
  return s;
}

std::vector<FerryCompartmentBox> ferryCompartmentBoxes(const FerrySpec& s, double inset) {
  const double x_run = -0.5 * s.length + s.run_length, x_entrance = 0.5 * s.length - s.entrance_length;
  const double middle = x_entrance - x_run;
  const double z_keel = -s.draft, z_double_bottom = z_keel + 0.15 * s.depth, z_car = s.depth - s.draft;
  const double z_top = z_car + s.car_deck_height, y = 0.5 * s.beam - inset;
  if (!(inset >= 0 && 2 * inset < std::min({0.15 * s.depth, s.car_deck_height, 0.25 * middle / 3.0})))
    throw Error("ferry compartments: inset " + std::to_string(inset) + " m leaves no room for the compartments");
  auto box = [&](const char* name, double x0, double x1, double z0, double z1) {
    return FerryCompartmentBox{name, Vec3(x0 + inset, -y, z0 + inset), Vec3(x1 - inset, y, z1 - inset)};
  };
  const double x_engine = x_run + 0.25 * middle, hold = (x_entrance - x_engine) / 3.0;
  return {box("double_bottom", x_run, x_entrance, z_keel, z_double_bottom),
          box("engine_room", x_run, x_engine, z_double_bottom, z_car),
          box("hold_1", x_engine, x_engine + hold, z_double_bottom, z_car),
          box("hold_2", x_engine + hold, x_engine + 2 * hold, z_double_bottom, z_car),
          box("hold_3", x_engine + 2 * hold, x_entrance, z_double_bottom, z_car),
          box("car_deck", x_run, x_entrance, z_car, z_top)};
}

TriangleMesh makeBoxBetween(const Vec3& lo, const Vec3& hi, int nx, int ny, int nz) {
  const Vec3 size = hi - lo;
  // makeBox spans z from -draft to +freeboard about the origin: half the height each way.
  TriangleMesh m = makeBox(size.x(), size.y(), 0.5 * size.z(), 0.5 * size.z(), nx, ny, 2 * nz);
  m.translate(0.5 * (lo + hi));
  return m;
}

FloodingDef ferryCompartments(const FerrySpec& s, double inset, int panels_per_side) {
  FloodingDef def;
  for (const FerryCompartmentBox& b : ferryCompartmentBoxes(s, inset)) {
    CompartmentDef c;
    c.name = b.name;
    c.mesh = makeBoxBetween(b.min, b.max, panels_per_side, panels_per_side, std::max(1, panels_per_side / 2));
    c.mesh.name = "ferry compartment " + b.name;
    def.compartments.push_back(std::move(c));
  }
  return def;
}

}  // namespace bhydro
