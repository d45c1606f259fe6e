#include "bhydro_render/wave_foam.h"

#include <algorithm>
#include <cmath>

namespace bhydro::render {
namespace {

double smoothstep(double edge0, double edge1, double x) {
  const double s = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

// tan of the Kelvin wake's half-angle, asin(1/3) = 19.47 degrees (Kelvin 1887; Newman 1977, 6.10).
constexpr double kKelvinSpread = 0.35355339059327373;

}  // namespace

void surfaceJacobians(const WaveField& waves, double t, const double* x, const double* y, std::size_t n,
                      double* jacobian_out) {
  std::fill(jacobian_out, jacobian_out + n, 1.0);
  if (waves.isCalm() || n == 0) return;
  const double ramp = waves.ramp(t);
  const double depth = waves.settings().depth;
  // d xi_i / d x_j = -sum A coth(kh) k (k_i k_j / k^2) cos(theta): per component the factor
  // A k coth(kh) ramp and the direction products.
  struct Term {
    double kx, ky, wt_phase, axx, axy, ayy;
  };
  std::vector<Term> terms;
  terms.reserve(waves.components().size());
  for (const WaveComponent& c : waves.components()) {
    const double kh = c.wavenumber * depth;
    // coth(kh) grows without bound in very shallow water, where linear theory no longer holds:
    // capped at 3 (kh about 0.35).
    const double coth = std::isfinite(kh) && kh < 20.0 ? std::min(3.0, 1.0 / std::tanh(kh)) : 1.0;
    const double s = c.amplitude * ramp * c.wavenumber * coth;
    if (s < 1e-7) continue;
    const double cb = std::cos(c.heading), sb = std::sin(c.heading);
    terms.push_back({c.wavenumber * cb, c.wavenumber * sb, -c.omega * t + c.phase, s * cb * cb, s * cb * sb, s * sb * sb});
  }
  for (std::size_t i = 0; i < n; ++i) {
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (const Term& k : terms) {
      const double c = std::cos(k.kx * x[i] + k.ky * y[i] + k.wt_phase);
      xx += k.axx * c;
      xy += k.axy * c;
      yy += k.ayy * c;
    }
    jacobian_out[i] = (1.0 - xx) * (1.0 - yy) - xy * xy;
  }
}

FoamField::FoamField(const FoamSettings& settings) : settings_(settings) {}

double FoamField::crestFoam(double jacobian) const {
  return smoothstep(settings_.jacobian_start, settings_.jacobian_full, jacobian);
}

void FoamField::update(const std::vector<BodyMotion>& bodies, double t) {
  boxes_.clear();
  if (wakes_.size() < bodies.size()) {
    wakes_.resize(bodies.size());
    last_drop_.resize(bodies.size(), -1e300);
    mean_velocity_.resize(bodies.size(), Vec3::Zero());
  }
  // The hulls' way through the water: their horizontal velocity averaged over a few wave
  // periods, so that a body heaving and surging with the waves' orbits (which makes no wake)
  // drops no wake patches, and one under way does.
  const double dt = last_update_ > -1e300 && t > last_update_ ? t - last_update_ : 0.0;
  const double blend = dt > 0.0 ? 1.0 - std::exp(-dt / settings_.wake_averaging_s) : 1.0;
  last_update_ = t;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!bodies[b].hull || bodies[b].hull->vertices.empty()) continue;
    Box box;
    box.pose = bodies[b].state.pose;
    bodies[b].hull->boundingBox(box.lo, box.hi);
    boxes_.push_back(box);
    // The hull's world z range: does it cut the surface (within the band)?
    double zmin = 1e300, zmax = -1e300;
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner((c & 1) ? box.hi.x() : box.lo.x(), (c & 2) ? box.hi.y() : box.lo.y(),
                        (c & 4) ? box.hi.z() : box.lo.z());
      const double z = box.pose.toWorld(corner).z();
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
    }
    auto& wake = wakes_[b];
    while (!wake.empty() && t - wake.front().time > 3.0 * settings_.wake_life_s) wake.pop_front();
    const Vec3 now(bodies[b].state.linear_velocity.x(), bodies[b].state.linear_velocity.y(), 0.0);
    mean_velocity_[b] += blend * (now - mean_velocity_[b]);
    const Vec3& v = mean_velocity_[b];
    const double speed = std::hypot(v.x(), v.y());
    const bool cuts = zmin < settings_.hull_band && zmax > -settings_.hull_band;
    if (cuts && speed > settings_.wake_min_speed && t - last_drop_[b] >= settings_.wake_interval_s) {
      // The stern: the end of the box opposite to the motion, at mid-beam, on calm water.
      const Vec3 dir_body = box.pose.orientation.inverse() * Vec3(v.x(), v.y(), 0.0);
      const Vec3 mid = 0.5 * (box.lo + box.hi);
      Vec3 stern = mid;
      const Vec3 half = 0.5 * (box.hi - box.lo);
      if (std::abs(dir_body.x()) * half.y() >= std::abs(dir_body.y()) * half.x())
        stern.x() = dir_body.x() > 0 ? box.lo.x() : box.hi.x();
      else
        stern.y() = dir_body.y() > 0 ? box.lo.y() : box.hi.y();
      Vec3 p = box.pose.toWorld(stern);
      p.z() = 0.0;
      wake.push_back({p, t, speed, std::max(0.2, std::min(half.x(), half.y()))});
      last_drop_[b] = t;
    }
  }
}

void FoamField::evaluate(const double* x, const double* y, const double* eta, const double* jacobian,
                         std::size_t n, double t, float* foam_out) const {
  const double width = settings_.hull_foam_width;
  // Each wake's reach (its patches' centres +- 3 spreads), so that most points skip it at once.
  std::vector<Eigen::Vector4d> reach;  // x min, x max, y min, y max
  for (const auto& wake : wakes_) {
    Eigen::Vector4d r(1e300, -1e300, 1e300, -1e300);
    for (const WakePatch& w : wake) {
      const double m = 3.0 * (w.half_width + kKelvinSpread * w.speed * std::max(0.0, t - w.time));
      r = Eigen::Vector4d(std::min(r[0], w.position.x() - m), std::max(r[1], w.position.x() + m),
                          std::min(r[2], w.position.y() - m), std::max(r[3], w.position.y() + m));
    }
    reach.push_back(r);
  }
  for (std::size_t i = 0; i < n; ++i) {
    double foam = jacobian ? crestFoam(jacobian[i]) : 0.0;
    const Vec3 p(x[i], y[i], eta[i]);
    for (const Box& box : boxes_) {
      // Distance from the surface point to the hull's bounding box (body axes): zero inside.
      const Vec3 q = box.pose.orientation.inverse() * (p - box.pose.position);
      const Vec3 outside = (box.lo - q).cwiseMax(q - box.hi).cwiseMax(Vec3::Zero());
      const double d = outside.norm();
      if (d < 5.0 * width) foam = std::max(foam, 0.85 * std::exp(-d / width));
    }
    for (std::size_t b = 0; b < wakes_.size(); ++b) {
      if (x[i] < reach[b][0] || x[i] > reach[b][1] || y[i] < reach[b][2] || y[i] > reach[b][3]) continue;
      for (const WakePatch& w : wakes_[b]) {
        const double age = t - w.time;
        if (age < 0.0) continue;
        // A patch spreads at the Kelvin angle behind a hull of that speed, its foam spread thinner.
        const double spread = w.half_width + kKelvinSpread * w.speed * age;
        const double dx = x[i] - w.position.x(), dy = y[i] - w.position.y();
        const double r2 = (dx * dx + dy * dy) / (spread * spread);
        if (r2 > 9.0) continue;
        const double strength = std::min(1.0, w.speed / 2.0) * std::exp(-age / settings_.wake_life_s) *
                                std::sqrt(w.half_width / spread);
        // The strongest patch, not the sum: a hull that lingers (moored, drifting) drops many
        // patches on one spot, and their sum would whiten the whole sea round it.
        foam = std::max(foam, 0.6 * strength * std::exp(-r2));
      }
    }
    foam_out[i] = float(std::min(1.0, foam));
  }
}

}  // namespace bhydro::render
