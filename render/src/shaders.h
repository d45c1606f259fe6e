// GLSL sources of the renderer's programs (GLSL 3.30 core). The sky function is shared by the
// background and the water's reflection, so that the sea reflects exactly the sky drawn above it.
#pragma once

#include <string>

namespace bhydro::render::shaders {

extern const char* const kSkyVertex;
extern const char* const kSkyFragment;
extern const char* const kWaterVertex;
extern const char* const kWaterFragment;
extern const char* const kSolidVertex;
extern const char* const kSolidFragment;
extern const char* const kSprayVertex;
extern const char* const kSprayFragment;
extern const char* const kDepthVertex;
extern const char* const kDepthFragment;

// What a program is compiled for: each is a preprocessor constant, so that what is off costs
// nothing (llvmpipe runs both sides of a branch on its vectors).
struct ProgramOptions {
  int samples = 1;           // SAMPLES: the solids' samples a pixel (at least 1)
  bool shadows = false;      // SHADOWS: look up the sun's shadow map
  bool detail = false;       // DETAIL: the water's render-only detail waves
  bool scene_depth = false;  // SCENE_DEPTH: the water absorbs down to the solid or bed along the ray
  bool bed = false;          // BED: the water shades a flat sea bed at z = uBedZ
};
// The programs that share the atmosphere and lighting code start without a version line:
// "#version 330 core" and the options' constants before `source`.
std::string withHeader(const char* source, const ProgramOptions& options);

}  // namespace bhydro::render::shaders
