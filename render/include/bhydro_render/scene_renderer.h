// Draws frames (bhydro_render/frame.h) off-screen: sky, the sea surface from the run's own
// WaveField, floating bodies from their hull meshes with their colours, static bodies (sea bed,
// pier), mooring lines, flooding, and on request the engineer's view (hull triangles coloured by
// their mean pressure, the clipped waterline). Multisampled; reads the frame back as an RGB
// image. The renderer sees frames only, never the physics: a live clip and a replay of a
// recorded run are drawn alike.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bhydro_render/camera.h"
#include "bhydro_render/frame.h"
#include "bhydro_render/image.h"
#include "bhydro_render/render_context.h"

namespace bhydro::render {

// What the look costs (docs/performance-render.md): kLow draws the waves, Fresnel sky and glitter,
// hull and wake foam (a plain cover, without its streaks) only; kMedium adds the foam's streaks,
// the render-only detail waves, crest foam, splashes and a 1024-texel shadow map; kHigh a
// 2048-texel shadow map and the sea bed and hulls seen through water that absorbs along the view
// ray (the scene's depth).
enum class RenderQuality { kLow, kMedium, kHigh };
// "low", "medium", "high"; anything else is a bhydro::Error naming `what` and the value.
RenderQuality parseRenderQuality(const std::string& text, const std::string& what);

struct RenderSettings {
  int width = 1280;
  int height = 720;
  int samples = 4;                  // multisampling (clamped to what the context offers)
  int ocean_resolution = 240;       // at most this many sea-surface grid vertices a side
  bool pressure_view = false;       // engineer's view; needs frames with pressures (Frame::has_pressure)
  double sun_elevation_deg = 30.0;
  double sun_azimuth_deg = 200.0;   // from +x towards +y
  RenderQuality quality = RenderQuality::kHigh;
  // Each effect on its own, for tests and measurements; quality switches them off, never on.
  bool shadows = true;              // sun shadow map (medium, high)
  bool splashes = true;             // splash and spray particles (medium, high)
  bool foam = true;                 // crest foam (medium, high); hull and wake foam (all)
  // With multisampling: the water and the sky read the solids' colour at two samples a pixel
  // (the first and the last a solid covers) instead of at each (docs/rendering.md,
  // "Multisampling"). Off only to measure against the reads per sample.
  bool two_colour_reads = true;
  // Measurements only: `low` keeps the foam's streaks (which it drops for speed).
  bool low_foam_streaks = false;
  // Measurements only (bench/render_harbour_bench.cpp): glFinish() after each pass and time it
  // (SceneRenderer::passTimes()). Serialises the CPU side with llvmpipe's threads: slower.
  bool time_passes = false;
};

// One pass of the last frame drawn with RenderSettings::time_passes: wall time and the whole
// process's CPU time (the main thread and llvmpipe's rasteriser threads), ms.
struct PassTime {
  std::string name;
  double wall_ms = 0.0;
  double cpu_ms = 0.0;
};

// The pressure view's colour scale: 0 (blue) .. 1 (red) through cyan, green and yellow.
Rgb pressureColor(double fraction);

class SceneRenderer {
 public:
  // Uploads the look's meshes once; every frame rendered must share this look's bodies.
  SceneRenderer(std::shared_ptr<const SceneLook> look, const RenderSettings& settings);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws `frame` seen by `camera` and returns the picture: submit() and collect(). Throws
  // bhydro::Error when the frame has another number of bodies than the look, or when a
  // submitted frame has not been collected yet.
  Image render(const Frame& frame, const Camera& camera);
  // The two halves of render(), so that a clip overlaps its frames (docs/rendering.md,
  // "Frame loop"): submit() issues the frame's draw calls and its read-back into a pixel-buffer
  // object and flushes them, so that llvmpipe's rasteriser threads draw it while the caller
  // prepares and submits the next frame; collect() waits for the oldest submitted frame and
  // returns its picture. At most kFramesInFlight frames are submitted and not collected
  // (submit() throws bhydro::Error beyond; collect() with none pending too). The pictures are
  // the same bytes as drawn one at a time.
  static constexpr int kFramesInFlight = 2;
  void submit(const Frame& frame, const Camera& camera);
  Image collect();
  int framesInFlight() const;

  const RenderSettings& settings() const { return settings_; }
  std::string contextDescription() const;
  int samples() const;
  // Pressure mapped to the top of the scale in the last pressure-view frame collected, Pa.
  double lastPressureScale() const;
  // Splash droplets alive after the last frame.
  std::size_t splashParticleCount() const;
  // The passes of the last frame, in order, with RenderSettings::time_passes; empty otherwise.
  const std::vector<PassTime>& passTimes() const;
  // The calling thread's wall and CPU time in each half of the frames drawn so far (always
  // measured: a few clock reads a frame), s: the draw calls (with llvmpipe's vertex shading and
  // binning, which run on the calling thread), the wait for the rasteriser threads, and the
  // conversion of the read-back to RGB.
  struct CallerTimes {
    double draw_wall_s = 0.0, draw_cpu_s = 0.0;
    double wait_wall_s = 0.0, wait_cpu_s = 0.0;
    double convert_wall_s = 0.0, convert_cpu_s = 0.0;
  };
  const CallerTimes& callerTimes() const;

 private:
  struct Impl;
  static void drawHoles(Impl& m, const Frame& frame, const Camera& camera, int image_height);
  static void drawCompartmentWater(Impl& m, const Frame& frame);
  static void drawSolidsDepth(Impl& m, const Frame& frame, const Eigen::Matrix4f& view_proj);
  static void drawShadowMap(Impl& m, const Frame& frame, const Eigen::Vector3f& sun, const Camera& camera);
  static void drawSpray(Impl& m, const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& sun, const Camera& camera,
                        int image_height);
  std::unique_ptr<Impl> impl_;
  RenderSettings settings_;
};

}  // namespace bhydro::render
