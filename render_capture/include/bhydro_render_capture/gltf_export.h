// A recorded run as an animated glTF 2.0 binary (.glb), for Blender, Godot or Unity
// (bhydro export; docs/file-formats.md): one node per floating body with its hull mesh and an
// animation (translation and rotation samplers, linear, at the recording's times), one node per
// static body, all under a root node that turns the project's z-up axes into glTF's y-up.
#pragma once

#include <string>

#include "bhydro_render/frame.h"
#include "bhydro_render_capture/run_recording.h"

namespace bhydro::render {

struct GlbExportReport {
  int nodes = 0;            // all nodes, the root included
  int meshes = 0;
  int keyframes = 0;        // samples per body
  double duration_s = 0.0;  // from the first sample to the last
  std::size_t bytes = 0;    // file size
};

// Writes `run` of the scene `look` to `path`. `initial` (the scene's state at t = 0) becomes
// the first key frame when the recording starts later (a CSV of bhydro run starts after the
// first step). Throws bhydro::Error naming the file when it cannot be written.
GlbExportReport writeRunGlb(const std::string& path, const SceneLook& look, const RunRecording& run,
                            const std::vector<BodyState>& initial);

}  // namespace bhydro::render
