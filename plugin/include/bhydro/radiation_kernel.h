// Radiation memory of linear seakeeping (Cummins 1962; Ogilvie 1964): the retardation kernel
// K(t), the infinite-frequency added mass A(inf), and the frequency-domain coefficients
// rebuilt from them. Pure functions; equations and sources in docs/theory-radiation.md.
//
// With the time factor exp(-i w t) (hydro_database.h) the radiation force on a body moving with
// velocity v(t) is
//   F(t) = -A(inf) dv/dt - int_0^t K(tau) v(t - tau) d tau,                       (Cummins)
//   K(t) = (2/pi) int_0^inf B(w) cos(w t) dw,                                   (eq. K)
//   A(w) = A(inf) - (1/w) int_0^inf K(t) sin(w t) dt,                           (Ogilvie)
//   B(w) =          int_0^inf K(t) cos(w t) dt.
#pragma once

#include <vector>

#include "bhydro/hydro_database.h"

namespace bhydro {

// B_ij(w) = coefficient_ij / w^power_ij for w > omega_start: the high-frequency tail beyond the
// last tabulated frequency, continuous with it.
struct DampingTail {
  double omega_start = 0.0;                   // rad/s, the last tabulated frequency
  Mat6 coefficient = Mat6::Zero();            // B_ij(omega_start) omega_start^n
  Eigen::Matrix<int, 6, 6> power = Eigen::Matrix<int, 6, 6>::Constant(3);  // n_ij in [2, 8]
};

// Fits the tail to the last (up to) three tabulated points per entry: n = least-squares slope
// of log|B| against log w, rounded to an integer and clamped to [2, 8] (n >= 2 keeps K(0)
// finite). Where the last points change sign, grow, or are zero, n = default_power.
// fixed_power > 0 imposes that n on every entry instead.
DampingTail fitDampingTail(const std::vector<double>& omega, const std::vector<Mat6>& damping,
                           int fixed_power = 0, int default_power = 3);

// K(t) for the damping model "piecewise linear through the table (with B(0) = 0 below the first
// frequency, unless the table starts at w = 0), then the tail": each linear piece is integrated
// against cos(w t) exactly (Filon's method), the tail c / w^n analytically through the cosine
// and sine integrals. Exact for that model at any t >= 0 (to rounding).
Mat6 retardationKernelAt(const std::vector<double>& omega, const std::vector<Mat6>& damping,
                         const DampingTail& tail, double t);

struct KernelOptions {
  double time_step = 0.0;         // s, kernel sampling; 0: max(0.1 / w_max, T_search / 6000), with
                                  //    T_search the duration if given, else the search time below
  double duration = 0.0;          // s, truncation time; 0: from the decay of K (below)
  // Automatic truncation: the smallest T such that |K_ij(t)| <= decay_tolerance * max_t |K_ij| for
  // all t in [T, search_time] and every entry that is not negligible (max |K_ij| > 1e-6 max |K|).
  double decay_tolerance = 1e-3;
  // Longest T considered: this, but no more than 2 pi / (largest frequency spacing), beyond
  // which K from a table of spacing dw repeats artefacts of the table.
  double search_time = 150.0;
  int tail_power = 0;             // 0: fitted per entry (fitDampingTail), else imposed
};

struct RetardationKernel {
  double dt = 0.0;                // s
  std::vector<Mat6> samples;      // K(n dt), n = 0 .. size-1; kg/s^2 (force per velocity per time)
  DampingTail tail;
  bool decayed = true;            // false: K had not decayed to the tolerance by search_time
  double duration() const { return samples.empty() ? 0.0 : dt * double(samples.size() - 1); }
  // Linear interpolation between samples; zero beyond duration().
  Mat6 at(double t) const;
};

RetardationKernel computeRetardationKernel(const std::vector<double>& omega, const std::vector<Mat6>& damping,
                                           const KernelOptions& options = {});
inline RetardationKernel computeRetardationKernel(const HydroDatabase& db, const KernelOptions& options = {}) {
  return computeRetardationKernel(db.omega, db.damping, options);
}

// The kernels K_ab(t) of B bodies solved together (damping[w] 6B x 6B, blocks B_ab), [a][b], on
// one time grid: that of the diagonal blocks' kernels (the finest step, the longest decay) where
// `options` leave time_step or duration at 0, so that a cross kernel is truncated no earlier than
// the bodies' own (docs/theory-radiation.md, "Several bodies").
std::vector<std::vector<RetardationKernel>> computeCoupledRetardationKernels(const std::vector<double>& omega,
                                                                             const std::vector<Eigen::MatrixXd>& damping,
                                                                             const KernelOptions& options = {});

// int_0^T K(t) exp(i w t) dt for the sampled kernel taken piecewise linear (Filon): the real part
// is B(w), the imaginary part is w (A(inf) - A(w)).
Eigen::Matrix<Complex, 6, 6> kernelFourierTransform(const RetardationKernel& kernel, double omega);
// B(w) and A(w) rebuilt from K and A(inf) (Ogilvie 1964).
Mat6 dampingFromKernel(const RetardationKernel& kernel, double omega);
Mat6 addedMassFromKernel(const RetardationKernel& kernel, const Mat6& added_mass_inf, double omega);

// Ogilvie's relation as a check of a table against the kernel made from it: at each tabulated
// frequency w_k > 0, max_ij |A_ij(w_k) - A'_ij(w_k)| / max_ij |A_ij(w_k)|, with A' rebuilt from K
// and `added_mass_inf` (addedMassFromKernel); 0 at w_k = 0. A table whose damping has a peak
// narrower than its frequency spacing (a moonpool's or a gap's piston resonance), or a kernel cut
// before that peak's ringing has died out, shows here as a mismatch of percents around the peak
// and beyond it (docs/theory-radiation.md, sec. 2, "Narrow resonances").
std::vector<double> addedMassMismatch(const std::vector<double>& omega, const std::vector<Mat6>& added_mass,
                                      const Mat6& added_mass_inf, const RetardationKernel& kernel);

struct AddedMassInfEstimate {
  Mat6 value = Mat6::Zero();   // mean over the frequencies of A(w) + (1/w) int K sin(w t) dt
  Mat6 spread = Mat6::Zero();  // standard deviation over the frequencies (a consistency check)
};
// A(inf) from the tabulated A(w) and K (Ogilvie 1964), for databases without it. Frequencies
// w = 0 are skipped.
AddedMassInfEstimate estimateAddedMassInf(const std::vector<double>& omega, const std::vector<Mat6>& added_mass,
                                          const RetardationKernel& kernel);

}  // namespace bhydro
