#include "bhydro/spectral_analysis.h"

#include <fftw3.h>

#include <Eigen/Dense>

#include <cmath>
#include <mutex>

#include "bhydro/error.h"

namespace bhydro {
namespace {

// FFTW's planner is not thread-safe; execution of distinct plans is.
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}

std::vector<std::complex<double>> realFft(const std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  std::vector<double> in(x);
  std::vector<std::complex<double>> out(n / 2 + 1);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(plannerMutex());
    plan = fftw_plan_dft_r2c_1d(n, in.data(), reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
  }
  fftw_execute(plan);
  {
    std::lock_guard<std::mutex> lock(plannerMutex());
    fftw_destroy_plan(plan);
  }
  return out;
}

}  // namespace

Harmonics analyseHarmonics(const std::vector<double>& samples, int periods) {
  const std::size_t n = samples.size();
  if (periods < 1 || n < static_cast<std::size_t>(4 * periods + 1))
    throw Error("harmonic analysis needs at least 4 samples per period over >= 1 period");
  const auto X = realFft(samples);
  // FFTW computes X_k = sum x_j e^{-2 pi i j k / n}. For x(t) = Re{C e^{-i w t}} sampled at
  // t_j = j T_total / n, bin k = periods holds (n / 2) conj(C): C = 2 conj(X_k) / n.
  Harmonics h;
  h.mean = X[0].real() / static_cast<double>(n);
  h.first = 2.0 * std::conj(X[periods]) / static_cast<double>(n);
  if (static_cast<std::size_t>(2 * periods) < X.size()) h.second = 2.0 * std::conj(X[2 * periods]) / static_cast<double>(n);
  return h;
}

Harmonics analyseHarmonicsDetrended(const std::vector<double>& samples, int periods, int degree) {
  const int unknowns = degree + 1 + 6;
  if (degree < 0 || samples.size() < static_cast<std::size_t>(4 * unknowns)) return analyseHarmonics(samples, periods);
  return analyseHarmonicsAt(samples, static_cast<double>(periods), degree);
}

Harmonics analyseHarmonicsAt(const std::vector<double>& samples, double cycles, int degree) {
  const std::size_t n = samples.size();
  const int harmonics = 3;
  const int unknowns = degree + 1 + 2 * harmonics;
  if (degree < 0 || n < static_cast<std::size_t>(4 * unknowns) || !(cycles > 0.5))
    throw Error("harmonic fit needs at least half a period and 4 samples per unknown");
  // Joint least squares of a polynomial trend (scaled abscissa s in [-1, 1]) and the first three
  // harmonics: unlike subtracting a fitted trend first, the harmonics are not biased by the part
  // of them a polynomial can absorb over a finite record.
  Eigen::MatrixXd V(n, unknowns);
  Eigen::VectorXd y(n);
  const double dphase = 2.0 * 3.14159265358979323846 * cycles / static_cast<double>(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double s = 2.0 * (static_cast<double>(j) + 0.5) / static_cast<double>(n) - 1.0;
    double p = 1.0;
    for (int d = 0; d <= degree; ++d) {
      V(j, d) = p;
      p *= s;
    }
    for (int k = 1; k <= harmonics; ++k) {
      V(j, degree + 2 * k - 1) = std::cos(k * dphase * static_cast<double>(j));
      V(j, degree + 2 * k) = std::sin(k * dphase * static_cast<double>(j));
    }
    y[j] = samples[j];
  }
  const Eigen::VectorXd c = V.colPivHouseholderQr().solve(y);
  // x = a cos(w t) + b sin(w t) = Re{(a + i b) e^{-i w t}}.
  Harmonics h;
  h.first = {c[degree + 1], c[degree + 2]};
  h.second = {c[degree + 3], c[degree + 4]};
  double mean = 0.0;
  for (double v : samples) mean += v;
  h.mean = mean / static_cast<double>(n);
  return h;
}

void amplitudeSpectrum(const std::vector<double>& samples, double dt, std::vector<double>& omega,
                       std::vector<double>& amplitude) {
  const std::size_t n = samples.size();
  if (n < 4 || !(dt > 0)) throw Error("spectrum needs at least 4 samples and dt > 0");
  const auto X = realFft(samples);
  omega.resize(X.size());
  amplitude.resize(X.size());
  for (std::size_t k = 0; k < X.size(); ++k) {
    omega[k] = 2.0 * 3.14159265358979323846 * k / (n * dt);
    amplitude[k] = std::abs(X[k]) * (k == 0 ? 1.0 : 2.0) / static_cast<double>(n);
  }
}

}  // namespace bhydro

namespace bhydro {

void welchSpectrum(const std::vector<double>& samples, double dt, std::size_t segment, std::vector<double>& omega,
                   std::vector<double>& density) {
  const std::size_t n = samples.size();
  if (!(dt > 0) || segment < 8 || segment > n)
    throw Error("Welch spectrum needs dt > 0 and 8 <= segment (" + std::to_string(segment) + ") <= samples (" +
                std::to_string(n) + ")");
  // Welch (1967): Hann-windowed segments overlapping by half, each detrended by its mean; the
  // one-sided density S(w_k) = 2 |X_k|^2 dt / (2 pi sum w_n^2) so that int_0^inf S dw = variance.
  std::vector<double> window(segment);
  double window_power = 0.0;
  for (std::size_t i = 0; i < segment; ++i) {
    window[i] = 0.5 * (1.0 - std::cos(2.0 * 3.14159265358979323846 * double(i) / double(segment)));
    window_power += window[i] * window[i];
  }
  const std::size_t bins = segment / 2 + 1;
  omega.assign(bins, 0.0);
  density.assign(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) omega[k] = 2.0 * 3.14159265358979323846 * double(k) / (double(segment) * dt);
  std::size_t count = 0;
  std::vector<double> piece(segment);
  for (std::size_t start = 0; start + segment <= n; start += segment / 2, ++count) {
    double mean = 0.0;
    for (std::size_t i = 0; i < segment; ++i) mean += samples[start + i];
    mean /= double(segment);
    for (std::size_t i = 0; i < segment; ++i) piece[i] = (samples[start + i] - mean) * window[i];
    const auto X = realFft(piece);
    for (std::size_t k = 0; k < bins; ++k) {
      const double one_sided = (k == 0 || 2 * k == segment) ? 1.0 : 2.0;
      density[k] += one_sided * std::norm(X[k]) * dt / (2.0 * 3.14159265358979323846 * window_power);
    }
  }
  for (double& d : density) d /= double(count);
}

}  // namespace bhydro
