// Runs a simulation and films it: steps the physics at the scene's dt, samples it every 1/fps
// of simulated time through the scene's camera rig, draws each frame (with the traces and the
// pressure legend), and writes a PNG still, an MP4 or a GIF. Used by `bhydro render`, the
// benchmarks and the tests.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "bhydro/scene.h"
#include "bhydro_render/image.h"

namespace bhydro::render {

struct ClipOptions {
  std::string out;                     // .png (one still at the end), .mp4 or .gif
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  double duration = 0.0;               // simulated seconds filmed; 0: the scene's duration
  double start = 0.0;                  // simulated seconds run before the first frame
  int samples = -1;                    // multisampling; -1: by quality (0 at low, 4 otherwise)
  std::string quality = "high";        // low, medium or high (RenderQuality, scene_renderer.h)
  bool progress = true;                // progress bar on stderr
  std::optional<bool> pressure_view;   // overrides the scene's render.pressure_view
  std::string camera_mode;             // overrides render.camera.mode when not empty
  // Called with every finished frame (after the overlays), e.g. by tests; may be empty.
  std::function<void(const Image&, int frame)> on_frame;
};

struct ClipReport {
  int frames = 0;                      // frames written
  long steps = 0;                      // physics steps taken
  double simulated_s = 0.0;
  double wall_s = 0.0;                 // the whole run
  double physics_s = 0.0;              // in Simulation::step()
  double render_s = 0.0;               // drawing and reading back
  double encode_s = 0.0;               // overlays and writing (incl. waiting for ffmpeg)
  std::string context;                 // the GL context's description
};

ClipReport renderClip(Simulation& sim, const ClipOptions& options);

}  // namespace bhydro::render
