// What the renderer draws of flooding (issue 10, item 6): the water inside each body's
// compartments (FloodingModel::waterMesh, world axes, its top face the free surface) and the
// holes open to the sea (declared openings to "sea" while open, and holes opened by
// collisions) as dark discs facing the camera. Geometry only; scene_renderer.cpp draws it.
#pragma once

#include "bhydro/scene.h"
#include "bhydro_render/camera.h"

namespace bhydro::render {

// Every compartment's water of every body, world axes, as one mesh (empty compartments add
// nothing).
TriangleMesh compartmentWaterMesh(const Simulation& sim);

// World positions and radii (m) of the holes open to the sea at the simulation's time.
struct HoleMarker {
  Vec3 position = Vec3::Zero();
  double radius = 0.0;
};
std::vector<HoleMarker> openHoles(const Simulation& sim);

// Discs facing the camera at the holes, `min_pixels` wide at least (a hole of 0.1 m^2 seen from
// 100 m would be under a pixel), pulled towards the eye by `lift` (m) so that the hull does not
// hide them.
TriangleMesh holeDiscs(const std::vector<HoleMarker>& holes, const Camera& camera, int image_height,
                       double min_pixels = 7.0, double lift = 0.15);

}  // namespace bhydro::render
