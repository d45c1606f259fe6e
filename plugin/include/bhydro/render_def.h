// How `bhydro render` looks at a scene: the optional "render" block of a scene
// (docs/scene-format.md, docs/rendering.md). Plain data, no Bullet and no Simulation, so that
// the renderer (render/) can take it without seeing the physics.
#pragma once

#include <string>
#include <vector>

#include "bhydro/types.h"

namespace bhydro {

// The camera, the traces and the overlays of a clip. Physics never reads them.
struct CameraDef {
  std::string mode = "orbit";            // "fixed", "orbit" or "follow"
  Vec3 position = Vec3(-18, -14, 7);     // m, fixed: eye
  Vec3 target = Vec3::Zero();            // m, fixed and orbit: look-at point
  std::string body;                      // follow (and orbit, if set): the body looked at
  Vec3 offset = Vec3(-14, -8, 5);        // m, follow: eye relative to the body, in its heading frame
  double radius = 25.0;                  // m, orbit
  double height = 8.0;                   // m, orbit: eye above the target
  double period_s = 90.0;                // s, orbit: one turn (0: no turning)
  double start_deg = 225.0;              // deg, orbit: initial azimuth of the eye from +x
  double fov_deg = 45.0;                 // vertical field of view
  double smoothing_s = 1.0;              // s, follow: time constant of the eye's lag
};
struct TraceDef {
  std::string body;
  std::string quantity;                  // "surge", "sway", "heave" (m) or "roll", "pitch", "yaw" (deg)
};
struct RenderDef {
  CameraDef camera;
  bool pressure_view = false;            // engineer's view: hull triangles by pressure + waterline
  std::vector<TraceDef> traces;          // time traces drawn over the clip
  double sun_elevation_deg = 30.0;
  double sun_azimuth_deg = 200.0;        // from +x towards +y
  double trace_window_s = 0.0;           // s of history shown by the traces (0: the whole clip)
  std::string title;                     // title at the top-left; empty: the scene file's name
  bool show_title = true;                // draw the title
  bool show_time = true;                 // draw the time ("t = 12.3 s") at the top-right
  std::string quality = "high";          // "low", "medium" or "high": how much of the look is drawn
                                         // (docs/rendering.md, Quality); bhydro render --quality overrides
};

}  // namespace bhydro
