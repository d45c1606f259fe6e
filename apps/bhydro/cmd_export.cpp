// bhydro export RUN.csv --scene SCENE.json --out RUN.glb
// A recorded run (the CSV of bhydro run) as an animated glTF 2.0 binary: the bodies' hull
// meshes and colours, the static bodies, and one animation of every body's motion at the
// recording's times (docs/cli.md, docs/file-formats.md). Nothing is simulated.
#if defined(BHYDRO_HAVE_RENDER)
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "bhydro_render_capture/frame_capture.h"
#include "bhydro_render_capture/gltf_export.h"
#include "command_registry.h"

namespace bhydro::cli {
namespace {

struct Options {
  std::string run;
  std::string scene;
  std::string out;
};

int run(const Options& o) {
  std::string ext = std::filesystem::path(o.out).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".glb") throw Error("export output '" + o.out + "': the extension must be .glb (glTF 2.0 binary)");
  // The scene's simulation as built, never stepped: hulls, colours, statics, the initial state.
  const Simulation sim(loadScene(o.scene));
  const auto look = render::captureLook(sim);
  const render::RunRecording recording = render::readRunCsv(o.run, *look);
  const render::GlbExportReport r = render::writeRunGlb(o.out, *look, recording, render::bodyStates(sim));
  std::cout << std::fixed << std::setprecision(3) << "wrote " << o.out << ": " << r.nodes << " nodes, " << r.meshes
            << " meshes, an animation of " << r.keyframes << " key frames over " << r.duration_s << " s ("
            << r.bytes << " bytes)\n";
  return 0;
}

const bool registered = registerCommand(
    {"export", "Export a recorded run as an animated glTF 2.0 binary (.glb)", [](CLI::App& app) -> CommandRunner {
       auto o = std::make_shared<Options>();
       app.add_option("run", o->run, "The run's CSV (bhydro run SCENE --out RUN.csv)")->required();
       app.add_option("--scene", o->scene, "The scene the run was made from")->required();
       app.add_option("--out", o->out, "Output file, .glb")->required();
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace bhydro::cli
#endif
