// The standard compartment layout of the ferry hull (makeFerryHull, bhydro/mesh_generators.h):
// boxes in its parallel middle body, where the hull is a wall-sided box and a box compartment
// fits it exactly, so that a JSON scene (compartments given as "box": {"min", "max"}) and a C++
// demo can give the same layout.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "bhydro/flooding.h"
#include "bhydro/mesh_generators.h"

namespace bhydro {

// The generator's parameters by name (the scene's {"generator": "ferry", ...} keys; nx, ny, nz
// rounded), FerrySpec's defaults for those missing.
FerrySpec ferrySpecFromParams(const std::map<std::string, double>& params);

// One compartment of the layout: an axis-aligned box in mesh coordinates.
struct FerryCompartmentBox {
  std::string name;
  Vec3 min = Vec3::Zero();  // m, mesh coordinates
  Vec3 max = Vec3::Zero();  // m
};

// The layout, aft to fore then bottom to top, over the parallel middle body x_r <= x <= x_e
// (L_m = x_e - x_r long), each box `inset` inside the hull and its neighbours so that none touch:
//   double_bottom  full breadth, keel to keel + 0.15 depth, the whole middle body
//   engine_room    the aft quarter of the middle body, double bottom to car deck
//   hold_1..3      the rest of it in three equal watertight holds, double bottom to car deck
//   car_deck       the whole middle body, car deck to upper deck: the ro-ro space (open above
//                  the bulkhead deck; a scene gives it its edges or doors)
std::vector<FerryCompartmentBox> ferryCompartmentBoxes(const FerrySpec& spec, double inset = 0.05);

// The layout as FloodingDef compartments (no openings: a scene or a demo adds them), box meshes
// with about `panels_per_side` panels along each edge, permeability 1 and no water.
FloodingDef ferryCompartments(const FerrySpec& spec, double inset = 0.05, int panels_per_side = 4);

// A closed, outward box mesh between `lo` and `hi` (a compartment "box").
TriangleMesh makeBoxBetween(const Vec3& lo, const Vec3& hi, int nx = 4, int ny = 4, int nz = 4);

}  // namespace bhydro
