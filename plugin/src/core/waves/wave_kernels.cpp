// The loops over the wave components evaluate exp, sin and cos with the call-free polynomial
// versions of vector_math.h, which `#pragma omp simd` vectorises (8 components at a time with
// AVX-512) without -ffast-math. Nothing here tests for NaN or infinity.
#include "wave_kernels.h"

#include <algorithm>
#include <cmath>

#include "vector_math.h"

namespace bhydro::detail {
namespace {

// The component arrays are read through local restrict pointers: read through `in`, GCC
// vectorises their loads as gathers (the pointer being reloaded each iteration).
inline double elevationFrom(const WaveKernelInput& in, const double* __restrict c) {
  double eta = 0.0;
  const std::size_t m = in.count;
  const double* __restrict amp = in.amp;
#pragma omp simd reduction(+ : eta)
  for (std::size_t j = 0; j < m; ++j) eta += amp[j] * c[j];
  return eta * in.ramp;
}

// Phases theta_j = k_j . x - w_j t + phase_j at (x, y), their cosines into c and sines into s.
// Phases beyond kMaxFastPhase (a very long simulation time or a far-away point) take the
// library's sin and cos, whose argument reduction is exact for any size.
template <WaveKernelPath kPath>
inline void phasesCosSin(const WaveKernelInput& in, double x, double y, double t, double* __restrict c,
                         double* __restrict s) {
  const std::size_t m = in.count;
  const double* __restrict kx = in.kx;
  const double* __restrict ky = in.ky;
  const double* __restrict omega = in.omega;
  const double* __restrict phase = in.phase;
  double largest = 0.0;
#pragma omp simd reduction(max : largest)
  for (std::size_t j = 0; j < m; ++j) {
    const double th = kx[j] * x + ky[j] * y - omega[j] * t + phase[j];
    s[j] = th;
    largest = largest > std::abs(th) ? largest : std::abs(th);
  }
  if (largest <= kMaxFastPhase) {
#pragma omp simd
    for (std::size_t j = 0; j < m; ++j) {
      if constexpr (kPath == WaveKernelPath::kFast) sinCos(s[j], s[j], c[j]);
      else sinCosTaylor(s[j], s[j], c[j]);
    }
  } else {
    for (std::size_t j = 0; j < m; ++j) {
      c[j] = std::cos(s[j]);
      s[j] = std::sin(s[j]);
    }
  }
}

thread_local WaveKernelPath current_path = WaveKernelPath::kFast;

template <WaveKernelPath kPath>
void elevationsOn(const WaveKernelInput& in, const double* x, const double* y, std::size_t n, double t,
                  double* eta_out, double* scratch) {
  double* c = scratch;
  double* s = scratch + in.count;
  for (std::size_t i = 0; i < n; ++i) {
    phasesCosSin<kPath>(in, x[i], y[i], t, c, s);
    eta_out[i] = elevationFrom(in, c);
  }
}

}  // namespace

WaveKernelPath waveKernelPath() { return current_path; }
void setWaveKernelPath(WaveKernelPath path) { current_path = path; }

void kernelElevations(const WaveKernelInput& in, const double* x, const double* y, std::size_t n, double t,
                      double* eta_out, double* scratch) {
  if (current_path == WaveKernelPath::kReference)
    elevationsOn<WaveKernelPath::kReference>(in, x, y, n, t, eta_out, scratch);
  else
    elevationsOn<WaveKernelPath::kFast>(in, x, y, n, t, eta_out, scratch);
}

// Velocity potential of each component: Phi_j = (g A_j / w_j) f_j(z) sin(theta_j), with
// f = cosh k(z+h) / cosh kh, or exp(kz) in deep water (Newman 1977, eq. 6.20). Hence
//   dPhi/dt = -g A f cos(theta),  grad Phi = (g A k / w) (f cos(theta) cos(beta),
//   f cos(theta) sin(beta), fz sin(theta)),  fz = sinh k(z+h) / cosh kh.
// The regular wave in deep water with Wheeler stretching, the most common case, without the
// component loops' overhead: same formulas as the general path below.
void sampleOneDeepWheeler(const WaveKernelInput& in, const double* x, const double* y, const double* z,
                          std::size_t n, double t, const PressureTerms& terms, double* eta_out,
                          double* pressure_out) {
  const double rho = in.density, g = in.gravity, r = in.ramp;
  const double kx = in.kx[0], ky = in.ky[0], k = in.k[0], a = in.amp[0] * r;
  const double au = in.amp_u[0] * r, av = in.amp_v[0] * r, aw = in.amp_w[0] * r;
  const double th0 = in.phase[0] - in.omega[0] * t;
  for (std::size_t i = 0; i < n; ++i) {
    const double th = kx * x[i] + ky * y[i] + th0;
    const double c = std::cos(th);
    const double eta = a * c;
    eta_out[i] = eta;
    const double zi = z[i];
    if (!pressure_out) continue;
    if (zi > eta) {
      pressure_out[i] = 0.0;
      continue;
    }
    const double zeff = std::min(zi - eta, 0.0);
    const double f = zeff == 0.0 ? 1.0 : std::exp(k * zeff);
    double p = 0.0;
    if (terms.hydrostatic) p -= rho * g * zi;
    if (terms.dynamic) p += rho * g * a * c * f;
    if (terms.quadratic) {
      const double sn = std::sin(th);
      const double u = au * c * f, v = av * c * f, w = aw * sn * f;
      p -= 0.5 * rho * (u * u + v * v + w * w);
    }
    pressure_out[i] = p;
  }
}

namespace {

template <WaveKernelPath kPath>
void sampleOn(const WaveKernelInput& in, const double* x, const double* y, const double* z, std::size_t n,
              double t, const PressureTerms& terms, double* eta_out, double* pressure_out,
              WaveKinematics* kinematics_out, double* scratch) {
  const std::size_t m = in.count;
  double* c = scratch;
  double* s = scratch + m;
  double* fe = scratch + 2 * m;  // the depth profile f (or f_z) of each component
  const double rho = in.density;
  const double g = in.gravity;
  const double h = in.depth;
  const bool need_kinematics = terms.dynamic || terms.quadratic || kinematics_out != nullptr;
  const double* __restrict k = in.k;
  const double* __restrict amp = in.amp;
  const double* __restrict amp_u = in.amp_u;
  const double* __restrict amp_v = in.amp_v;
  const double* __restrict amp_w = in.amp_w;
  if (m == 1 && in.deep && in.above_water == AboveWaterModel::kWheeler && kinematics_out == nullptr) {
    sampleOneDeepWheeler(in, x, y, z, n, t, terms, eta_out, pressure_out);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    double eta = 0.0;
    const double zi = z[i];
    if (m > 0) {
      phasesCosSin<kPath>(in, x[i], y[i], t, c, s);
      eta = elevationFrom(in, c);
    }
    eta_out[i] = eta;
    if (zi > eta && kinematics_out == nullptr) {
      // Dry: only the elevation was needed (no sine, no profile).
      if (pressure_out) pressure_out[i] = 0.0;
      continue;
    }
    double dphi_dt = 0.0, u = 0.0, v = 0.0, w = 0.0;
    if (need_kinematics && m > 0) {
      // Where the profile is evaluated: Wheeler stretching z' = h (z - eta) / (h + eta)
      // (Wheeler 1970; z' = z - eta in deep water), or linear extrapolation above z = 0.
      double zeff = zi;
      bool extrapolate = false;
      if (in.above_water == AboveWaterModel::kWheeler) {
        zeff = in.deep ? (zi - eta) : h * (zi - eta) / (h + eta);
        if (zeff > 0.0) zeff = 0.0;
      } else if (zi > 0.0) {
        zeff = 0.0;
        extrapolate = true;
      }
      const double dz = extrapolate ? zi : 0.0;
      double sum_p = 0.0, sum_u = 0.0, sum_v = 0.0, sum_w = 0.0;
      if (in.deep) {
        // f = f_z = exp(k z'), times the Taylor factor 1 + k dz above the waterline. The
        // exponentials are taken in a loop of their own so that the reductions below keep their
        // accumulators in registers.
        if (zeff == 0.0) {
#pragma omp simd
          for (std::size_t j = 0; j < m; ++j) fe[j] = 1.0 + k[j] * dz;
        } else {
#pragma omp simd
          for (std::size_t j = 0; j < m; ++j) fe[j] = expNonPositive(k[j] * zeff);
        }
#pragma omp simd reduction(+ : sum_p, sum_u, sum_v, sum_w)
        for (std::size_t j = 0; j < m; ++j) {
          const double cf = c[j] * fe[j];
          sum_p += amp[j] * cf;
          sum_u += amp_u[j] * cf;
          sum_v += amp_v[j] * cf;
          sum_w += amp_w[j] * s[j] * fe[j];
        }
      } else {
#pragma omp simd reduction(+ : sum_p, sum_u, sum_v, sum_w)
        for (std::size_t j = 0; j < m; ++j) {
          const double kj = k[j];
          // cosh k(z+h)/cosh kh and sinh k(z+h)/cosh kh, written with decaying exponentials.
          const double e = expNonPositive(kj * zeff);
          const double b = expNonPositive(-2.0 * kj * (zeff + h));
          const double d = 1.0 / (1.0 + expNonPositive(-2.0 * kj * h));
          double f = e * (1.0 + b) * d;
          double fz = e * (1.0 - b) * d;
          // Above the waterline (extrapolation): f(0) + k fz(0) dz, fz(0) + k f(0) dz.
          const double f_ext = f + kj * fz * dz;
          const double fz_ext = fz + kj * f * dz;
          f = f_ext;
          fz = fz_ext;
          const double cf = c[j] * f;
          sum_p += amp[j] * cf;
          sum_u += amp_u[j] * cf;
          sum_v += amp_v[j] * cf;
          sum_w += amp_w[j] * s[j] * fz;
        }
      }
      const double r = in.ramp;
      dphi_dt = -g * r * sum_p;
      u = r * sum_u;
      v = r * sum_v;
      w = r * sum_w;
    }
    if (kinematics_out) {
      kinematics_out[i].elevation = eta;
      kinematics_out[i].dphi_dt = dphi_dt;
      kinematics_out[i].velocity = Vec3(u, v, w);
    }
    if (pressure_out) {
      if (zi > eta) {
        pressure_out[i] = 0.0;
        continue;
      }
      // Seed paper eq. (3): p = -rho g z - rho dPhi/dt - 1/2 rho |grad Phi|^2.
      double p = 0.0;
      if (terms.hydrostatic) p -= rho * g * zi;
      if (terms.dynamic) p -= rho * dphi_dt;
      if (terms.quadratic) p -= 0.5 * rho * (u * u + v * v + w * w);
      pressure_out[i] = p;
    }
  }
}

}  // namespace

void kernelSample(const WaveKernelInput& in, const double* x, const double* y, const double* z, std::size_t n,
                  double t, const PressureTerms& terms, double* eta_out, double* pressure_out,
                  WaveKinematics* kinematics_out, double* scratch) {
  if (current_path == WaveKernelPath::kReference)
    sampleOn<WaveKernelPath::kReference>(in, x, y, z, n, t, terms, eta_out, pressure_out, kinematics_out, scratch);
  else
    sampleOn<WaveKernelPath::kFast>(in, x, y, z, n, t, terms, eta_out, pressure_out, kinematics_out, scratch);
}

}  // namespace bhydro::detail
