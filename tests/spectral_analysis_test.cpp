// FFT harmonic analysis (plugin/src/core/analysis/spectral_analysis.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/error.h"
#include "bhydro/spectral_analysis.h"

namespace bhydro {
namespace {

TEST(SpectralAnalysisTest, RecoversMeanFirstAndSecondHarmonicsExactly) {
  const double w = 1.7, T = 2 * M_PI / w;
  const int periods = 12, per = 64;
  const std::complex<double> c1 = std::polar(0.8, 0.6), c2 = std::polar(0.15, -2.0);
  std::vector<double> x;
  for (int j = 0; j < periods * per; ++j) {
    const double t = j * T / per;
    const std::complex<double> e = std::exp(std::complex<double>(0, -w * t));
    x.push_back(0.3 + (c1 * e).real() + (c2 * e * e).real() + 0.05 * std::cos(3 * w * t));
  }
  const Harmonics h = analyseHarmonics(x, periods);
  EXPECT_NEAR(h.mean, 0.3, 1e-12);
  EXPECT_NEAR(std::abs(h.first - c1), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(h.second - c2), 0.0, 1e-12);
}

TEST(SpectralAnalysisTest, DetrendingRemovesASlowOscillationsLeakage) {
  // A slow oscillation (1/17 of the wave frequency, not periodic in the record) ten times larger
  // than the first harmonic leaks into it by several percent without detrending; with it, by
  // less than 1 %.
  const double w = 2.2, T = 2 * M_PI / w;
  const int periods = 6, per = 64;
  const std::complex<double> c1 = std::polar(0.1, 0.4);
  std::vector<double> x;
  for (int j = 0; j < periods * per; ++j) {
    const double t = j * T / per;
    x.push_back(1.0 * std::sin(0.13 * t + 0.5) + (c1 * std::exp(std::complex<double>(0, -w * t))).real());
  }
  EXPECT_GT(std::abs(analyseHarmonics(x, periods).first - c1), 0.05 * std::abs(c1));
  EXPECT_LT(std::abs(analyseHarmonicsDetrended(x, periods).first - c1), 0.01 * std::abs(c1));
}

TEST(SpectralAnalysisTest, AmplitudeSpectrumPeaksAtTheSignalFrequency) {
  std::vector<double> x, omega, amp;
  const double dt = 0.05;
  for (int j = 0; j < 4000; ++j) x.push_back(2.0 * std::sin(2 * M_PI * 0.5 * j * dt));
  amplitudeSpectrum(x, dt, omega, amp);
  std::size_t peak = 1;
  for (std::size_t k = 1; k < amp.size(); ++k)
    if (amp[k] > amp[peak]) peak = k;
  EXPECT_NEAR(omega[peak], M_PI, 0.01);
  EXPECT_NEAR(amp[peak], 2.0, 0.01);
}

// Welch's density integrates to the variance (two sinusoids, amplitudes 2 and 0.5: 2 + 0.125),
// each line's power sits at its frequency, and a bad segment length is an error.
TEST(SpectralAnalysisTest, WelchDensityIntegratesToTheVarianceAtTheRightFrequencies) {
  std::vector<double> x, omega, density;
  const double dt = 0.1, w1 = 1.3, w2 = 4.0;
  for (int j = 0; j < 40000; ++j) x.push_back(3.0 + 2.0 * std::sin(w1 * j * dt) + 0.5 * std::cos(w2 * j * dt + 1.0));
  welchSpectrum(x, dt, 1024, omega, density);
  const double dw = omega[1] - omega[0];
  double total = 0.0, near1 = 0.0, near2 = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    total += density[k] * dw;
    if (std::abs(omega[k] - w1) < 4 * dw) near1 += density[k] * dw;
    if (std::abs(omega[k] - w2) < 4 * dw) near2 += density[k] * dw;
  }
  EXPECT_NEAR(total, 2.125, 0.01 * 2.125);
  EXPECT_NEAR(near1, 2.0, 0.02 * 2.0);
  EXPECT_NEAR(near2, 0.125, 0.02 * 0.125);
  EXPECT_THROW(welchSpectrum(x, dt, 4, omega, density), Error);
  EXPECT_THROW(welchSpectrum(x, dt, x.size() + 1, omega, density), Error);
}

}  // namespace
}  // namespace bhydro
