// Frames per second of the harbour demo at 1280x720 with 4x multisampling (goal: >= 15 on two
// cores), split into drawing alone and the whole frame loop (physics at the scene's step, one
// frame every 1/30 s, overlays); and the debris demo's physics against real time with all 60
// bodies in the water. Numbers: docs/performance-render.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "bhydro_render/camera.h"
#include "bhydro_render/overlay.h"
#include "bhydro_render/scene_renderer.h"
#include "bhydro_render_capture/frame_capture.h"
#include "demo_registry.h"

namespace {

using namespace bhydro;

struct Harbour {
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<render::SceneRenderer> renderer;
  std::unique_ptr<render::CameraRig> rig;
  std::shared_ptr<const render::SceneLook> look;
  render::Frame frame() const { return render::captureFrame(*sim, look); }
  explicit Harbour(int w, int h, int samples, render::RenderQuality quality = render::RenderQuality::kHigh,
                   bool shadows = true, bool splashes = true, bool foam = true, bool time_passes = false,
                   const std::function<void(render::RenderSettings&)>& adjust = {}) {
    const SceneDef scene = demos::loadDemoScene(*demos::findDemo("harbour"));
    sim = std::make_unique<Simulation>(scene);
    for (int i = 0; i < 300; ++i) sim->step();  // waves ramped up, boat under way
    render::RenderSettings s;
    s.width = w;
    s.height = h;
    s.samples = samples;
    s.quality = quality;
    s.shadows = shadows;
    s.splashes = splashes;
    s.foam = foam;
    s.time_passes = time_passes;
    s.sun_elevation_deg = scene.render.sun_elevation_deg;
    s.sun_azimuth_deg = scene.render.sun_azimuth_deg;
    if (adjust) adjust(s);
    look = render::captureLook(*sim);
    renderer = std::make_unique<render::SceneRenderer>(look, s);
    rig = std::make_unique<render::CameraRig>(scene.render.camera, *look);
    const render::Frame f = frame();
    renderer->render(f, rig->update(f, 0.0));  // shaders compiled (llvmpipe JIT) before timing
  }
};

// CPU time of the whole process (all of llvmpipe's threads) per frame: what a frame costs
// whatever else the machine is running; on two idle cores the frame rate can approach
// 2000 / cpu_ms_per_frame.
double processCpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }
// CPU time of the calling (main) thread: the rest of the process's is llvmpipe's threads'.
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

void BM_HarbourDrawOnly(benchmark::State& state) {
  Harbour h(int(state.range(0)), int(state.range(1)), int(state.range(2)));
  const render::Frame frame = h.frame();
  const render::Camera cam = h.rig->update(frame, 1.0 / 30);
  const double c0 = processCpuSeconds();
  for (auto _ : state) benchmark::DoNotOptimize(h.renderer->render(frame, cam).rgb.data());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1000.0 * (processCpuSeconds() - c0) / double(state.iterations());
}
BENCHMARK(BM_HarbourDrawOnly)->Args({1280, 720, 4})->Args({1280, 720, 0})->Args({640, 360, 4})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// The frame loop: the physics steps of one frame at 30 fps, the camera, the drawing, the overlay.
// Counters: fps (wall), cpu_ms_per_frame (the process), main_cpu_ms (the main thread: physics,
// sea grid, foam, read-back conversion; the rest is llvmpipe's threads), physics_cpu_ms; with
// RenderSettings::time_passes, each pass's CPU ms (pass names as in scene_renderer.cpp).
void runFrameLoop(benchmark::State& state, Harbour& h) {
  const double frame_dt = 1.0 / 30.0;
  const int steps = int(std::lround(frame_dt / h.sim->scene().dt));
  const double c0 = processCpuSeconds(), m0 = threadCpuSeconds();
  double physics = 0.0;
  std::map<std::string, double> pass_cpu;
  for (auto _ : state) {
    const double p0 = threadCpuSeconds();
    for (int i = 0; i < steps; ++i) h.sim->step();
    physics += threadCpuSeconds() - p0;
    const render::Frame frame = h.frame();
    render::Image im = h.renderer->render(frame, h.rig->update(frame, frame_dt));
    render::drawText(im, 10, 10, "t", {255, 255, 255});
    benchmark::DoNotOptimize(im.rgb.data());
    for (const render::PassTime& p : h.renderer->passTimes()) pass_cpu[p.name] += p.cpu_ms;
  }
  const double n = double(state.iterations());
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1000.0 * (processCpuSeconds() - c0) / n;
  state.counters["main_cpu_ms"] = 1000.0 * (threadCpuSeconds() - m0) / n;
  state.counters["physics_cpu_ms"] = 1000.0 * physics / n;
  for (const auto& [name, ms] : pass_cpu) state.counters[name] = ms / n;
}

void BM_HarbourFrameLoop(benchmark::State& state) {
  Harbour h(1280, 720, int(state.range(0)));
  runFrameLoop(state, h);
}
BENCHMARK(BM_HarbourFrameLoop)->Arg(4)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// The cost of each effect of the look (issue 14): the frame loop at 1280 x 720 with
// (quality 0 low / 1 medium / 2 high, shadows, splashes, crest foam, samples), all in one run so
// that the ratios between them hold under whatever load the machine has.
void BM_HarbourLook(benchmark::State& state) {
  Harbour h(1280, 720, int(state.range(4)), render::RenderQuality(state.range(0)), state.range(1) != 0,
            state.range(2) != 0, state.range(3) != 0);
  runFrameLoop(state, h);
}
BENCHMARK(BM_HarbourLook)
    ->Args({0, 0, 0, 0, 0})   // low, no multisampling (the --quality low default)
    ->Args({0, 0, 0, 0, 4})   // low, 4x
    ->Args({1, 1, 1, 1, 4})   // medium
    ->Args({2, 0, 1, 1, 4})   // high without shadows
    ->Args({2, 1, 0, 1, 4})   // high without splashes
    ->Args({2, 1, 1, 0, 4})   // high without crest foam
    ->Args({2, 1, 1, 1, 4})   // high: everything (the default)
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// Where a frame goes: the frame loop with a glFinish() after each pass (RenderSettings::
// time_passes), each pass's CPU ms of the whole process (main thread + llvmpipe threads) as a
// counter. The glFinish()es cost parallelism, so the sum is a little above BM_HarbourLook's.
void BM_HarbourPasses(benchmark::State& state) {
  Harbour h(1280, 720, int(state.range(1)), render::RenderQuality(state.range(0)), true, true, true, true);
  runFrameLoop(state, h);
}
BENCHMARK(BM_HarbourPasses)
    ->Args({2, 4})  // high, 4x (the default)
    ->Args({2, 0})  // high, no multisampling
    ->Args({0, 0})  // low (no multisampling)
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// The speed-ups of issue 14's performance target, each against the code it replaces in the
// same run (so the ratio holds whatever the load; --benchmark_enable_random_interleaving mixes
// the repetitions): the frame loop at 1280 x 720 with the lever of index range(0) off
// (range(1) = 0) or on (1); range(2) = 1: each pass timed (RenderSettings::time_passes, as
// BM_HarbourPasses). Levers:
//   0: high, 4x: the solids' colour read at two samples a pixel (RenderSettings::two_colour_reads)
//   1: low: the foam's mean cover instead of its streaks (off: RenderSettings::low_foam_streaks)
void BM_HarbourLever(benchmark::State& state) {
  const int lever = int(state.range(0));
  const bool on = state.range(1) != 0;
  const auto quality = lever == 1 ? render::RenderQuality::kLow : render::RenderQuality::kHigh;
  Harbour h(1280, 720, lever == 1 ? 0 : 4, quality, true, true, true, state.range(2) != 0,
            [&](render::RenderSettings& s) {
              if (lever == 0) s.two_colour_reads = on;
              if (lever == 1) s.low_foam_streaks = !on;
            });
  runFrameLoop(state, h);
}
BENCHMARK(BM_HarbourLever)
    ->Args({0, 0, 0})->Args({0, 1, 0})->Args({1, 0, 0})->Args({1, 1, 0})
    ->Args({0, 0, 1})->Args({0, 1, 1})->Args({1, 0, 1})->Args({1, 1, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// What the frame description costs: captureFrame() per frame (body states, moorings, holes),
// against BM_HarbourDrawOnly's drawing of it.
void BM_HarbourCaptureFrame(benchmark::State& state) {
  Harbour h(64, 48, 0);
  for (auto _ : state) benchmark::DoNotOptimize(h.frame().bodies.data());
}
BENCHMARK(BM_HarbourCaptureFrame)->Unit(benchmark::kMicrosecond);

void BM_DebrisPhysics(benchmark::State& state) {
  const SceneDef scene = demos::loadDemoScene(*demos::findDemo("debris"));
  Simulation sim(scene);
  for (int i = 0; i < 800; ++i) sim.step();  // 8 s: everything has splashed down
  int in_water = 0;
  for (const auto& b : sim.hydro().bodies()) in_water += std::abs(b->state().pose.position.z()) < 1.5;
  const double t0 = sim.time();
  const double c0 = processCpuSeconds();
  for (auto _ : state) sim.step();
  // Simulated seconds per CPU second (the physics is single-threaded): robust to a busy machine.
  state.counters["realtime_factor_cpu"] = (sim.time() - t0) / (processCpuSeconds() - c0);
  state.counters["bodies_in_water"] = in_water;
  state.counters["bodies"] = double(sim.hydro().bodies().size());
  // Simulated seconds per wall second: > 1 is faster than real time.
  state.counters["realtime_factor"] = benchmark::Counter(sim.time() - t0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DebrisPhysics)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
