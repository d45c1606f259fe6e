// Orifice and weir laws (bhydro/flooding_flows.h).
#include "bhydro/flooding_flows.h"

#include <algorithm>
#include <cmath>

namespace bhydro {

double orificeFlow(double discharge_coefficient, double area, double pressure_difference, double density) {
  const double speed = std::sqrt(2.0 * std::abs(pressure_difference) / density);
  return std::copysign(discharge_coefficient * area * speed, pressure_difference);
}

double weirFlowPerLength(double discharge_coefficient, double head_to, double head_from, double gravity) {
  const double h_to = std::max(head_to, 0.0), h_from = std::max(head_from, 0.0);
  return discharge_coefficient * (2.0 / 3.0) * std::sqrt(2.0 * gravity) *
         (h_to * std::sqrt(h_to) - h_from * std::sqrt(h_from));
}

}  // namespace bhydro
