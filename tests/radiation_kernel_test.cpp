// Retardation kernel, tail treatment, A(inf) (Ogilvie 1964) and the coefficients rebuilt from K,
// against closed forms (tests/radiation_test_cases.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>

#include "../plugin/src/core/radiation/special_functions.h"
#include "bhydro/error.h"
#include "bhydro/radiation_kernel.h"
#include "radiation_test_cases.h"

using namespace bhydro;

namespace {

// x^(n-1) int_x^inf u^-n cos(u) du by composite Simpson, in s = ln u up to u = 10 and in u beyond,
// plus the asymptotic remainder: a slow, independent reference.
double simpson(double a, double b, int steps, const std::function<double(double)>& f) {
  const double h = (b - a) / steps;
  double s = f(a) + f(b);
  for (int k = 1; k < steps; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return s * h / 3.0;
}

double referenceTail(int n, double x) {
  double s = 0;
  const double split = std::max(x, 10.0);
  if (x < split)
    s += simpson(std::log(x), std::log(split), 200000, [&](double v) {
      const double u = std::exp(v);
      return std::pow(u, 1 - n) * std::cos(u);
    });
  const double X = split + 2000.0;
  s += simpson(split, X, 400000, [&](double u) { return std::pow(u, -n) * std::cos(u); });
  s += -std::sin(X) * std::pow(X, -n);  // int_X^inf u^-n cos u du = -sin(X) X^-n + O(X^-n-1)
  return std::pow(x, n - 1) * s;
}

}  // namespace

TEST(RadiationKernel, PowerTailIntegralMatchesQuadrature) {
  for (int n : {2, 3, 5, 8})
    for (double x : {0.05, 1.0, 4.0, 9.99, 10.01, 12.0, 40.0}) {
      const double ref = referenceTail(n, x);
      const double got = detail::powerTailIntegral(n, x).real();
      EXPECT_NEAR(got, ref, 1e-8 / (n - 1.0)) << "n = " << n << ", x = " << x;
    }
  // x = 0: int_W^inf w^-n dw = W^(1-n) / (n-1).
  EXPECT_DOUBLE_EQ(detail::powerTailIntegral(3, 0.0).real(), 0.5);
  // Continuity across the switch of method at x = 10.
  for (int n = 2; n <= 8; ++n) {
    const auto a = detail::powerTailIntegral(n, 10.0 - 1e-9), b = detail::powerTailIntegral(n, 10.0 + 1e-9);
    EXPECT_NEAR(std::abs(a - b), 0.0, 1e-9) << n;  // the Laguerre rule is good to ~2e-10 at x = 10
  }
}

TEST(RadiationKernel, TailFitRecoversPowerLaw) {
  std::vector<double> w = {0.5, 1.0, 1.5, 2.0, 2.5};
  std::vector<Mat6> B(w.size(), Mat6::Zero());
  for (std::size_t k = 0; k < w.size(); ++k) {
    B[k](2, 2) = 7.0 / std::pow(w[k], 3);
    B[k](0, 0) = 2.0 / std::pow(w[k], 5);
    B[k](1, 1) = w[k];  // growing: falls back to the default power
  }
  const DampingTail t = fitDampingTail(w, B);
  EXPECT_EQ(t.power(2, 2), 3);
  EXPECT_NEAR(t.coefficient(2, 2), 7.0, 1e-12);
  EXPECT_EQ(t.power(0, 0), 5);
  EXPECT_EQ(t.power(1, 1), 3);
  EXPECT_EQ(t.coefficient(3, 3), 0.0);
  EXPECT_EQ(fitDampingTail(w, B, 4).power(2, 2), 4);
}

// For B = c / w^n on [W, inf) and linear below, K(0) = (2/pi) (int_0^W B + c W^(1-n)/(n-1)):
// the tail integral in closed form.
TEST(RadiationKernel, KernelAtZeroIncludesTheTail) {
  std::vector<double> w = {1.0, 2.0};
  std::vector<Mat6> B(2, Mat6::Zero());
  B[0](2, 2) = 4.0;  // B = 4 / w^2 at w = 1, 2
  B[1](2, 2) = 1.0;
  const DampingTail tail = fitDampingTail(w, B);
  ASSERT_EQ(tail.power(2, 2), 2);
  const double piecewise = 0.5 * 1.0 * 4.0 + 0.5 * (4.0 + 1.0) * 1.0;  // [0,1] ramp + [1,2] trapezoid
  const double tail_integral = 4.0 * std::pow(2.0, -1.0);            // c W^(1-n)/(n-1), c = 4
  EXPECT_NEAR(retardationKernelAt(w, B, tail, 0.0)(2, 2), 2.0 / kPi * (piecewise + tail_integral), 1e-12);
}

TEST(RadiationKernel, MatchesClosedFormKernels) {
  const test::TwoPoleMatrix m;
  const HydroDatabase db = m.database();
  const RetardationKernel K = computeRetardationKernel(db);
  EXPECT_TRUE(K.decayed);
  double peak = 0;
  for (int i = 0; i < 6; ++i) peak = std::max(peak, std::abs(m.K(0)(i, i)));
  double worst = 0;
  for (double t = 0; t <= 20.0; t += 0.05) {
    const Mat6 err = K.at(t) - m.K(t);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double scale = std::abs(m.e[i][j].k0);
        if (scale == 0) {
          EXPECT_EQ(K.at(t)(i, j), 0.0);
          continue;
        }
        worst = std::max(worst, std::abs(err(i, j)) / scale);
      }
  }
  // Tabulated to 8 rad/s with dw = 0.04 plus the fitted tail: within 0.5 % of each K_ij(0).
  EXPECT_LT(worst, 5e-3);
  std::printf("two-pole kernels: max |K - K_exact| = %.3f %% of K_ij(0)\n", 100 * worst);

  const test::Gaussian g{2.0e4, 1.5};
  std::vector<double> w;
  std::vector<Mat6> B;
  for (double x = 0.0; x <= 6.0 + 1e-9; x += 0.05) {
    w.push_back(x);
    Mat6 b = Mat6::Zero();
    b(2, 2) = g.B(x);
    B.push_back(b);
  }
  const RetardationKernel Kg = computeRetardationKernel(w, B);
  double gworst = 0;
  for (double t = 0; t <= 10.0; t += 0.05) gworst = std::max(gworst, std::abs(Kg.at(t)(2, 2) - g.K(t)));
  EXPECT_LT(gworst, 2e-3 * g.K(0));
  std::printf("Gaussian kernel: max |K - K_exact| = %.4f %% of K(0)\n", 100 * gworst / g.K(0));
}

TEST(RadiationKernel, TruncationFollowsTheDecay) {
  // K = exp(-a t): B = a / (a^2 + w^2); |K| falls below 1e-3 K(0) at t = ln(1000) / a.
  const double a = 0.5;
  std::vector<double> w;
  std::vector<Mat6> B;
  for (double x = 0; x <= 10.0 + 1e-9; x += 0.02) {
    w.push_back(x);
    Mat6 b = Mat6::Zero();
    b(0, 0) = a / (a * a + x * x);
    B.push_back(b);
  }
  KernelOptions o;
  o.time_step = 0.01;
  const RetardationKernel K = computeRetardationKernel(w, B, o);
  EXPECT_NEAR(K.duration(), std::log(1000.0) / a, 0.1);
  EXPECT_NEAR(K.at(5.0)(0, 0), std::exp(-a * 5.0), 2e-3);
  o.duration = 5.0;
  EXPECT_NEAR(computeRetardationKernel(w, B, o).duration(), 5.0, 0.01);

  // A table starting at 0.5 rad/s: the ramp below it does not cap the search at 2 pi / 0.5 s.
  // K = exp(-0.15 t) (B from 0.5 rad/s, the ramp below) still decays slower than 12.6 s.
  const double a2 = 0.15;
  std::vector<double> w2;
  std::vector<Mat6> B2;
  for (double x = 0.5; x <= 10.0 + 1e-9; x += 0.02) {
    w2.push_back(x);
    Mat6 b = Mat6::Zero();
    b(2, 2) = a2 / (a2 * a2 + x * x);
    B2.push_back(b);
  }
  EXPECT_GT(computeRetardationKernel(w2, B2).duration(), 20.0);
}

TEST(RadiationKernel, OgilvieAddedMassInfAndRebuiltCoefficients) {
  const test::TwoPoleMatrix m;
  const HydroDatabase db = m.database();
  const RetardationKernel K = computeRetardationKernel(db);
  const AddedMassInfEstimate est = estimateAddedMassInf(db.omega, db.added_mass, K);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      if (m.e[i][j].k0 == 0) {
        EXPECT_NEAR(est.value(i, j), m.A_inf(i, j), 1e-9 * std::abs(m.A_inf(0, 0)));
        continue;
      }
      // The memory part A(w) - A(inf) peaks at ~k0 / (a^2 + b^2); the estimate is within 1 % of it
      // and within 0.2 % of A(inf).
      const double memory_scale = std::abs(m.e[i][j].k0) / (m.e[i][j].a * m.e[i][j].a + m.e[i][j].b * m.e[i][j].b);
      EXPECT_NEAR(est.value(i, j), m.A_inf(i, j), 0.01 * memory_scale) << i << j;
      EXPECT_NEAR(est.value(i, j), m.A_inf(i, j), 2e-3 * std::abs(m.A_inf(i, j))) << i << j;
      std::printf("A_inf(%d,%d): estimate error %.3f %% of the memory part, %.4f %% of A_inf\n", i, j,
                  100 * std::abs(est.value(i, j) - m.A_inf(i, j)) / memory_scale,
                  100 * std::abs(est.value(i, j) - m.A_inf(i, j)) / std::abs(m.A_inf(i, j)));
    }
  // Rebuilt A(w), B(w) from K and A(inf), at table and off-table frequencies, within 1 % of the
  // entry's peak (B) and of its memory-part scale (A).
  double worst_a = 0, worst_b = 0;
  for (double w : {0.1, 0.5, 0.77, 1.0, 1.23, 2.0, 3.5, 6.0}) {
    const Mat6 Bk = dampingFromKernel(K, w), Ak = addedMassFromKernel(K, m.A_inf, w);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const auto& e = m.e[i][j];
        if (e.k0 == 0) continue;
        const double bpeak = std::abs(e.B(e.b)), ascale = std::abs(e.k0) / (e.a * e.a + e.b * e.b);
        EXPECT_NEAR(Bk(i, j), e.B(w), 0.01 * bpeak) << "B" << i << j << " at " << w;
        EXPECT_NEAR(Ak(i, j), m.A(w)(i, j), 0.01 * ascale) << "A" << i << j << " at " << w;
        worst_b = std::max(worst_b, std::abs(Bk(i, j) - e.B(w)) / bpeak);
        worst_a = std::max(worst_a, std::abs(Ak(i, j) - m.A(w)(i, j)) / ascale);
      }
  }
  std::printf("rebuilt from K: max B error %.3f %% of peak B, max A error %.3f %% of the memory part\n",
              100 * worst_b, 100 * worst_a);
}

// A narrow resonance (a gap's piston mode: half-width a = 0.02 rad/s at b = 1.93 rad/s, on a
// broad heave damping), the case of the two-body point absorber (docs/wec-point-absorber.md).
// Sampled 0.07 rad/s apart, the table misses the peak's shape and A(w) rebuilt from its kernel
// departs from the closed form by percents at 1.4 rad/s, half a rad/s from the peak (measured
// 2.9 %); sampled 0.005 apart across the peak, with a kernel long enough for its ringing
// (7 / a = 350 s), the rebuilt A is within 0.5 % outside the peak (0.11 % at 1.4 rad/s). The
// automatic truncation of the refined table stops at 2 pi / 0.07 = 90 s, before the ringing has
// died out, and says so (decayed = false); addedMassMismatch shows it (2.5 % at 1.4 rad/s).
TEST(RadiationKernel, NarrowResonanceNeedsAFineTableAndALongKernel) {
  const test::TwoPole broad{5.0e4, 0.6, 1.2}, narrow{1.2e4, 0.02, 1.93};
  Mat6 A_inf = Mat6::Identity() * 6.0e4;
  auto tables = [&](const std::vector<double>& omega, std::vector<Mat6>& A, std::vector<Mat6>& B) {
    A.clear();
    B.clear();
    for (double w : omega) {
      Mat6 a = A_inf, b = Mat6::Zero();
      a(2, 2) += broad.AminusAinf(w) + narrow.AminusAinf(w);
      b(2, 2) = broad.B(w) + narrow.B(w);
      A.push_back(a);
      B.push_back(b);
    }
  };
  // From w = 0: the two-pole B(0) is not zero, and the table's own value there is used.
  std::vector<double> coarse, fine;
  for (int i = 0; i <= 60; ++i) coarse.push_back(0.07 * i);
  for (double w : coarse)
    if (w < 1.8 || w > 2.1) fine.push_back(w);
  for (int i = 1; 1.8 + 0.005 * i < 2.1 - 1e-9; ++i) fine.push_back(1.8 + 0.005 * i);
  std::sort(fine.begin(), fine.end());
  std::vector<Mat6> A, B;
  auto at = [](const std::vector<double>& omega, double w) {
    return std::size_t(std::min_element(omega.begin(), omega.end(), [&](double x, double y) {
                         return std::abs(x - w) < std::abs(y - w);
                       }) - omega.begin());
  };
  // Coarse: the peak is missed.
  tables(coarse, A, B);
  const RetardationKernel kc = computeRetardationKernel(coarse, B);
  const std::vector<double> mc = addedMassMismatch(coarse, A, A_inf, kc);
  std::cout << "A rebuilt vs closed form at 1.4 rad/s: coarse table " << mc[at(coarse, 1.4)];
  EXPECT_GT(mc[at(coarse, 1.4)], 0.02);
  // Fine across the peak, kernel 400 s: within 0.5 % outside the peak.
  tables(fine, A, B);
  KernelOptions long_kernel;
  long_kernel.duration = 400.0;
  const RetardationKernel kf = computeRetardationKernel(fine, B, long_kernel);
  const std::vector<double> mf = addedMassMismatch(fine, A, A_inf, kf);
  std::cout << ", fine table " << mf[at(fine, 1.4)];
  for (std::size_t k = 0; k < fine.size(); ++k)
    if (fine[k] < 1.8 || fine[k] > 2.1) EXPECT_LT(mf[k], 0.005) << "w = " << fine[k];
  // Fine, automatic truncation: cut at 2 pi / 0.07 while ringing, and flagged.
  const RetardationKernel ka = computeRetardationKernel(fine, B);
  const double ma = addedMassMismatch(fine, A, A_inf, ka)[at(fine, 1.4)];
  std::cout << ", fine table with the automatic " << ka.duration() << " s kernel " << ma << "\n";
  EXPECT_FALSE(ka.decayed);
  EXPECT_GT(ma, 0.01);
  EXPECT_LT(ka.duration(), 2 * kPi / 0.07 + 1e-9);
}

TEST(RadiationKernel, RejectsBadTables) {
  std::vector<double> w = {0.5, 0.4};
  std::vector<Mat6> B(2, Mat6::Zero());
  EXPECT_THROW(computeRetardationKernel(w, B), Error);
  w = {0.5};
  B.resize(1);
  EXPECT_THROW(computeRetardationKernel(w, B), Error);
}
