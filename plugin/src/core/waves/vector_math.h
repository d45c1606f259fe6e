// exp, sin and cos written as straight-line polynomial code that the compiler vectorises inside
// the wave kernels' `#pragma omp simd` loops (no calls into the vector maths library, no
// -ffast-math needed): the kernels evaluate them for every wave component at every hull point,
// and a call-free body lets one AVX-512 loop do 8 components at a time with a single argument
// reduction shared by sine and cosine. Accuracy, checked against std::exp, std::sin and std::cos
// in tests/waves_test.cpp: a few units in the last place.
#pragma once

#include <cstdint>

namespace bhydro::detail {

// The argument range of sinCos(): beyond it the Cody-Waite reduction below loses digits, and the
// kernels fall back to std::sin and std::cos.
constexpr double kMaxFastPhase = 1.0e6;

// The integer nearest to x, |x| < 2^62 (a conversion that vectorises, where floor() does not
// without -fno-trapping-math).
inline std::int64_t nearestInteger(double x) { return static_cast<std::int64_t>(x + (x < 0.0 ? -0.5 : 0.5)); }

inline double bitsToDouble(std::int64_t bits) { return __builtin_bit_cast(double, bits); }

// e^x for x <= 0 (0 below about -709, where e^x would be subnormal). Cody & Waite (1980),
// "Software Manual for the Elementary Functions", ch. 6: x = n ln 2 + r with ln 2 split in a
// 32-bit head and its tail so that n ln2_hi is exact, |r| <= ln 2 / 2; e^r by its Taylor series
// to degree 12 (truncation r^13 / 13! < 2e-16 relative); 2^n placed in the exponent bits, an
// exponent below the normal range giving 0. The clamp is on the integer exponent: a clamp or a
// select on the double argument keeps GCC from vectorising the loop without -ffast-math.
inline double expNonPositive(double x) {
  constexpr double kLog2e = 1.4426950408889634, kLn2Hi = 0.6931471803691238, kLn2Lo = 1.9082149292705877e-10;
  const std::int64_t ni = nearestInteger(x * kLog2e);
  const double n = static_cast<double>(ni);
  const double r = (x - n * kLn2Hi) - n * kLn2Lo;
  double p = 1.0 / 479001600.0;  // 1/12!
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const std::int64_t biased = ni + 1023 > 0 ? ni + 1023 : 0;
  return p * bitsToDouble(static_cast<std::int64_t>(static_cast<std::uint64_t>(biased) << 52));
}

// Cody-Waite reduction shared by the versions below: x = q pi/2 + r, |r| <= pi/4, pi/2 split in
// two 30-bit heads and a tail (Cody & Waite 1980, ch. 8), exact products q P1, q P2 for
// |q| < 2^23. Returns q.
inline std::int64_t reduceQuarterPi(double x, double& r) {
  constexpr double k2OverPi = 0.6366197723675814;
  constexpr double kP1 = 1.570796325802803, kP2 = 9.920935791635221e-10, kP3 = 5.170182981794105e-19;
  const std::int64_t qi = nearestInteger(x * k2OverPi);
  const double q = static_cast<double>(qi);
  r = ((x - q * kP1) - q * kP2) - q * kP3;
  return qi;
}

// sin r and cos r on |r| <= pi/4 by the minimax polynomials of fdlibm's __kernel_sin and
// __kernel_cos (Sun Microsystems 1993, as in FreeBSD's and musl's libm: k_sin.c, k_cos.c), degree
// 13 and 14, polynomial error below 2^-58 (checked to 4e-18 in 40-digit arithmetic): two and
// three multiply-adds fewer than the Taylor series of sinCosTaylor for the same accuracy.
inline double sinKernel(double r, double r2) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double p = S2 + r2 * (S3 + r2 * (S4 + r2 * (S5 + r2 * S6)));
  return r + r * r2 * (S1 + r2 * p);
}
inline double cosKernel(double r2) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double p = C1 + r2 * (C2 + r2 * (C3 + r2 * (C4 + r2 * (C5 + r2 * C6))));
  return 1.0 - 0.5 * r2 + r2 * r2 * p;
}

// sin x and cos x from sin r, cos r and the quadrant q mod 4 of the reduction:
// q = 0: (sin r, cos r); 1: (cos r, -sin r); 2: (-sin r, -cos r); 3: (-cos r, sin r).
inline void applyQuadrant(std::int64_t quadrant, double sin_r, double cos_r, double& s, double& c) {
  const bool swap = (quadrant & 1) != 0;
  const double sv = swap ? cos_r : sin_r, cv = swap ? sin_r : cos_r;
  s = (quadrant == 2 || quadrant == 3) ? -sv : sv;
  c = (quadrant == 1 || quadrant == 2) ? -cv : cv;
}

// sin x and cos x for |x| <= kMaxFastPhase: one reduction, both minimax kernels.
inline void sinCos(double x, double& s, double& c) {
  double r;
  const std::int64_t quadrant = reduceQuarterPi(x, r) & 3;
  const double r2 = r * r;
  applyQuadrant(quadrant, sinKernel(r, r2), cosKernel(r2), s, c);
}

// The version of issue 2, kept for the kernels' reference path (WaveKernelPath::kReference):
// the same reduction, sin r and cos r by their Taylor series to degrees 17 and 18 (truncation
// below 1e-17).
inline void sinCosTaylor(double x, double& s, double& c) {
  double r;
  const std::int64_t quadrant = reduceQuarterPi(x, r) & 3;
  const double r2 = r * r;
  double ps = 1.0 / 355687428096000.0;  // 1/17!
  ps = ps * r2 - 1.0 / 1307674368000.0;
  ps = ps * r2 + 1.0 / 6227020800.0;
  ps = ps * r2 - 1.0 / 39916800.0;
  ps = ps * r2 + 1.0 / 362880.0;
  ps = ps * r2 - 1.0 / 5040.0;
  ps = ps * r2 + 1.0 / 120.0;
  ps = ps * r2 - 1.0 / 6.0;
  const double sin_r = r + r * r2 * ps;
  double pc = 1.0 / 6402373705728000.0;  // 1/18!
  pc = pc * r2 - 1.0 / 20922789888000.0;
  pc = pc * r2 + 1.0 / 87178291200.0;
  pc = pc * r2 - 1.0 / 479001600.0;
  pc = pc * r2 + 1.0 / 3628800.0;
  pc = pc * r2 - 1.0 / 40320.0;
  pc = pc * r2 + 1.0 / 720.0;
  pc = pc * r2 - 1.0 / 24.0;
  pc = pc * r2 + 0.5;
  applyQuadrant(quadrant, sin_r, 1.0 - r2 * pc, s, c);
}

}  // namespace bhydro::detail
