// GLSL sources of the renderer's programs (GLSL 3.30 core). The sky function is shared by the
// background and the water's reflection, so that the sea reflects exactly the sky drawn above it.
#pragma once

#include <array>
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
  bool two_colour_reads = false;  // TWO_READS: the solids' colour read at two samples a pixel (SAMPLES > 1)
  bool foam_streaks = true;  // FOAM_STREAKS: the foam broken into streaks (else its mean cover)
};
// The water's render-only detail waves at time t (uDetailWave and uDetailSlope of kWaterFragment):
// six short gravity waves, wavelengths 0.4 m x 1.6^i (0.4 to 4.2 m), each of steepness a k = 0.09,
// in a fan of directions about `wind` (unit), deep-water dispersion w^2 = g k (Airy). Their phases
// are computed here once a frame (in double) instead of per pixel.
struct DetailWave {
  float k_dir[2] = {0.0f, 0.0f};  // wavenumber vector k (cos, sin) of its direction, rad/m
  float phase = 0.0f;             // rad: phase_i - w t, wrapped to [-pi, pi)
  float fade_length = 0.0f;       // m: wavelength / 8 (drawn where a pixel covers less)
  float slope[2] = {0.0f, 0.0f};  // a k (cos, sin) of its direction: its slope's amplitude vector
};
constexpr int kDetailWaveCount = 6;
std::array<DetailWave, kDetailWaveCount> detailWaves(double wind_x, double wind_y, double t);

// The programs that share the atmosphere and lighting code start without a version line:
// "#version 330 core" and the options' constants before `source`.
std::string withHeader(const char* source, const ProgramOptions& options);

}  // namespace bhydro::render::shaders
