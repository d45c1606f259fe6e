#include "bhydro_render/clip_renderer.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <optional>
#include <utility>

#include "bhydro/error.h"
#include "bhydro_render/camera.h"
#include "bhydro_render/overlay.h"
#include "bhydro_render/progress_bar.h"
#include "bhydro_render/scene_renderer.h"
#include "bhydro_render/video_writer.h"
#include "thread_clock.h"

namespace bhydro::render {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

ClipReport renderFrames(FrameSource& source, const RenderDef& scene_look, double scene_duration, const ClipOptions& o) {
  const auto start = Clock::now();
  std::string ext = std::filesystem::path(o.out).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool still = ext == ".png";
  if (!still && !VideoWriter::handles(o.out))
    throw Error("render output '" + o.out + "': the extension must be .png, .mp4 or .gif");
  if (!(o.fps > 0.0) || o.fps > 240.0) throw Error("--fps must be in (0, 240]");
  const double duration = o.duration > 0.0 ? o.duration : scene_duration;
  if (!(duration > 0.0) || !std::isfinite(duration)) throw Error("render duration must be positive and finite");
  if (!(o.start >= 0.0) || !std::isfinite(o.start)) throw Error("render start time must be finite and >= 0");
  const SceneLook& scene = *source.look();

  RenderDef look = scene_look;
  if (o.pressure_view) look.pressure_view = *o.pressure_view;
  if (!o.camera_mode.empty()) {
    look.camera.mode = o.camera_mode;
    if (look.camera.mode == "follow" && look.camera.body.empty()) {
      if (scene.bodies.empty()) throw Error("--camera follow: the scene has no body to follow");
      look.camera.body = scene.bodies[0].name;
    }
    if (look.camera.mode != "fixed" && look.camera.mode != "orbit" && look.camera.mode != "follow")
      throw Error("--camera must be fixed, orbit or follow");
  }

  RenderSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  settings.quality = o.quality.empty() ? parseRenderQuality(look.quality, "render.quality")
                                       : parseRenderQuality(o.quality, "--quality");
  settings.samples = o.samples >= 0 ? o.samples : settings.quality == RenderQuality::kLow ? 0 : 4;
  settings.pressure_view = look.pressure_view;
  settings.sun_elevation_deg = look.sun_elevation_deg;
  settings.sun_azimuth_deg = look.sun_azimuth_deg;
  SceneRenderer renderer(source.look(), settings);
  CameraRig rig(look.camera, scene);
  TraceOverlay traces(look.traces, scene, look.trace_window_s);
  const std::string title = look.show_title ? (look.title.empty() ? scene.title : look.title) : std::string();
  std::unique_ptr<VideoWriter> video;
  if (!still) video = std::make_unique<VideoWriter>(o.out, o.width, o.height, o.fps);

  ClipReport report;
  report.context = renderer.contextDescription();
  report.quality = o.quality.empty() ? look.quality : o.quality;
  report.samples = renderer.samples();
  // Frame k shows the state at t = start + k / fps; a still shows the state at start + duration.
  const int frames = still ? 1 : std::max(1, static_cast<int>(std::lround(duration * o.fps)));
  const int samples = still ? std::max(1, static_cast<int>(std::lround(duration * o.fps))) + 1 : frames;
  ProgressBar bar(std::filesystem::path(o.out).filename().string(), still ? samples : frames, std::cerr, o.progress,
                  isatty(STDERR_FILENO) != 0);
  const double frame_dt = 1.0 / o.fps;
  auto frame_time = [&](int k) { return o.start + (still ? std::min(duration, k * frame_dt) : k * frame_dt); };
  // The next frame's physics runs on a thread of its own while this frame is drawn (the
  // renderer reads only the frame and the look, copies the source never touches): the frames,
  // and so the pictures, are the same as computed one after the other, and the source is only
  // ever used by one thread at a time, in order.
  auto fetch = [&source](double t) {
    return std::async(std::launch::async, [&source, t] {
      const auto t0 = Clock::now();
      Frame f = source.frameAt(t);
      return std::make_pair(std::move(f), since(t0));
    });
  };
  // The main thread's phases (ClipReport::main_thread), in loop order.
  enum PhaseId { kWaitPhysics, kCamera, kDraw, kWait, kConvert, kOverlay, kWrite, kPhaseCount };
  report.main_thread = {{"wait for the physics thread"}, {"camera and traces"},
                        {"draw calls (vertex shading, binning)"}, {"wait for the rasteriser"},
                        {"RGB conversion"}, {"overlays"}, {"write to the video writer"}};
  const auto loop_start = Clock::now();
  const double process_cpu0 = std::clock() / double(CLOCKS_PER_SEC);
  const double rasteriser_cpu0 = liveThreadsCpuSeconds("llvmpipe");
  ThreadStopwatch phase;
  auto lap = [&](PhaseId id) { phase.lap(report.main_thread[id].wall_s, report.main_thread[id].cpu_s); };

  // Frame k is submitted to the renderer, and then frame k - 1 collected, overlaid and written:
  // llvmpipe's rasteriser threads draw frame k - 1 while this thread issues frame k's draw calls
  // (docs/rendering.md, "Frame loop"). The traces record each frame just before it is overlaid,
  // as when the frames were drawn one at a time, so the pictures are the same.
  std::optional<Frame> in_flight;
  auto finishFrame = [&](const Frame& frame) {
    const auto c0 = SceneRenderer::CallerTimes(renderer.callerTimes());
    Image image = renderer.collect();
    const auto& c1 = renderer.callerTimes();
    report.main_thread[kWait].wall_s += c1.wait_wall_s - c0.wait_wall_s;
    report.main_thread[kWait].cpu_s += c1.wait_cpu_s - c0.wait_cpu_s;
    report.main_thread[kConvert].wall_s += c1.convert_wall_s - c0.convert_wall_s;
    report.main_thread[kConvert].cpu_s += c1.convert_cpu_s - c0.convert_cpu_s;
    phase = ThreadStopwatch();
    report.render_s += c1.wait_wall_s - c0.wait_wall_s + c1.convert_wall_s - c0.convert_wall_s;
    const auto t0 = Clock::now();
    traces.record(frame);
    traces.draw(image);
    drawTitleAndTime(image, title, look.show_time, frame.time);
    if (look.pressure_view) drawPressureLegend(image, renderer.lastPressureScale());
    if (o.on_frame) o.on_frame(image, report.frames);
    lap(kOverlay);
    if (still) writePng(image, o.out);
    else video->write(std::move(image));
    lap(kWrite);
    ++report.frames;
    report.encode_s += since(t0);
    bar.update(still ? samples : report.frames);
  };
  auto next = fetch(frame_time(0));
  for (int k = 0; k < samples; ++k) {
    phase = ThreadStopwatch();
    auto [frame, physics_s] = next.get();
    lap(kWaitPhysics);
    report.physics_s += physics_s;
    if (k + 1 < samples) next = fetch(frame_time(k + 1));
    const Camera camera = rig.update(frame, frame_dt);
    if (still && k + 1 < samples) {
      traces.record(frame);
      lap(kCamera);
      bar.update(k + 1);
      continue;
    }
    lap(kCamera);
    const auto t0 = Clock::now();
    renderer.submit(frame, camera);
    lap(kDraw);
    report.render_s += since(t0);
    if (!o.overlap_frames) {
      finishFrame(frame);
      continue;
    }
    if (in_flight) finishFrame(*in_flight);
    in_flight = std::move(frame);
  }
  if (in_flight) finishFrame(*in_flight);
  report.loop_wall_s = since(loop_start);
  report.process_cpu_s = std::clock() / double(CLOCKS_PER_SEC) - process_cpu0;
  report.rasteriser_cpu_s = liveThreadsCpuSeconds("llvmpipe") - rasteriser_cpu0;
  const auto t0 = Clock::now();
  if (video) video->finish();
  report.encode_s += since(t0);
  bar.finish();
  report.steps = source.steps();
  report.simulated_s = source.time();
  report.wall_s = since(start);
  return report;
}

}  // namespace bhydro::render
