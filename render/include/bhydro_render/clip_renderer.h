// Films a run: takes a frame every 1/fps of simulated time from a FrameSource (a Simulation
// being stepped, or a recorded run replayed: render_capture/), looks at it through the scene's
// camera rig, draws it (with the traces, the title and time, the pressure legend), and writes a
// PNG still, an MP4 or a GIF. Used by `bhydro render`, the benchmarks and the tests.
#pragma once

#include <functional>
#include <optional>
#include <vector>
#include <string>

#include "bhydro/render_def.h"
#include "bhydro_render/frame.h"
#include "bhydro_render/image.h"

namespace bhydro::render {

struct ClipOptions {
  std::string out;                     // .png (one still at the end), .mp4 or .gif
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  double duration = 0.0;               // simulated seconds filmed; 0: the scene's (or the recording's) duration
  double start = 0.0;                  // simulated seconds run before the first frame
  int samples = -1;                    // multisampling; -1: by quality (0 at low, 4 otherwise)
  std::string quality;                 // low, medium or high (RenderQuality, scene_renderer.h);
                                       // empty: the scene's render.quality
  bool progress = true;                // progress bar on stderr
  std::optional<bool> pressure_view;   // overrides the scene's render.pressure_view
  std::string camera_mode;             // overrides render.camera.mode when not empty
  // Frame k + 1's draw calls are issued while frame k is rasterised (docs/rendering.md, "Frame
  // loop"); false: each frame is read back before the next is drawn, for measurements only
  // (the pictures are the same).
  bool overlap_frames = true;
  // Called with every finished frame (after the overlays), e.g. by tests; may be empty.
  std::function<void(const Image&, int frame)> on_frame;
};

struct ClipReport {
  int frames = 0;                      // frames written
  long steps = 0;                      // physics steps taken (0 for a replay)
  double simulated_s = 0.0;            // the source's time at the end
  double wall_s = 0.0;                 // the whole run
  double physics_s = 0.0;              // making frames (Simulation::step(), or reading the replay),
                                       // on a thread of its own, overlapping the drawing
  double render_s = 0.0;               // drawing and reading back
  double encode_s = 0.0;               // overlays and writing (incl. waiting for ffmpeg)
  // How parallel the loop was (docs/performance-render.md, "Frame loop"): the main thread's wall
  // and CPU time in each phase, in order, and the CPU of the process's threads over the loop
  // (from /proc/self/task; ffmpeg is a process of its own and not counted).
  struct Phase {
    std::string name;
    double wall_s = 0.0;
    double cpu_s = 0.0;
  };
  std::vector<Phase> main_thread;
  double loop_wall_s = 0.0;            // from the first frame's fetch to the last frame written
  double process_cpu_s = 0.0;          // all threads of this process over the loop
  double rasteriser_cpu_s = 0.0;       // llvmpipe's threads ("llvmpipe-N") over the loop
  std::string context;                 // the GL context's description
  std::string quality;                 // the look drawn: low, medium or high
  int samples = 0;                     // multisampling of the solids (0: none)
};

// Where the frames of a clip come from. frameAt() is called with non-decreasing times.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const std::shared_ptr<const SceneLook>& look() const = 0;
  // The frame at simulated time t (s).
  virtual Frame frameAt(double t) = 0;
  virtual long steps() const { return 0; }  // physics steps taken so far
  virtual double time() const = 0;          // s, how far the source has got
};

// Films `source` from options.start for `duration` s (options.duration overrides it when
// positive) as `look` says (options override its pressure view and camera mode). Frame k is at
// t = start + k / fps; a still shows t = start + duration. Throws bhydro::Error for a bad
// output name, fps, duration or start.
ClipReport renderFrames(FrameSource& source, const RenderDef& look, double duration, const ClipOptions& options);

}  // namespace bhydro::render
