// bhydro render (SCENE.json | --demo NAME) --out FILE.(mp4|gif|png) [--width W --height H --fps F
// --duration S --start S --camera fixed|orbit|follow --pressure --samples N --quality low|medium|high
// --quiet --profile --serial-frames]
// bhydro render --replay RUN.csv --scene SCENE.json --out FILE.(mp4|gif|png) [same options]
// Films a scene off-screen (docs/rendering.md). Physics steps at the scene's dt; frames sample
// it every 1/fps of simulated time. A .png is one still of the state at the end. With --replay
// the frames come from a recorded run (the CSV of bhydro run) instead, without simulating.
#if defined(BHYDRO_HAVE_RENDER)
#include <algorithm>
#include <iomanip>
#include <iostream>

#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "bhydro_render_capture/clip_sources.h"
#include "command_registry.h"
#if defined(BHYDRO_HAVE_DEMOS)
#include "demo_registry.h"
#endif

namespace bhydro::cli {
namespace {

struct Options {
  std::string scene;
  std::string demo;
  std::string replay;
  render::ClipOptions clip;
  bool pressure = false;
  bool quiet = false;
  bool profile = false;
  bool serial_frames = false;
};

int run(Options& o) {
  if (o.scene.empty() == o.demo.empty()) throw Error("render: give either a scene file or --demo NAME");
  SceneDef scene;
  if (!o.demo.empty()) {
#if defined(BHYDRO_HAVE_DEMOS)
    const demos::Demo* demo = demos::findDemo(o.demo);
    if (!demo) {
      std::string names;
      for (const auto* d : demos::allDemos()) names += (names.empty() ? "" : ", ") + d->name;
      throw Error("render: there is no demo '" + o.demo + "' (demos: " + names + ")");
    }
    scene = demos::loadDemoScene(*demo);
    if (scene.render.title.empty()) scene.render.title = demo->name;  // not the source "demo 'NAME'"
#else
    throw Error("render --demo: this build has no demos");
#endif
  } else {
    scene = loadScene(o.scene);
  }
  if (o.pressure) o.clip.pressure_view = true;
  o.clip.progress = !o.quiet;
  o.clip.overlap_frames = !o.serial_frames;
  Simulation sim(scene);
  render::ClipReport r;
  if (!o.replay.empty()) {
    if (o.pressure) throw Error("render --replay: a recorded run has no pressures; --pressure needs a live render");
    o.clip.pressure_view = false;  // the scene's pressure view too: a CSV holds no pressures
    const render::RunRecording run =
        render::readRunCsv(o.replay, *render::captureLook(sim), render::replayChannels(sim));
    r = render::renderReplay(sim, run, o.clip);
  } else {
    r = render::renderClip(sim, o.clip);
  }
  const double fps = r.wall_s > 0 ? r.frames / r.wall_s : 0.0;
  std::cout << std::fixed << std::setprecision(2) << "wrote " << o.clip.out << ": " << r.frames << " frame(s) "
            << o.clip.width << "x" << o.clip.height << " (quality " << r.quality << ", "
            << (r.samples > 0 ? std::to_string(r.samples) + "x MSAA" : std::string("no MSAA")) << "), "
            << r.simulated_s << " s simulated in " << r.steps
            << " steps; " << r.wall_s << " s wall (" << fps << " frames/s; physics " << r.physics_s << " s, render "
            << r.render_s << " s, encode " << r.encode_s << " s)\n";
  if (o.profile) {
    // How parallel the frame loop was (docs/performance-render.md, "Frame loop"): CPU of all of
    // this process's threads over the loop's wall time (ffmpeg not included).
    std::cout << "loop: " << r.loop_wall_s << " s wall, " << r.process_cpu_s << " s CPU of the process ("
              << r.rasteriser_cpu_s << " s llvmpipe's threads), CPU / wall " << std::setprecision(3)
              << (r.loop_wall_s > 0 ? r.process_cpu_s / r.loop_wall_s : 0.0) << "\n";
    const double frames = std::max(1, r.frames);
    std::cout << std::setprecision(2) << "main thread, ms a frame (wall / CPU):\n";
    for (const auto& phase : r.main_thread)
      std::cout << "  " << phase.name << ": " << 1000.0 * phase.wall_s / frames << " / "
                << 1000.0 * phase.cpu_s / frames << "\n";
  }
  return 0;
}

const bool registered = registerCommand(
    {"render", "Render a scene or a demo to a PNG still, an MP4 or a GIF", [](CLI::App& app) -> CommandRunner {
       auto o = std::make_shared<Options>();
       app.add_option("scene,--scene", o->scene, "Scene JSON file (with --replay: the scene of the recorded run)");
       app.add_option("--replay", o->replay, "Draw this recorded run (the CSV of bhydro run) instead of simulating");
       app.add_option("--demo", o->demo, "Render the named demo instead (bhydro demos lists them)");
       app.add_option("--out", o->clip.out, "Output file: .png (still at the end), .mp4 (H.264) or .gif")->required();
       app.add_option("--width", o->clip.width, "Frame width, pixels")->check(CLI::Range(16, 8192));
       app.add_option("--height", o->clip.height, "Frame height, pixels")->check(CLI::Range(16, 8192));
       app.add_option("--fps", o->clip.fps, "Frames per simulated second")->check(CLI::Range(0.1, 240.0));
       app.add_option("--duration", o->clip.duration, "Simulated seconds (default: the scene's duration)");
       app.add_option("--start", o->clip.start, "Simulated seconds to run before the first frame");
       app.add_option("--camera", o->clip.camera_mode, "Camera rig: fixed, orbit or follow (default: the scene's)")
           ->check(CLI::IsMember({"fixed", "orbit", "follow"}));
       app.add_option("--samples", o->clip.samples, "Multisampling samples (0 = off; default 4, 0 at --quality low)")
           ->check(CLI::Range(0, 16));
       app.add_option("--quality", o->clip.quality,
                      "Look: low (waves, sky, glitter, hull foam), medium (+ detail waves, crest foam, splashes, "
                      "shadows), high (+ finer shadows, absorption down to what lies beneath; the default); "
                      "overrides the scene's render.quality")
           ->check(CLI::IsMember({"low", "medium", "high"}));
       app.add_flag("--pressure", o->pressure, "Engineer's view: hull triangles by pressure, waterline");
       app.add_flag("--quiet", o->quiet, "No progress bar");
       app.add_flag("--profile", o->profile,
                    "Print the frame loop's main-thread time by phase and its CPU / wall ratio");
       app.add_flag("--serial-frames", o->serial_frames,
                    "Read each frame back before drawing the next (for measurements; the same pictures)");
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace bhydro::cli
#endif
