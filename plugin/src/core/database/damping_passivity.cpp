// Passivity of a database's radiation damping B(w) (bhydro/hydro_database.h).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/hydro_database.h"

namespace bhydro {
namespace {

const char* const kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
constexpr double kRelativeTolerance = 1e-3;
constexpr std::size_t kFrequenciesNamed = 6;

std::string frequencyList(const std::vector<double>& omega, const std::vector<std::size_t>& at) {
  std::ostringstream s;
  for (std::size_t i = 0; i < std::min(at.size(), kFrequenciesNamed); ++i) s << (i ? ", " : "") << omega[at[i]];
  if (at.size() > kFrequenciesNamed) s << " and " << at.size() - kFrequenciesNamed << " more";
  return s.str();
}

}  // namespace

std::vector<std::string> checkDampingPassivity(const HydroDatabase& db) {
  std::vector<std::string> warnings;
  const std::size_t n = std::min(db.omega.size(), db.damping.size());
  // Each coefficient's scale: its largest magnitude over the frequencies.
  Vec6 scale = Vec6::Zero();
  for (std::size_t w = 0; w < n; ++w) scale = scale.cwiseMax(db.damping[w].diagonal().cwiseAbs());
  for (int i = 0; i < 6; ++i) {
    std::vector<std::size_t> negative;
    for (std::size_t w = 0; w < n; ++w)
      if (db.damping[w](i, i) < -kRelativeTolerance * scale[i]) negative.push_back(w);
    if (negative.empty()) continue;
    // The kernel at t = 0, K_ii(0) = (2/pi) int B_ii dw (Cummins 1962; trapezoidal rule over
    // the table): negative, the memory term feeds energy into the motion overall (an error);
    // positive, the negative values are local (a panel solver's noise near an irregular
    // frequency, say), a warning.
    double kernel0 = 0.0;
    for (std::size_t w = 1; w < n; ++w)
      kernel0 += (2.0 / kPi) * 0.5 * (db.damping[w](i, i) + db.damping[w - 1](i, i)) * (db.omega[w] - db.omega[w - 1]);
    std::ostringstream s;
    s << "database '" << db.source << "': the " << kDofNames[i] << " radiation damping B" << i + 1 << i + 1
      << " is negative (" << db.damping[negative[0]](i, i) << " at omega = " << db.omega[negative[0]]
      << " rad/s) at omega = " << frequencyList(db.omega, negative) << " rad/s";
    if (n < 2 || kernel0 < 0.0) {
      s << ", and so is its kernel K" << i + 1 << i + 1 << "(0) = (2/pi) int B dw = " << kernel0
        << ": a body radiating waves cannot gain energy from them";
      throw Error(s.str());
    }
    warnings.push_back(s.str() + " (its kernel K(0) is positive, so the radiation stays passive overall)");
  }
  std::vector<std::size_t> indefinite;
  double worst = 0.0;
  for (std::size_t w = 0; w < n; ++w) {
    Vec6 d;
    for (int i = 0; i < 6; ++i) d[i] = scale[i] > 0.0 ? 1.0 / std::sqrt(scale[i]) : 0.0;
    const Mat6 B = d.asDiagonal() * (0.5 * (db.damping[w] + db.damping[w].transpose())) * d.asDiagonal();
    const double lowest = Eigen::SelfAdjointEigenSolver<Mat6>(B, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
    if (lowest < -kRelativeTolerance) {
      indefinite.push_back(w);
      worst = std::min(worst, lowest);
    }
  }
  if (!indefinite.empty()) {
    std::ostringstream s;
    s << "database '" << db.source << "': the radiation damping matrix is not positive semi-definite (scaled eigenvalue "
      << worst << ") at omega = " << frequencyList(db.omega, indefinite)
      << " rad/s: its radiation kernel is not passive and may feed energy into the motion";
    warnings.push_back(s.str());
  }
  return warnings;
}

}  // namespace bhydro
