// The difference-frequency quadratic transfer function (QTF) of one body: the slowly varying
// second-order wave force of a pair of incident-wave components (docs/theory.md, "Slow drift").
//
// For a long-crested sea eta = sum_i A_i cos(theta_i), theta_i = k_i x cos b + k_i y sin b
// - w_i t + phase_i, the difference-frequency force is (Pinkster 1980, eq. 4.3; Newman 1974;
// WAMIT manual, ch. 9, in our exp(-i w t) convention)
//   F(t) = sum_i sum_j A_i A_j Re{ T(w_i, w_j) exp(i (theta_i - theta_j)) },
// with T(w_j, w_i) = conj(T(w_i, w_j)) so that F is real, and T(w, w) the mean drift force per
// unit amplitude squared (the database's drift_near_field / drift_far_field).
#pragma once

#include <string>
#include <vector>

#include "bhydro/hydro_database.h"

namespace bhydro {

struct DifferenceQtf {
  std::string source;                  // file or solver description, for messages
  double density = kDefaultDensity;    // kg/m^3, the one the values were dimensionalised with
  double gravity = kDefaultGravity;    // m/s^2
  Vec3 reference_point = Vec3::Zero(); // m, mesh coordinates: where the moments are about
  std::vector<double> omega;           // rad/s, strictly increasing
  std::vector<double> heading;         // rad, strictly increasing (both waves of a pair travel this way)
  // [heading][i][j]: T(omega_i, omega_j) per unit amplitudes, N/m^2 (forces), N m/m^2 (moments),
  // body axes at rest, time factor exp(-i w t).
  std::vector<std::vector<std::vector<CVec6>>> values;

  std::size_t frequencyCount() const { return omega.size(); }
  std::size_t headingCount() const { return heading.size(); }
  // Throws bhydro::Error naming `source` and the field (sizes, order, non-finite values), and
  // naming the heading and frequencies where T(w_j, w_i) differs from conj(T(w_i, w_j)) by more
  // than `hermitian_tolerance` of the table's largest magnitude.
  void validate(double hermitian_tolerance = 1e-6) const;
  // Moments re-expressed about `new_point` (mesh coordinates): M_new = M_old + (old - new) x F.
  void moveReferencePoint(const Vec3& new_point);
};

// A QTF of [heading][omega][omega] zeros with the given grid (a helper for builders and readers).
DifferenceQtf emptyDifferenceQtf(const std::vector<double>& omega, const std::vector<double>& heading);

}  // namespace bhydro
