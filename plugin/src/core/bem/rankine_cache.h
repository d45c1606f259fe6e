// The frequency-independent part of the panel solver's influence matrices, kept between
// frequencies (internal header of the panel solver; docs/performance-bem.md).
//
// G = 1/r + 1/r1 (+ 1/r2 in finite depth) + wave part: the Rankine terms depend on the panels and
// the depth only, so their N^2 exact or quadrature integrals (a third to a half of one
// frequency's assembly) are computed once per solver and reused at every frequency; the wave
// part alone is evaluated per frequency. The sums are formed in the same order as before the
// cache (Rankine first, wave part added), so the matrices are unchanged to the last bit.
#pragma once

#include <Eigen/Dense>
#include <mutex>
#include <vector>

namespace bhydro::bem::detail {

struct RankineCache {
  std::once_flag built;
  // Full problem (no symmetry): S(i, j) = int_{S_j} (1/r + 1/r1) dS at centroid i,
  // M(i, j) = 2 pi delta_ij - int_{S_j} d(1/r + 1/r1)/dn_xi dS (sign convention of solver.cpp).
  Eigen::MatrixXd S, M;
  // With the planar symmetries: one block per reflection g of the group, over the reduced panels,
  // Sg[g](r, s) = Rankine part of int_{S_s} G(g x_r, xi) dS, Mg[g](r, s) = minus that of dG/dn
  // (no 2 pi diagonal: it is added to the class matrices).
  std::vector<Eigen::MatrixXd> Sg, Mg;
};

}  // namespace bhydro::bem::detail
