// Inner loops of the wave model over (points x components), compiled with vectorised maths
// (see plugin/CMakeLists.txt). Inputs are finite: no infinity reaches here (deep water is a flag).
#pragma once

#include <cstddef>
#include <vector>

#include "bhydro/waves.h"

namespace bhydro::detail {

struct WaveKernelInput {
  std::size_t count = 0;       // components
  const double* kx = nullptr;  // k cos(beta)
  const double* ky = nullptr;  // k sin(beta)
  const double* k = nullptr;
  const double* amp = nullptr;        // A, before the ramp
  const double* omega = nullptr;
  const double* phase = nullptr;
  const double* gk_over_w = nullptr;  // g k / w
  const double* g_over_w = nullptr;   // g / w
  // Per-component velocity factors (before the ramp): A g k_x / w, A g k_y / w, A g k / w.
  const double* amp_u = nullptr;
  const double* amp_v = nullptr;
  const double* amp_w = nullptr;
  double ramp = 1.0;
  double gravity = kDefaultGravity;
  double density = kDefaultDensity;
  bool deep = true;
  double depth = 0.0;  // m, when !deep
  AboveWaterModel above_water = AboveWaterModel::kWheeler;
};

// How the kernels evaluate, per thread:
// - kFast (the default): points in blocks of kPointBlock, the loop over components outside and
//   the one over the block's points inside (vectorised over points), fdlibm's minimax sine and
//   cosine (vector_math.h sinCos);
// - kPointLoops: one point at a time, the loops over components vectorised, the same sine and
//   cosine (the default until issue 13's second session), kept for the benchmarks' ratios;
// - kReference: one point at a time, the Taylor series of issue 2 (sinCosTaylor), kept so that
//   tests can check the default against the evaluation it replaced.
// All three evaluate the same formulas; they differ in rounding only.
enum class WaveKernelPath { kFast, kPointLoops, kReference };
constexpr std::size_t kPointBlock = 8;
WaveKernelPath waveKernelPath();
void setWaveKernelPath(WaveKernelPath path);

// The per-component constants of a wave field, structure of arrays: what WaveField holds, built
// by the same append() (waves.cpp), so that a copy built from a field's public description is
// bitwise the field's own.
struct WaveKernelArrays {
  std::vector<double> kx, ky, k, amp, omega, phase, gk_over_w, g_over_w, amp_u, amp_v, amp_w;
  void append(const WaveComponent& c, double gravity);  // c.wavenumber already solved
  WaveKernelInput input(const WaveFieldSettings& settings, double ramp) const;
};

// The cosines and sines of every component's phase at a fixed set of points (one body's hull
// vertices), kept from one evaluation to the next so that the next one rotates them by the
// phase increment instead of evaluating them afresh (kernelSampleCarried). Belongs to one caller
// (not thread-safe); any other point count, wave field or kernel path starts afresh.
struct CarriedPhases {
  std::size_t points = 0;           // 0: nothing stored
  int evaluations_since_exact = 0;  // rotations since the pairs were evaluated afresh
  double t = 0.0;                   // s, time of the stored pairs
  std::vector<double> x, y;         // m, where they were evaluated (padded to whole blocks)
  std::vector<double> c, s;         // per block of kPointBlock points: component major, point minor
  void reset();
};

// kernelSample() (no kinematics) at the same points as the last call with `state`: the phases'
// cosines and sines rotated from the stored ones (angle addition, see wave_kernels.cpp) where the
// increment is small, evaluated afresh elsewhere and every kCarriedRefresh calls. The caller
// resets `state` when the wave field changes.
void kernelSampleCarried(const WaveKernelInput& in, const double* x, const double* y, const double* z,
                         std::size_t n, double t, const PressureTerms& terms, double* eta_out, double* pressure_out,
                         CarriedPhases& state, double* scratch);  // scratch: 3 x components

// WaveField::sample() with carried phases: the field's constants are copied into `arrays` (and
// `state` reset) whenever `source` differs from the field's components and settings.
struct CarriedWaveSample {
  std::vector<WaveComponent> source;
  WaveFieldSettings settings;
  WaveKernelArrays arrays;
  CarriedPhases phases;
  std::vector<double> scratch;
};
void sampleCarried(const WaveField& waves, const double* x, const double* y, const double* z, std::size_t n,
                   double t, const PressureTerms& terms, double* eta_out, double* pressure_out,
                   CarriedWaveSample& state);

void kernelElevations(const WaveKernelInput& in, const double* x, const double* y, std::size_t n, double t,
                      double* eta_out, double* scratch);
void kernelSample(const WaveKernelInput& in, const double* x, const double* y, const double* z, std::size_t n,
                  double t, const PressureTerms& terms, double* eta_out, double* pressure_out,
                  WaveKinematics* kinematics_out, double* scratch);  // scratch: 3 x components

}  // namespace bhydro::detail
