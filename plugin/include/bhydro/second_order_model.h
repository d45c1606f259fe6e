// Slow drift in irregular seas: the difference-frequency second-order wave force on a body,
// summed over every pair of incident-wave components (docs/theory.md, "Slow drift"):
//   F(t) = sum_i sum_j A_i A_j Re{ T_ij exp(i (theta_i - theta_j)) }
// (difference_qtf.h), surge, sway and yaw, in the body's yawed axes, the wave phases taken at the
// body's current horizontal position. Two sources of T_ij:
//   Newman (1974): T_ij = (D_i + D_j) / 2 from the mean drift D(w, beta) of a hydrodynamic
//     database (the arithmetic-mean form of OrcaFlex and WEC-Sim; it keeps the sign of D and makes
//     the double sum a product of two single sums, O(N) per step):
//       F = Re{ Z_D conj(Z) },  Z = sum_i A_i e^{i theta_i},  Z_D = sum_i D_i A_i e^{i theta_i};
//   a full difference-frequency QTF (difference_qtf.h: `bhydro bem --qtf`, WAMIT .12d, NEMOH),
//     O(N^2) per step.
// The mean drift is the diagonal (i = j). Heave, roll and pitch are not applied: their slow
// parts are resisted by hydrostatics and the nonlinear Froude-Krylov integration already carries
// the incident wave's own second-order pressure (docs/theory.md on combining with
// quadratic_velocity).
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "bhydro/difference_qtf.h"
#include "bhydro/force_model.h"
#include "bhydro/hydro_database.h"

namespace bhydro {

enum class DriftSource {
  kAuto,       // near field when the database has it, else far field
  kNearField,  // drift_near_field (pressure integration)
  kFarField,   // drift_far_field (momentum)
};

class SecondOrderModel : public ForceModel {
 public:
  // Newman's approximation from the database's mean drift (per unit amplitude squared, about its
  // reference point: move it to the CG first). A database with one heading is taken to describe an
  // axisymmetric body (the drift force is turned with the wave's relative heading). Throws
  // bhydro::Error naming the database when the drift asked for is absent.
  static SecondOrderModel newman(const HydroDatabase& database, const WaveField& waves,
                                 DriftSource source = DriftSource::kAuto);
  // The full QTF (moments about the CG: move it first). Needs a long-crested sea (every component
  // of one heading): the QTF holds unidirectional pairs only.
  static SecondOrderModel fromQtf(const DifferenceQtf& qtf, const WaveField& waves);

  std::string name() const override { return "second_order"; }
  Wrench compute(const ForceContext& context) override;
  // The force at time t (surge, sway, yaw moment; heave, roll, pitch zero) in the body's yawed
  // axes, with the wave phases at `phase_point` (world, z ignored) and body yaw `yaw`: what
  // compute() applies, for tests and frequency-domain checks without a Bullet scene. Not
  // thread-safe on one model (it caches the heading intervals): one model per body.
  Vec6 force(const WaveField& waves, double t, const Vec3& phase_point, double yaw) const;

  // Where the database's wave phases are referred to, in body axes from the CG (as
  // DiffractionModel::setPhaseOrigin).
  void setPhaseOrigin(const Vec3& body_axes) { phase_origin_ = body_axes; }
  // Fraction of the sea's wave energy (sum of A^2) outside the table's frequency range: those
  // components take no part in any pair.
  double uncoveredEnergyFraction() const { return uncovered_energy_; }

 private:
  SecondOrderModel() = default;
  // The three applied dofs: surge, sway, yaw.
  static constexpr int kDofs[3] = {0, 1, 5};
  bool use_qtf_ = false;
  std::vector<double> heading_;   // rad, the table's
  bool axisymmetric_ = false;     // one heading: the force is turned with the relative heading
  bool full_circle_ = false;
  std::vector<bool> covered_;     // [component]
  std::vector<double> kx_, ky_;   // [component] k cos(beta), k sin(beta), rad/m
  // Newman: the heading interval of each component's relative heading at the last call (a cache:
  // the yaw moves little between substeps, so the interval is usually the same).
  struct HeadingCache {
    std::size_t interval = 0;
    double relative = 0.0;  // rad, wrapped into the table's range
    bool valid = false;
  };
  mutable std::vector<HeadingCache> heading_cache_;
  mutable double cached_yaw_ = 0.0;
  double uncovered_energy_ = 0.0;
  Vec3 phase_origin_ = Vec3::Zero();
  // Newman: [component][heading] the three dofs of D at the component's frequency.
  std::vector<std::vector<Vec3>> drift_;
  // QTF: [heading][dof 0..2] the N x N matrix T(w_i, w_j) at the components' frequencies.
  std::vector<std::array<Eigen::MatrixXcd, 3>> qtf_;
  double qtf_heading_ = 0.0;      // rad, the sea's (long-crested) heading
};

// The frequency-domain prediction of the slow-drift force spectrum of a long-crested sea of
// one-sided spectrum S (m^2 s/rad), one-sided in mu (N^2 s/rad for forces):
//   S_F(mu) = 8 int S(w) S(w + mu) |T(w, w + mu)|^2 dw
// (docs/theory.md, "Slow drift": each pair i < j contributes the line 2 A_i A_j |T_ij| cos(...),
// of variance 2 A_i^2 A_j^2 |T_ij|^2 with A^2 = 2 S dw), by the midpoint rule with `steps` points
// over [omega_min, omega_max - mu]; qtf_modulus(w1, w2) = |T(w1, w2)|.
double slowDriftForceSpectrum(const SpectrumDef& spectrum, const std::function<double(double, double)>& qtf_modulus,
                              double mu, double omega_min, double omega_max, int steps = 4000);

}  // namespace bhydro
