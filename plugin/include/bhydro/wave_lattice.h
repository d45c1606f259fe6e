// The incident wave sampled once per body and substep on a small local lattice, and the hull's
// points interpolated from it: the approximate wave path of the wetted-surface integration
// (WettedSurfaceOptions::wave_sampling = kLattice, issue 13 target 2), with an error bound.
//
// Two lattices, both with uniform spacing h and tensor-product cubic (4-point Lagrange)
// interpolation:
//  - the elevation eta(x, y) on nx x ny nodes over the points' horizontal bounding box;
//  - the wave part of the pressure, D = -rho dPhi/dt - 1/2 rho |grad Phi|^2 (seed paper eq. 3
//    without -rho g z, which is evaluated exactly), on nx x ny x nz nodes in (x, y, z'), z' the
//    Wheeler-stretched depth (z' = z - eta, or h (z - eta) / (h + eta) in depth h), from z' = 0
//    down to the deepest wet point. In z' every component's profile is smooth and bounded
//    (f = exp(k z') or cosh k(z'+h) / cosh kh, f <= 1), so one stencil serves all components.
//
// Error bound (docs/theory.md, "Lattice wave sampling"): the 4-point Lagrange remainder
// |f - I f| <= max|s (s-1) (s-2) (s-3)| h^4 / 4! max|f''''| with max |s(s-1)(s-2)(s-3)| = 1 on
// the stencil (Davis, Interpolation and Approximation, 1963, thm. 3.1.1), and for the tensor
// product |f - Ix Iy Iz f| <= Ex + L Ey + L^2 Ez with L = 1.631 the stencil's Lebesgue constant.
// With |d^4/dx^4| of a component bounded by k^4 times its amplitude:
//   eps_eta = (1 + L) h^4 / 24 * sum_j A_j k_j^4,
//   eps_D   = (1 + L + L^2) h^4 / 24 * (sum_j A_j k_j^4 + Q4 / (2 g)) + J sum_j A_j k_j * eps_eta,
// in metres of elevation and of pressure head (p / rho g); Q4 = sum over u, v, w of
// sum_m C(4, m) M_m M_{4-m}, M_m = sum_j |a_j| k_j^m (Leibniz on the quadratic pressure), and
// J = d / (d - sum A) (at most 2) the stretched depth's sensitivity to eta in depth d (1 in deep
// water). The force error is at most rho g eps_D S_wet (plus the waterline's shift by eps_eta).
// These bounds add every component at its extreme; the automatic spacing (WaveLatticeDef) is set
// from the shortest wavelength instead, and its force error checked against the exact path.
#pragma once

#include <cstddef>
#include <vector>

#include "bhydro/waves.h"

namespace bhydro {

struct WaveLatticeDef {
  // Node spacing, m, the same along x, y and z'. 0: the shortest component's wavelength
  // 2 pi / max k_j over nodes_per_wavelength.
  double spacing = 0.0;
  // At 10 nodes per shortest wavelength the force and moment on the fleet demo's crate, barrel and
  // Wigley hull in its 100-component sea stay within 1e-3 of the exact path's (moments within
  // 1e-3 |F| r_max), deep and in 15 m (tests/wave_lattice_test.cpp; docs/performance.md has the
  // measured errors at other spacings). Cubic interpolation: the error falls as spacing^4.
  double nodes_per_wavelength = 10.0;
};

// The worst-case bounds of the header's comment (every component at its extreme in phase: far
// above the errors met in a random-phase sea, ~100x at the fleet's sea) for `waves` at full
// amplitude (ramp 1), m.
struct WaveLatticeBound {
  double elevation = 0.0;      // eps_eta, m
  double pressure_head = 0.0;  // eps_D, m of p / (rho g)
};
WaveLatticeBound waveLatticeBound(const WaveField& waves, double spacing);
// The spacing `def` gives in `waves`, m (def.spacing, or the automatic one). A calm field gives 1 m.
double waveLatticeSpacing(const WaveField& waves, const WaveLatticeDef& def);

// One body's lattices. Not thread-safe: one per body per thread (it belongs to the body's
// WettedSurfaceIntegrator); the per-component constants are cached per thread.
class WaveLattice {
 public:
  // Whether the lattice can stand in for `waves`: Wheeler stretching (the linear extrapolation
  // above z = 0 is not smooth across it) and not calm.
  static bool supports(const WaveField& waves);

  // Samples the field at time t on the lattices around the n points (x, y, z), world axes, and
  // interpolates their elevations and pressures (the terms asked for; 0 above the surface), as
  // WaveField::sample() does exactly. Later elevations() and sample() calls interpolate from the
  // same lattices: their points must lie inside the points' bounding box (a hull's crossings do).
  void build(const WaveField& waves, double t, const WaveLatticeDef& def, const double* x, const double* y,
             const double* z, std::size_t n, const PressureTerms& terms, double* eta_out, double* pressure_out);
  void elevations(const double* x, const double* y, std::size_t n, double* eta_out) const;
  void sample(const double* x, const double* y, const double* z, std::size_t n, const PressureTerms& terms,
              double* eta_out, double* pressure_out) const;

  double spacing() const { return h_; }              // m
  int nodes() const { return nx_ * ny_ * (1 + nz_); } // elevation + pressure nodes of the last build

 private:
  double h_ = 0.0;
  double x0_ = 0.0, y0_ = 0.0;  // first node, m
  int nx_ = 0, ny_ = 0, nz_ = 0;
  bool deep_ = true;
  double depth_ = 0.0;          // m, when !deep_
  double rho_g_ = 0.0;          // Pa/m
  std::vector<double> eta_;     // nx * ny, x fastest
  std::vector<double> wave_pressure_;  // D, node major: index ((b nx + a) nz + m), z' = -m h at level m
  double stretchedDepth(double z, double eta) const;
  // The pressures at points whose elevations are eta_at (0 above the surface).
  void pressures(const double* x, const double* y, const double* z, std::size_t n, const PressureTerms& terms,
                 const double* eta_at, double* pressure_out) const;
};

}  // namespace bhydro
