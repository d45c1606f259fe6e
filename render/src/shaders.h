// GLSL sources of the renderer's programs (GLSL 3.30 core). The sky function is shared by the
// background and the water's reflection, so that the sea reflects exactly the sky drawn above it.
#pragma once

namespace bhydro::render::shaders {

extern const char* const kSkyVertex;
extern const char* const kSkyFragment;
extern const char* const kWaterVertex;
extern const char* const kWaterFragment;
extern const char* const kSolidVertex;
extern const char* const kSolidFragment;
extern const char* const kSprayVertex;
extern const char* const kSprayFragment;

}  // namespace bhydro::render::shaders
