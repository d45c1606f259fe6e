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

#include <memory>
#include <vector>

#include "bhydro/bem_near_field_drift.h"
#include "bhydro/difference_qtf.h"

namespace bhydro::bem {

// The QTF assembled frequency by frequency: add() takes one frequency's first-order solution
// (its panel velocities from gradient(), computed once and shared with the near-field drift) and
// keeps the quantities the near-field terms multiply; finish() sums all pairs at once as
// matrix products (docs/performance-bem.md, "QTF"). add() may run concurrently for distinct w
// (each writes only its own slot). The solver must outlive the builder.
class DifferenceQtfBuilder {
 public:
  DifferenceQtfBuilder(const BemSolver& solver, const std::vector<double>& omega, const std::vector<double>& headings);
  ~DifferenceQtfBuilder();
  DifferenceQtfBuilder(const DifferenceQtfBuilder&) = delete;
  DifferenceQtfBuilder& operator=(const DifferenceQtfBuilder&) = delete;
  const PanelGradient& gradient() const;
  // Frequency index w (r solved at omega[w] for all the headings), motions[h] the first-order
  // motions per unit amplitude at heading h (zero for a fixed body).
  void add(std::size_t w, const FrequencyResult& r, const PanelVelocities& v, const std::vector<CVec6>& motions);
  // The QTF once every frequency has been added.
  DifferenceQtf finish() const;

 private:
  struct FirstOrder;
  const BemSolver* solver_;
  std::unique_ptr<NearFieldDrift> near_field_;  // gradient stencils and waterplane area
  std::vector<WaterlineEdge> waterline_;
  std::vector<double> omega_, headings_;
  std::vector<std::vector<FirstOrder>> first_;  // [w][h]
  Eigen::MatrixXd weight_;                      // (9 N + 3 E) x 6, the rows of FirstOrder
  Vec3 flotation_ = Vec3::Zero();
  double layer_ = 0.0;
};

// The QTF at the solver's headings and the frequencies `omega` (rad/s, strictly increasing),
// about the solver's reference point. motions[h][w]: the first-order motions per unit amplitude
// at heading h and omega[w] (the database's RAOs); empty for a fixed body. The first-order force
// of the rotation term is F1 = (-w^2 M + C_ext - i w B_ext) xi from the solver's options (as
// NearFieldDrift::drift). Solves each frequency once, frequencies in parallel (one after the
// other with BemOptions::reference_path).
DifferenceQtf differenceQtf(const BemSolver& solver, const std::vector<double>& omega,
                            const std::vector<double>& headings, const std::vector<std::vector<CVec6>>& motions = {});

// The same on a closed hull (calm water at z = 0) with the solver set up as solveHydroDatabase
// does (immersed mesh, lid).
DifferenceQtf solveDifferenceQtf(const TriangleMesh& hull, const BemOptions& options,
                                 const std::vector<std::vector<CVec6>>& motions = {});

// solveHydroDatabase and the QTF of its frequencies and headings from the same first-order
// solutions (freely floating with the database's RAOs when options.mass is set, fixed
// otherwise): each frequency solved once, the QTF's extra cost the pair sums
// (the `bhydro bem --qtf` path).
HydroDatabase solveHydroDatabaseWithQtf(const TriangleMesh& hull, const BemOptions& options, DifferenceQtf& qtf);

}  // namespace bhydro::bem
