// Retardation kernel K(t) = (2/pi) int_0^inf B(w) cos(w t) dw (Cummins 1962; Ogilvie 1964), its
// Fourier transform and the A(inf) estimate. docs/theory-radiation.md, sections 1-3.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/radiation_kernel.h"
#include "special_functions.h"

namespace bhydro {
namespace {

void checkTable(const std::vector<double>& omega, const std::vector<Mat6>& table, const char* what) {
  if (omega.size() < 2) throw Error(std::string("retardation kernel: need at least two frequencies for ") + what);
  if (table.size() != omega.size())
    throw Error(std::string("retardation kernel: ") + what + " does not have one matrix per frequency");
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!(omega[i] >= 0) || !std::isfinite(omega[i]) || (i > 0 && !(omega[i] > omega[i - 1])))
      throw Error("retardation kernel: frequencies must be finite, >= 0 and strictly increasing");
  }
}

}  // namespace

DampingTail fitDampingTail(const std::vector<double>& omega, const std::vector<Mat6>& damping, int fixed_power,
                           int default_power) {
  checkTable(omega, damping, "damping");
  DampingTail tail;
  const std::size_t N = omega.size();
  tail.omega_start = omega[N - 1];
  const std::size_t p = std::min<std::size_t>(3, N);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double bN = damping[N - 1](i, j);
      int n = default_power;
      if (fixed_power > 0) {
        n = fixed_power;
      } else {
        // Least-squares slope of log|B| vs log w over the last p points, if they share a sign
        // and decrease in magnitude.
        bool usable = bN != 0.0 && omega[N - p] > 0.0;
        for (std::size_t k = N - p; usable && k + 1 < N; ++k) {
          const double a = damping[k](i, j), b = damping[k + 1](i, j);
          if (!(a * b > 0) || !(std::abs(b) < std::abs(a))) usable = false;
        }
        if (usable) {
          double sx = 0, sy = 0, sxx = 0, sxy = 0;
          for (std::size_t k = N - p; k < N; ++k) {
            const double x = std::log(omega[k]), y = std::log(std::abs(damping[k](i, j)));
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
          }
          const double slope = (p * sxy - sx * sy) / (p * sxx - sx * sx);
          n = static_cast<int>(std::lround(-slope));
        }
      }
      n = std::clamp(n, 2, 8);
      tail.power(i, j) = n;
      tail.coefficient(i, j) = bN * std::pow(tail.omega_start, n);
    }
  return tail;
}

Mat6 retardationKernelAt(const std::vector<double>& omega, const std::vector<Mat6>& damping, const DampingTail& tail,
                         double t) {
  checkTable(omega, damping, "damping");
  // (pi/2) K(t) = sum over linear pieces + tail. A piece [a, b] with B linear, centre m, slope s,
  // h = b - a, theta = h t / 2 (Filon 1928):
  //   int_a^b B cos(w t) dw = h [ B(m) cos(m t) sinc(theta) - s (h/2) sin(m t) jf(theta) ],
  //   jf(theta) = (sin theta - theta cos theta) / theta^2.
  Mat6 sum = Mat6::Zero();
  auto piece = [&](double a, double b, const Mat6& Ba, const Mat6& Bb) {
    const double h = b - a, m = 0.5 * (a + b), th = 0.5 * h * t;
    const double c1 = h * std::cos(m * t) * detail::sinc(th);
    const double c2 = -0.5 * h * h * std::sin(m * t) * detail::filonJ(th) / h;  // times (Bb - Ba)
    sum += (0.5 * c1) * (Ba + Bb) + c2 * (Bb - Ba);
  };
  if (omega[0] > 0.0) piece(0.0, omega[0], Mat6::Zero(), damping[0]);  // B(0) = 0 below the table
  for (std::size_t k = 0; k + 1 < omega.size(); ++k) piece(omega[k], omega[k + 1], damping[k], damping[k + 1]);
  // Tail: int_W^inf c w^-n cos(w t) dw = c W^(1-n) Re J_n(W t) (special_functions.h).
  const double W = tail.omega_start;
  std::array<double, 9> g{};
  std::array<bool, 9> have{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double c = tail.coefficient(i, j);
      if (c == 0.0) continue;
      const int n = tail.power(i, j);
      if (!have[n]) {
        g[n] = detail::powerTailIntegral(n, W * t).real();
        have[n] = true;
      }
      sum(i, j) += c * std::pow(W, 1.0 - n) * g[n];
    }
  return (2.0 / kPi) * sum;
}

Mat6 RetardationKernel::at(double t) const {
  if (samples.empty() || t < 0 || t > duration()) return Mat6::Zero();
  if (samples.size() == 1) return samples[0];
  const double x = t / dt;
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(x), samples.size() - 2);
  const double f = x - double(k);
  return (1.0 - f) * samples[k] + f * samples[k + 1];
}

RetardationKernel computeRetardationKernel(const std::vector<double>& omega, const std::vector<Mat6>& damping,
                                           const KernelOptions& options) {
  checkTable(omega, damping, "damping");
  RetardationKernel K;
  K.tail = fitDampingTail(omega, damping, options.tail_power);
  // Largest spacing inside the table (the ramp from 0 to the first frequency is not a spacing
  // of the table and does not limit the search).
  double max_spacing = 0;
  for (std::size_t k = 0; k + 1 < omega.size(); ++k) max_spacing = std::max(max_spacing, omega[k + 1] - omega[k]);
  const double search = options.duration > 0 ? options.duration
                                               : std::min(options.search_time, 2.0 * kPi / max_spacing);
  double dt = options.time_step;
  if (!(dt > 0)) dt = std::max(0.1 / omega.back(), search / 6000.0);
  if (!(dt > 0) || !std::isfinite(dt)) throw Error("retardation kernel: invalid time step");
  const std::size_t n = static_cast<std::size_t>(std::ceil(search / dt)) + 1;
  K.dt = dt;
  K.samples.resize(n);
  for (std::size_t k = 0; k < n; ++k) K.samples[k] = retardationKernelAt(omega, damping, K.tail, dt * double(k));
  if (options.duration > 0) return K;
  // Truncation from the decay, entry by entry: the last sample where some non-negligible K_ij is
  // above tolerance * max_t |K_ij|.
  Mat6 entry_peak = Mat6::Zero();
  for (const auto& m : K.samples) entry_peak = entry_peak.cwiseMax(m.cwiseAbs());
  const double peak = entry_peak.maxCoeff();
  std::size_t last = 0;
  for (std::size_t k = 0; k < n; ++k)
    for (int e = 0; e < 36; ++e)
      if (entry_peak(e) > 1e-6 * peak && std::abs(K.samples[k](e)) > options.decay_tolerance * entry_peak(e)) last = k;
  K.decayed = last + 1 < n;
  K.samples.resize(std::min(n, last + 2));
  return K;
}

Eigen::Matrix<Complex, 6, 6> kernelFourierTransform(const RetardationKernel& kernel, double omega) {
  // Each interval [t_k, t_k + dt] with K linear, centre m, slope s, theta = w dt / 2:
  //   int K exp(i w t) dt = exp(i w m) dt [ K(m) sinc(theta) + i s (dt/2) jf(theta) ].
  Eigen::Matrix<Complex, 6, 6> sum = Eigen::Matrix<Complex, 6, 6>::Zero();
  const double h = kernel.dt, th = 0.5 * omega * h;
  const double sc = detail::sinc(th), jf = detail::filonJ(th);
  for (std::size_t k = 0; k + 1 < kernel.samples.size(); ++k) {
    const double m = h * (double(k) + 0.5);
    const Complex e = std::exp(Complex(0.0, omega * m)) * h;
    const Mat6 Km = 0.5 * (kernel.samples[k] + kernel.samples[k + 1]);
    const Mat6 slope = (kernel.samples[k + 1] - kernel.samples[k]) / h;
    sum += (e * sc) * Km.cast<Complex>() + (e * Complex(0.0, 0.5 * h * jf)) * slope.cast<Complex>();
  }
  return sum;
}

Mat6 dampingFromKernel(const RetardationKernel& kernel, double omega) { return kernelFourierTransform(kernel, omega).real(); }

Mat6 addedMassFromKernel(const RetardationKernel& kernel, const Mat6& added_mass_inf, double omega) {
  if (!(omega > 0)) throw Error("addedMassFromKernel: omega must be > 0");
  return added_mass_inf - kernelFourierTransform(kernel, omega).imag() / omega;
}

std::vector<double> addedMassMismatch(const std::vector<double>& omega, const std::vector<Mat6>& added_mass,
                                      const Mat6& added_mass_inf, const RetardationKernel& kernel) {
  checkTable(omega, added_mass, "added mass");
  std::vector<double> mismatch(omega.size(), 0.0);
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const double scale = added_mass[k].cwiseAbs().maxCoeff();
    if (!(omega[k] > 0) || !(scale > 0)) continue;
    // A(w) = A(inf) - (1/w) int_0^T K(t) sin(w t) dt (Ogilvie 1964; eq. 2 of docs/theory-radiation.md).
    mismatch[k] = (added_mass[k] - addedMassFromKernel(kernel, added_mass_inf, omega[k])).cwiseAbs().maxCoeff() / scale;
  }
  return mismatch;
}

AddedMassInfEstimate estimateAddedMassInf(const std::vector<double>& omega, const std::vector<Mat6>& added_mass,
                                          const RetardationKernel& kernel) {
  checkTable(omega, added_mass, "added mass");
  std::vector<Mat6> est;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    if (!(omega[k] > 0)) continue;
    est.push_back(added_mass[k] + kernelFourierTransform(kernel, omega[k]).imag() / omega[k]);
  }
  AddedMassInfEstimate r;
  for (const auto& e : est) r.value += e / double(est.size());
  for (const auto& e : est) r.spread += (e - r.value).cwiseAbs2() / double(est.size());
  r.spread = r.spread.cwiseSqrt();
  return r;
}

std::vector<std::vector<RetardationKernel>> computeCoupledRetardationKernels(const std::vector<double>& omega,
                                                                             const std::vector<Eigen::MatrixXd>& damping,
                                                                             const KernelOptions& options) {
  const std::size_t n = damping.empty() ? 0 : std::size_t(damping.front().rows()) / 6;
  auto block = [&](std::size_t a, std::size_t b) {
    std::vector<Mat6> out;
    for (const auto& d : damping) out.push_back(d.block<6, 6>(Eigen::Index(6 * a), Eigen::Index(6 * b)));
    return out;
  };
  KernelOptions grid = options;
  if (grid.time_step <= 0.0 || grid.duration <= 0.0) {
    double dt = 1e300, duration = 0.0;
    for (std::size_t a = 0; a < n; ++a) {
      const RetardationKernel k = computeRetardationKernel(omega, block(a, a), options);
      dt = std::min(dt, k.dt);
      duration = std::max(duration, k.duration());
    }
    if (grid.time_step <= 0.0) grid.time_step = dt;
    if (grid.duration <= 0.0) grid.duration = duration;
  }
  std::vector<std::vector<RetardationKernel>> kernels(n);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) kernels[a].push_back(computeRetardationKernel(omega, block(a, b), grid));
  return kernels;
}

}  // namespace bhydro
