// Validation case of slow drift in irregular seas (issue 12; docs/theory.md, "Slow drift in
// irregular seas"): the slow surge of a softly moored cylinder of the seed cylinder 1's geometry
// (R = T = 1 m, KG 0.485 m, surge spring 100 N/m) in a JONSWAP sea, the time-domain response to
// SecondOrderModel's Newman force against the frequency-domain prediction
// S_x(mu) = abs(H(mu))^2 S_F(mu), S_F(mu) = 8 int S(w) S(w + mu) abs(T(w, w + mu))^2 dw.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/bem_solver.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/second_order_model.h"
#include "bhydro/spectral_analysis.h"
#include "validation_case.h"

namespace bhydro::validation {
namespace {

// Mean square of a one-sided density over [lo, hi) on its own grid.
double bandVariance(const std::vector<double>& omega, const std::vector<double>& density, double lo, double hi) {
  double sum = 0.0;
  for (std::size_t k = 1; k < omega.size(); ++k)
    if (omega[k] >= lo && omega[k] < hi) sum += density[k] * (omega[k] - omega[k - 1]);
  return sum;
}

Figure slowDriftSurge(const Options& o) {
  Figure f;
  f.id = "slow_drift_moored_cylinder";
  f.title = "Slow-drift surge of a softly moored cylinder in an irregular sea (Newman)";
  // ---- the body and its panel solution (freely floating, with the spring: the drift at the
  // motions the body has) ----
  CylinderSpec spec;  // R = T = 1 m, 32 x 5 side and 5-ring keel panels
  const TriangleMesh hull = makeVerticalCylinder(spec);
  const Vec3 cg(0, 0, -1.0 + 0.485);
  const double spring = 100.0, gyration = 0.742;
  const Hydrostatics hs = computeHydrostatics(hull, cg);
  const double mass = kDefaultDensity * hs.volume;
  bem::BemOptions b;
  b.reference_point = cg;
  const double w_lo = 2.0, w_hi = 4.6;  // rad/s: kR 0.41 to 2.16, below the first irregular frequency
  const int nw = o.quick ? 10 : 20;
  for (int i = 0; i < nw; ++i) b.omega.push_back(w_lo + (w_hi - w_lo) * i / (nw - 1));
  b.heading = {0.0};
  b.mass.diagonal() << mass, mass, mass, mass * gyration * gyration, mass * gyration * gyration, 0.5 * mass;
  b.extra_stiffness(0, 0) = spring;
  b.source = "slow-drift cylinder";
  const HydroDatabase db = bem::solveHydroDatabase(hull, b);
  // ---- the mooring oscillator: (m + A11(0)) x'' + c x' + k x = F_sd(t; x), 10 % of critical ----
  const double m_total = mass + db.added_mass_zero(0, 0);
  const double damping = 0.2 * std::sqrt(spring * m_total);
  const double omega_n = std::sqrt(spring / m_total);
  // ---- the sea ----
  IrregularSeaDef sea;
  sea.spectrum.type = SpectrumType::kJonswap;
  sea.spectrum.hs = 0.15;
  sea.spectrum.tp = 2.0;
  sea.components = 200;
  sea.omega_min = w_lo;
  sea.omega_max = w_hi;
  sea.seed = 12;
  const WaveField waves({}, discretiseIrregularSea(sea, kInfiniteDepth));
  const SecondOrderModel model = SecondOrderModel::newman(db, waves);
  // ---- time domain: RK4 at dt = 0.5 s, the force's wave phases at the body's surge position ----
  const double dt = 0.5, duration = (o.quick ? 3.0 : 8.0) * 3600.0, transient = 600.0;
  auto force = [&](double t, double x) { return model.force(waves, t, Vec3(x, 0, 0), 0.0)[0]; };
  double x = 0.0, v = 0.0;
  std::vector<double> surge, drift_force;
  for (double t = 0.0; t < transient + duration; t += dt) {
    auto acc = [&](double tt, double xx, double vv) { return (force(tt, xx) - damping * vv - spring * xx) / m_total; };
    const double k1x = v, k1v = acc(t, x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = acc(t + 0.5 * dt, x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = acc(t + 0.5 * dt, x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = acc(t + dt, x + dt * k3x, v + dt * k3v);
    if (t >= transient) {
      surge.push_back(x);
      drift_force.push_back(force(t, x));
    }
    x += dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  std::vector<double> mu, s_x, mu_f, s_f;
  welchSpectrum(surge, dt, 4096, mu, s_x);
  welchSpectrum(drift_force, dt, 4096, mu_f, s_f);
  // ---- frequency domain ----
  const auto& D = db.drift_near_field[0];
  auto drift_at = [&](double w) {
    const auto& g = db.omega;
    if (w <= g.front()) return D.front()[0];
    if (w >= g.back()) return D.back()[0];
    const std::size_t i = std::size_t(std::upper_bound(g.begin(), g.end(), w) - g.begin());
    const double a = (w - g[i - 1]) / (g[i] - g[i - 1]);
    return (1 - a) * D[i - 1][0] + a * D[i][0];
  };
  auto newman = [&](double w1, double w2) { return std::abs(0.5 * (drift_at(w1) + drift_at(w2))); };
  Curve td_x{"time domain (Welch, " + std::to_string(int(duration / 3600)) + " h)", {}, {}, "-"};
  Curve fd_x{"frequency domain |H|^2 S_F", {}, {}, "--"};
  Curve td_f{"time domain (Welch)", {}, {}, "-"};
  Curve fd_f{"S_F = 8 int S S |T|^2 dw", {}, {}, "--"};
  std::vector<double> predicted_x(mu.size(), 0.0);
  for (std::size_t k = 1; k < mu.size() && mu[k] <= 0.6; ++k) {
    const double sf = slowDriftForceSpectrum(sea.spectrum, newman, mu[k], w_lo, w_hi, 800);
    const double re = spring - m_total * mu[k] * mu[k], im = damping * mu[k];
    predicted_x[k] = sf / (re * re + im * im);
    td_x.x.push_back(mu[k]);
    td_x.y.push_back(s_x[k]);
    fd_x.x.push_back(mu[k]);
    fd_x.y.push_back(predicted_x[k]);
    td_f.x.push_back(mu_f[k]);
    td_f.y.push_back(s_f[k]);
    fd_f.x.push_back(mu[k]);
    fd_f.y.push_back(sf);
  }
  // ---- checks ----
  const double lo = 0.6 * omega_n, hi = 1.4 * omega_n;
  const double var_td = bandVariance(mu, s_x, lo, hi), var_fd = bandVariance(mu, predicted_x, lo, hi);
  const double all_td = bandVariance(mu, s_x, 0.01, 0.6), all_fd = bandVariance(mu, predicted_x, 0.01, 0.6);
  double mean_x = 0.0, mean_drift = 0.0;
  for (double s : surge) mean_x += s / double(surge.size());
  for (const WaveComponent& c : waves.components()) mean_drift += c.amplitude * c.amplitude * drift_at(c.omega);
  const double resonant_error = std::abs(var_td / var_fd - 1.0);
  const double total_error = std::abs(all_td / all_fd - 1.0);
  const double offset_error = std::abs(mean_x * spring / mean_drift - 1.0);
  f.checks.push_back({"slow surge variance in 0.6-1.4 w_n, time vs frequency domain, relative", resonant_error, 0.15});
  f.checks.push_back({"slow surge variance in 0.01-0.6 rad/s, time vs frequency domain, relative", total_error, 0.15});
  f.checks.push_back({"mean offset vs sum A_i^2 D_i / k, relative", offset_error, 0.03});
  Panel px;
  px.title = "slow surge, JONSWAP Hs 0.15 m, Tp 2 s; k = 100 N/m, 10 % critical, w_n = " +
             std::to_string(omega_n).substr(0, 5) + " rad/s";
  px.xlabel = "mu (rad/s)";
  px.ylabel = "S_x (m^2 s/rad)";
  px.log_y = true;
  px.curves = {td_x, fd_x};
  Panel pf;
  pf.title = "slow-drift surge force (Newman, near-field drift of the floating cylinder)";
  pf.xlabel = "mu (rad/s)";
  pf.ylabel = "S_F (N^2 s/rad)";
  pf.log_y = true;
  pf.curves = {td_f, fd_f};
  f.panels = {px, pf};
  std::ostringstream c;
  c << "A cylinder of the seed cylinder 1's geometry (R = T = 1 m, " << hull.triangles.size()
    << " triangles) on a surge spring of 100 N/m (natural period " << 2 * kPi / omega_n
    << " s with A11(0)), damped at 10 % of critical, in a long-crested JONSWAP sea (Hs 0.15 m, Tp 2 s, 200 "
       "components over 2.0-4.6 rad/s). The slow-drift force is Newman's approximation from the near-field "
       "mean drift of the freely floating body (bhydro bem, "
    << nw << " frequencies) with the wave phases at the body's current surge position; the surge is "
       "the mooring oscillator integrated by RK4 (dt 0.5 s) under that force alone (the wave-frequency "
       "surge is linear and outside the band shown). Slow surge variance near the resonance: time domain "
    << var_td << " m^2 against " << var_fd << " (" << resonant_error * 100 << " %); over 0.01-0.6 rad/s "
    << all_td << " against " << all_fd << " (" << total_error * 100 << " %); mean offset " << mean_x
    << " m against " << mean_drift / spring << " m. The frequency domain is S_x = |H|^2 S_F with "
       "H = 1/(k - (m + A11(0)) mu^2 - i c mu) (docs/theory.md, \"Slow drift in irregular seas\"). Not yet "
       "in this figure: the same body in a full Bullet scene (Froude-Krylov, radiation, diffraction and "
       "second_order together), and the full QTF (bhydro bem --qtf) beside Newman.";
  f.commentary = c.str();
  return f;
}

const bool registered = registerCase(
    {"slow_drift_moored_cylinder", "slow-drift surge of a softly moored cylinder in an irregular sea", slowDriftSurge});

}  // namespace
}  // namespace bhydro::validation
