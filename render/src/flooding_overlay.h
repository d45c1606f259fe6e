// What the renderer draws of flooding (issue 10, item 6): the water inside each body's
// compartments (Frame::compartment_water, world axes, its top face the free surface) and the
// holes open to the sea (Frame::holes) as dark discs facing the camera. Geometry only;
// scene_renderer.cpp draws it. The frame's flooding data is captured from the flooding model
// (render_capture/src/frame_capture.cpp).
#pragma once

#include "bhydro_render/camera.h"
#include "bhydro_render/frame.h"

namespace bhydro::render {

// Discs facing the camera at the holes, `min_pixels` wide at least (a hole of 0.1 m^2 seen from
// 100 m would be under a pixel), pulled towards the eye by `lift` (m) so that the hull does not
// hide them.
TriangleMesh holeDiscs(const std::vector<HoleMarker>& holes, const Camera& camera, int image_height,
                       double min_pixels = 7.0, double lift = 0.15);

}  // namespace bhydro::render
