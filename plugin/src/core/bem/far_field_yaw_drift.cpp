// Far-field mean yaw drift moment from the Kochin function and its angular derivative (Newman
// 1967, J. Ship Res. 11; docs/theory-bem.md, sec. 6.1).
#include <cmath>

#include "bhydro/bem_middle_field_drift.h"
#include "bhydro/error.h"

namespace bhydro::bem {

std::vector<double> farFieldYawDrift(const BemSolver& solver, const FrequencyResult& r, const std::vector<CVec6>& xi) {
  const std::size_t nh = r.headings.size();
  if (xi.size() != nh) throw Error("bem: far-field yaw drift: one motion vector per heading is needed");
  const BemOptions& o = solver.options();
  const double w = r.omega, k = r.wavenumber, rho = o.density, g = o.gravity, K = w * w / g;
  // K_f of BemSolver::kochin (docs/theory-bem.md, sec. 10.6): K in deep water.
  double k_f = K;
  if (std::isfinite(o.depth)) {
    const double e = std::exp(-2.0 * k * o.depth);
    k_f = k * (1.0 + e) * (1.0 + e) / (1.0 - e * e + 4.0 * k * o.depth * e);
  }
  // Trapezoid rule on 360 directions (spectrally accurate for the periodic integrand); H' by
  // central differences of step 1e-4 rad (H is entire in theta: error ~1e-8 H''').
  const int m = 360;
  const double dt = 1e-4;
  const std::vector<Eigen::Vector2d> force = solver.farFieldDrift(r, xi);
  std::vector<double> out(nh, 0.0);
  for (std::size_t h = 0; h < nh; ++h) {
    std::vector<double> theta;
    for (int t = 0; t < m; ++t) {
      const double th = 2.0 * kPi * t / m;
      theta.insert(theta.end(), {th, th - dt, th + dt});
    }
    const double b = r.headings[h];
    theta.insert(theta.end(), {b - dt, b + dt});
    const std::vector<Complex> H = solver.kochin(r, h, xi[h], theta);
    double integral = 0.0;
    for (int t = 0; t < m; ++t) {
      const Complex dH = (H[3 * t + 2] - H[3 * t + 1]) / (2.0 * dt);
      integral += (dH * std::conj(H[3 * t])).imag();
    }
    integral *= 2.0 * kPi / m;
    const Complex dH_beta = (H[3 * m + 1] - H[3 * m]) / (2.0 * dt);
    // About the mesh origin (the Kochin function's phase origin), docs/theory-bem.md, eq. (6.4).
    const double mz_origin = -rho * k_f / (8.0 * kPi) * integral - 0.5 * rho * g / w * dH_beta.imag();
    // About the reference point: M_G = M_O - (x_G F_y - y_G F_x).
    const Vec3& G = o.reference_point;
    out[h] = mz_origin - (G.x() * force[h].y() - G.y() * force[h].x());
  }
  return out;
}

}  // namespace bhydro::bem
