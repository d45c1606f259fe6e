// Harmonic analysis of a periodic record by FFT (FFTW): the way the seed paper turns simulated
// time series into first- and second-order responses and drift forces.
#pragma once

#include <complex>
#include <vector>

namespace bhydro {

struct Harmonics {
  double mean = 0.0;                 // zero-frequency component
  std::complex<double> first{0, 0};  // complex amplitude at w: x(t) ~ Re{first e^{-i w t}}
  std::complex<double> second{0, 0};  // at 2 w
};

// `samples` cover exactly `periods` periods of the fundamental, uniformly (no end point), so that
// w falls on FFT bin `periods` and 2 w on bin 2 `periods`: no leakage for a periodic signal.
// Complex amplitudes use the time factor exp(-i w t) with t = 0 at the first sample.
Harmonics analyseHarmonics(const std::vector<double>& samples, int periods);

// The same by a joint least-squares fit of a polynomial trend of `degree` and the first three
// harmonics (the mean is the record's): slow motions far below w (a soft mooring's transient, as
// in the seed paper's Figure 9) then no longer leak into the harmonics of a short record.
Harmonics analyseHarmonicsDetrended(const std::vector<double>& samples, int periods, int degree = 3);

// The same at an arbitrary frequency: `cycles` (not necessarily whole) periods of the fundamental
// in the record, e.g. at the encounter frequency of a drifting body.
Harmonics analyseHarmonicsAt(const std::vector<double>& samples, double cycles, int degree = 3);

// The one-sided amplitude spectrum |X(w_k)| of a record sampled every dt (for plots such as the
// seed paper's Figure 9): frequencies (rad/s) and amplitudes.
void amplitudeSpectrum(const std::vector<double>& samples, double dt, std::vector<double>& omega,
                       std::vector<double>& amplitude);

// The one-sided power spectral density of a stationary record sampled every dt, by Welch's
// method (Welch 1967: Hann-windowed segments of `segment` samples overlapping by half, each with
// its mean removed, periodograms averaged): omega_k = 2 pi k / (segment dt) (rad/s) and S(omega_k)
// in units^2 s/rad, normalised so that int_0^inf S dw is the variance.
void welchSpectrum(const std::vector<double>& samples, double dt, std::size_t segment, std::vector<double>& omega,
                   std::vector<double>& density);

}  // namespace bhydro
