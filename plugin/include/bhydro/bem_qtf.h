// The difference-frequency QTF by the panel solver (docs/theory-bem.md, "Difference-frequency
// QTF"): Pinkster's near-field terms (Pinkster 1980, ch. 4; bem_near_field_drift.h) with the
// products of first-order quantities at w_i and conjugates at w_j. For two harmonic quantities
// a(t), b(t) of the bichromatic wave the difference-frequency part of a(t) b(t) is
//   sum_ij Re{ (a_i conj(b_j) + b_i conj(a_j)) / 4  exp(i (theta_i - theta_j)) },
// so each mean-drift term Re(a conj(b)) / 2 becomes T_ij = (a_i conj(b_j) + b_i conj(a_j)) / 4:
// Hermitian, and T_ii the near-field mean drift exactly.
//
// Approximation: the second-order potential's contribution (the incident second-order
// potential's Froude-Krylov force and its diffraction) is omitted, as in Pinkster's quadratic
// part and NEMOH v3's QTF module without its "potential" option. It vanishes as w_i - w_j -> 0
// (the diagonal is exact) and is small for slow drift (difference periods far above the wave
// periods); it matters for sum frequencies and shallow water (Pinkster 1980, ch. 4.4).
#pragma once

#include <vector>

#include "bhydro/bem_near_field_drift.h"
#include "bhydro/difference_qtf.h"

namespace bhydro::bem {

// The QTF at the solver's headings and the frequencies `omega` (rad/s, strictly increasing),
// about the solver's reference point. motions[h][w]: the first-order motions per unit amplitude
// at heading h and omega[w] (the database's RAOs); empty for a fixed body. The first-order force
// of the rotation term is F1 = (-w^2 M + C_ext - i w B_ext) xi from the solver's options (as
// NearFieldDrift::drift). Solves each frequency once.
DifferenceQtf differenceQtf(const BemSolver& solver, const std::vector<double>& omega,
                            const std::vector<double>& headings, const std::vector<std::vector<CVec6>>& motions = {});

// The same on a closed hull (calm water at z = 0) with the solver set up as solveHydroDatabase
// does (immersed mesh, lid): the `bhydro bem --qtf` path.
DifferenceQtf solveDifferenceQtf(const TriangleMesh& hull, const BemOptions& options,
                                 const std::vector<std::vector<CVec6>>& motions = {});

}  // namespace bhydro::bem
