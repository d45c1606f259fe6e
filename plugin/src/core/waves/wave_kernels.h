// Inner loops of the wave model over (points x components), compiled with vectorised maths
// (see plugin/CMakeLists.txt). Inputs are finite: no infinity reaches here (deep water is a flag).
#pragma once

#include <cstddef>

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

// Which sine and cosine the kernels use, per thread: kFast (the default: fdlibm's minimax
// kernels, vector_math.h sinCos) or kReference (the Taylor series of issue 2, sinCosTaylor), kept
// so that tests can check the fast path against the evaluation it replaced.
enum class WaveKernelPath { kFast, kReference };
WaveKernelPath waveKernelPath();
void setWaveKernelPath(WaveKernelPath path);

void kernelElevations(const WaveKernelInput& in, const double* x, const double* y, std::size_t n, double t,
                      double* eta_out, double* scratch);
void kernelSample(const WaveKernelInput& in, const double* x, const double* y, const double* z, std::size_t n,
                  double t, const PressureTerms& terms, double* eta_out, double* pressure_out,
                  WaveKinematics* kinematics_out, double* scratch);  // scratch: 3 x components

}  // namespace bhydro::detail
