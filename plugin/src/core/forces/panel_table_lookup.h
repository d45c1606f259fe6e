// Look-ups in a PanelVelocityTable shared by the time-domain models built on it
// (QuadraticVelocityModel, MovingBodyTermsModel): linear interpolation in frequency between the
// solved frequencies (clamped at the ends) and the nearest tabulated heading.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "bhydro/moving_body_terms_model.h"

namespace bhydro::detail {

template <class Table>
Table interpolateInOmega(const std::vector<double>& omega, const std::vector<Table>& table, double w) {
  if (omega.size() == 1 || w <= omega.front()) return table.front();
  if (w >= omega.back()) return table.back();
  const std::size_t i = std::size_t(std::upper_bound(omega.begin(), omega.end(), w) - omega.begin());
  const double f = (w - omega[i - 1]) / (omega[i] - omega[i - 1]);
  return (1.0 - f) * table[i - 1] + f * table[i];
}

// Index into headings of the one nearest relative_heading (rad), round the circle.
inline std::size_t nearestHeadingIndex(const std::vector<double>& headings, double relative_heading) {
  std::size_t best = 0;
  for (std::size_t h = 0; h < headings.size(); ++h)
    if (std::abs(std::remainder(relative_heading - headings[h], 2 * kPi)) <
        std::abs(std::remainder(relative_heading - headings[best], 2 * kPi)))
      best = h;
  return best;
}

// The diffraction velocities (N x 3) of one tabulated heading at omega.
inline Eigen::MatrixXcd diffractionVelocityAt(const PanelVelocityTable& t, std::size_t heading_index, double omega) {
  std::vector<Eigen::MatrixXcd> at_heading;
  for (std::size_t w = 0; w < t.omega.size(); ++w) at_heading.push_back(t.diffraction[w][heading_index]);
  return interpolateInOmega(t.omega, at_heading, omega);
}

}  // namespace bhydro::detail
