// Slow drift in irregular seas (bhydro/second_order_model.h; docs/theory.md, "Slow drift").
#include "bhydro/second_order_model.h"

#include <algorithm>
#include <cmath>

#include "bhydro/diffraction_model.h"
#include "bhydro/error.h"

namespace bhydro {

namespace {

// Where w falls in a strictly increasing grid: the interval's lower index and the fraction in it
// (clamped to the ends; callers check coverage).
struct Bracket {
  std::size_t i = 0;
  double f = 0.0;
};

Bracket frequencyBracket(const std::vector<double>& grid, double w) {
  if (grid.size() == 1 || w <= grid.front()) return {0, 0.0};
  if (w >= grid.back()) return {grid.size() - 2, 1.0};
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), w) - grid.begin()) - 1;
  return {i, (w - grid[i]) / (grid[i + 1] - grid[i])};
}

// Linear interpolation weights over a heading table at beta (rad): wrapping round the circle
// when the table spans 360 degrees, else clamped to its ends (as DiffractionModel does).
Bracket headingBracket(const std::vector<double>& headings, double beta, bool full_circle) {
  const std::size_t n = headings.size();
  if (n == 1) return {0, 0.0};
  double b = beta;
  if (full_circle) {
    b = headings.front() + std::fmod(std::fmod(beta - headings.front(), 2 * kPi) + 2 * kPi, 2 * kPi);
  } else {
    const double mid = 0.5 * (headings.front() + headings.back());
    while (b - mid > kPi) b -= 2 * kPi;
    while (b - mid < -kPi) b += 2 * kPi;
  }
  return frequencyBracket(headings, b);
}

bool insideRange(const std::vector<double>& grid, double w) {
  return w >= grid.front() * (1 - 1e-12) && w <= grid.back() * (1 + 1e-12);
}


// Surge and sway of a heading-frame force turned by `angle` about z (yaw unchanged).
Vec3 turned(const Vec3& f, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec3(c * f.x() - s * f.y(), s * f.x() + c * f.y(), f.z());
}

Vec6 fromSurgeSwayYaw(const Vec3& f) {
  Vec6 out = Vec6::Zero();
  out[0] = f.x();
  out[1] = f.y();
  out[5] = f.z();
  return out;
}

}  // namespace

SecondOrderModel SecondOrderModel::newman(const HydroDatabase& db, const WaveField& waves, DriftSource source) {
  db.validate();
  const std::vector<std::vector<Vec6>>* table = nullptr;
  if (source != DriftSource::kFarField && !db.drift_near_field.empty()) table = &db.drift_near_field;
  if (source != DriftSource::kNearField && !table && !db.drift_far_field.empty()) table = &db.drift_far_field;
  if (!table || db.omega.empty() || db.heading.empty()) {
    const char* field = source == DriftSource::kNearField ? "drift_near_field"
                        : source == DriftSource::kFarField ? "drift_far_field"
                                                           : "drift_near_field or drift_far_field";
    throw Error("database '" + db.source + "' has no mean drift (" + field +
                "): second_order \"newman\" needs it (bhydro bem writes both)");
  }
  SecondOrderModel m;
  m.heading_ = db.heading;
  m.axisymmetric_ = db.heading.size() == 1;
  m.full_circle_ = db.heading.size() > 1 && db.heading.back() - db.heading.front() >= 2.0 * kPi - 1e-9;
  double total = 0.0, outside = 0.0;
  for (const WaveComponent& c : waves.components()) {
    const bool inside = insideRange(db.omega, c.omega);
    m.covered_.push_back(inside);
    m.kx_.push_back(c.wavenumber * std::cos(c.heading));
    m.ky_.push_back(c.wavenumber * std::sin(c.heading));
    const Bracket b = frequencyBracket(db.omega, c.omega);
    std::vector<Vec3> at_heading;
    for (std::size_t h = 0; h < db.heading.size(); ++h) {
      const auto& row = (*table)[h];
      const Vec6 d = db.omega.size() == 1 ? row[0] : Vec6((1.0 - b.f) * row[b.i] + b.f * row[b.i + 1]);
      at_heading.emplace_back(d[0], d[1], d[5]);
    }
    m.drift_.push_back(std::move(at_heading));
    total += c.amplitude * c.amplitude;
    if (!inside) outside += c.amplitude * c.amplitude;
  }
  m.uncovered_energy_ = total > 0 ? outside / total : 0.0;
  m.heading_cache_.assign(m.covered_.size(), HeadingCache{});
  return m;
}

SecondOrderModel SecondOrderModel::fromQtf(const DifferenceQtf& qtf, const WaveField& waves) {
  qtf.validate();
  const auto& comps = waves.components();
  SecondOrderModel m;
  m.use_qtf_ = true;
  m.heading_ = qtf.heading;
  m.axisymmetric_ = qtf.heading.size() == 1;
  m.full_circle_ = qtf.heading.size() > 1 && qtf.heading.back() - qtf.heading.front() >= 2.0 * kPi - 1e-9;
  if (!comps.empty()) m.qtf_heading_ = comps.front().heading;
  for (const WaveComponent& c : comps) {
    const double d = std::remainder(c.heading - m.qtf_heading_, 2 * kPi);
    if (std::abs(d) > 1e-9)
      throw Error("second_order \"qtf\" ('" + qtf.source +
                  "'): the QTF holds unidirectional pairs only; the sea must be long-crested (spreading 0), "
                  "but a component travels at " + std::to_string(c.heading * 180 / kPi) + " deg and another at " +
                  std::to_string(m.qtf_heading_ * 180 / kPi) + " deg");
  }
  const std::size_t n = comps.size();
  double total = 0.0, outside = 0.0;
  std::vector<Bracket> at(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool inside = insideRange(qtf.omega, comps[i].omega);
    m.covered_.push_back(inside);
    m.kx_.push_back(comps[i].wavenumber * std::cos(comps[i].heading));
    m.ky_.push_back(comps[i].wavenumber * std::sin(comps[i].heading));
    at[i] = frequencyBracket(qtf.omega, comps[i].omega);
    total += comps[i].amplitude * comps[i].amplitude;
    if (!inside) outside += comps[i].amplitude * comps[i].amplitude;
  }
  m.uncovered_energy_ = total > 0 ? outside / total : 0.0;
  const bool single = qtf.omega.size() == 1;
  for (std::size_t h = 0; h < qtf.heading.size(); ++h) {
    std::array<Eigen::MatrixXcd, 3> per_dof;
    for (int d = 0; d < 3; ++d) per_dof[std::size_t(d)] = Eigen::MatrixXcd::Zero(Eigen::Index(n), Eigen::Index(n));
    const auto& T = qtf.values[h];
    for (std::size_t i = 0; i < n; ++i) {
      if (!m.covered_[i]) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (!m.covered_[j]) continue;
        // Bilinear in (w_i, w_j): the interpolant of a Hermitian table is Hermitian.
        CVec6 v = T[0][0];
        if (!single) {
          const Bracket a = at[i], b = at[j];
          v = (1 - a.f) * ((1 - b.f) * T[a.i][b.i] + b.f * T[a.i][b.i + 1]) +
              a.f * ((1 - b.f) * T[a.i + 1][b.i] + b.f * T[a.i + 1][b.i + 1]);
        }
        for (int d = 0; d < 3; ++d) per_dof[std::size_t(d)](Eigen::Index(i), Eigen::Index(j)) = v[kDofs[d]];
      }
    }
    m.qtf_.push_back(std::move(per_dof));
  }
  return m;
}

Vec6 SecondOrderModel::force(const WaveField& waves, double t, const Vec3& x, double yaw) const {
  const auto& comps = waves.components();
  if (comps.size() != covered_.size())
    throw Error("second_order model: the wave field changed after the model was built");
  const double ramp = waves.ramp(t);
  // The incident-wave phase theta_i = k_i (x cos b_i + y sin b_i) + phase_i - w_i t.
  auto wavePhase = [&](const WaveComponent& c, std::size_t i) {
    return kx_[i] * x.x() + ky_[i] * x.y() + c.phase - c.omega * t;
  };
  if (!use_qtf_) {
    // Newman (1974) in its arithmetic-mean form T_ij = (D_i + D_j) / 2: the double sum
    // sum_ij A_i A_j (D_i + D_j)/2 cos(theta_i - theta_j) = Re{ Z_D conj(Z) } exactly.
    Complex Z = 0.0;
    Eigen::Vector3cd ZD = Eigen::Vector3cd::Zero();
    for (std::size_t i = 0; i < comps.size(); ++i) {
      if (!covered_[i]) continue;
      const WaveComponent& c = comps[i];
      const Complex z = std::polar(ramp * c.amplitude, wavePhase(c, i));
      const double relative = c.heading - yaw;
      Vec3 D;
      if (axisymmetric_) {
        D = turned(drift_[i][0], relative - heading_[0]);
      } else {
        // The relative heading moves by the yaw's change since the last call: while it stays in
        // its interval only the fraction is new (no wrapping, no search).
        HeadingCache& hc = heading_cache_[i];
        const double moved = hc.relative - (yaw - cached_yaw_);
        Bracket b;
        if (hc.valid && moved >= heading_[hc.interval] && moved <= heading_[hc.interval + 1]) {
          b = {hc.interval, (moved - heading_[hc.interval]) / (heading_[hc.interval + 1] - heading_[hc.interval])};
          hc.relative = moved;
        } else {
          b = headingBracket(heading_, relative, full_circle_);
          hc = {b.i, heading_[b.i] + b.f * (heading_[b.i + 1] - heading_[b.i]), b.f > 0.0 && b.f < 1.0};
        }
        D = Vec3((1.0 - b.f) * drift_[i][b.i] + b.f * drift_[i][b.i + 1]);
      }
      Z += z;
      ZD += D.cast<Complex>() * z;
    }
    cached_yaw_ = yaw;
    return fromSurgeSwayYaw((ZD * std::conj(Z)).real());
  }
  // Full QTF: F = Re{ z^T T conj(z) }, z_i = A_i exp(i theta_i), for each applied dof.
  const Eigen::Index n = Eigen::Index(comps.size());
  Eigen::VectorXcd z = Eigen::VectorXcd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i)
    if (covered_[std::size_t(i)])
      z[i] = std::polar(ramp * comps[std::size_t(i)].amplitude, wavePhase(comps[std::size_t(i)], std::size_t(i)));
  const Eigen::VectorXcd zc = z.conjugate();
  auto quadratic = [&](std::size_t h) {
    Vec3 f;
    for (int d = 0; d < 3; ++d) f[d] = zc.dot(qtf_[h][std::size_t(d)] * zc).real();  // dot conjugates its first operand
    return f;
  };
  const double relative = qtf_heading_ - yaw;
  if (axisymmetric_) return fromSurgeSwayYaw(turned(quadratic(0), relative - heading_[0]));
  const Bracket b = headingBracket(heading_, relative, full_circle_);
  Vec3 f = (1.0 - b.f) * quadratic(b.i);
  if (b.f != 0.0) f += b.f * quadratic(b.i + 1);
  return fromSurgeSwayYaw(f);
}

Wrench SecondOrderModel::compute(const ForceContext& c) {
  const double yaw = rollPitchYawFromQuaternion(c.state.pose.orientation).z();
  const Vec6 f = force(*c.waves, c.time, wavePhasePoint(c.state.pose, phase_origin_), yaw);
  // From the body's yawed axes to the world.
  const Eigen::AngleAxisd to_world(yaw, Vec3::UnitZ());
  Wrench out;
  out.force = to_world * Vec3(f[0], f[1], 0.0);
  out.moment = Vec3(0.0, 0.0, f[5]);
  return out;
}

double slowDriftForceSpectrum(const SpectrumDef& spectrum, const std::function<double(double, double)>& qtf_modulus,
                              double mu, double omega_min, double omega_max, int steps) {
  if (!(mu >= 0) || !(omega_max > omega_min) || steps < 1)
    throw Error("slow-drift spectrum: needs mu >= 0, omega_max > omega_min and steps >= 1");
  const double top = omega_max - mu;
  if (top <= omega_min) return 0.0;
  const double dw = (top - omega_min) / steps;
  double sum = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double w = omega_min + (k + 0.5) * dw;
    const double t = qtf_modulus(w, w + mu);
    sum += spectralDensity(spectrum, w) * spectralDensity(spectrum, w + mu) * t * t;
  }
  return 8.0 * sum * dw;
}

}  // namespace bhydro
