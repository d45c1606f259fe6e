#include "bhydro_render/splash_particles.h"

#include <algorithm>
#include <cmath>

namespace bhydro::render {

SplashEmitter::SplashEmitter(const SplashSettings& settings) : settings_(settings), rng_(settings.seed) {}

// Area-weighted points on the hull's triangles (uniform in each triangle by the square-root
// rule), each with its triangle's outward normal.
void SplashEmitter::sampleHull(HullSamples& s, const TriangleMesh& hull) {
  s.hull = &hull;
  s.points.clear();
  s.normals.clear();
  const double total = hull.totalArea();
  if (hull.triangles.empty() || !(total > 0.0)) return;
  std::vector<double> cumulative(hull.triangles.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < hull.triangles.size(); ++i) cumulative[i] = (sum += hull.area(i));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < settings_.samples_per_hull; ++k) {
    const double pick = u(rng_) * sum;
    const std::size_t i = std::min(hull.triangles.size() - 1,
                                   std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin()));
    const auto& tri = hull.triangles[i];
    const double r1 = std::sqrt(u(rng_)), r2 = u(rng_);
    const Vec3& a = hull.vertices[tri[0]];
    const Vec3& b = hull.vertices[tri[1]];
    const Vec3& c = hull.vertices[tri[2]];
    s.points.push_back((1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c);
    s.normals.push_back(hull.areaNormal(i).normalized());
  }
}

void SplashEmitter::update(const std::vector<BodyLook>& bodies, const WaveField& waves, double t, double dt) {
  emitted_last_ = 0;
  if (!(dt > 0.0)) return;
  // Ballistic flight; a droplet ends when it falls back through the surface or its life is over.
  const double g = settings_.gravity;
  for (auto& p : particles_) {
    p.position += dt * p.velocity + Vec3(0, 0, -0.5 * g * dt * dt);
    p.velocity.z() -= g * dt;
    p.age += dt;
  }
  x_.resize(particles_.size());
  y_.resize(particles_.size());
  eta_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    x_[i] = particles_[i].position.x();
    y_[i] = particles_[i].position.y();
  }
  waves.elevations(x_.data(), y_.data(), particles_.size(), t, eta_.data());
  std::size_t kept = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const SplashParticle& p = particles_[i];
    const bool under = p.position.z() < eta_[i] && p.velocity.z() < 0.0;
    if (!under && p.age < p.life) particles_[kept++] = p;
  }
  particles_.resize(kept);

  if (hulls_.size() < bodies.size()) hulls_.resize(bodies.size());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!bodies[b].hull) continue;
    HullSamples& hs = hulls_[b];
    if (hs.hull != bodies[b].hull) sampleHull(hs, *bodies[b].hull);
    const BodyState& st = bodies[b].state;
    const std::size_t n = hs.points.size();
    x_.resize(n);
    y_.resize(n);
    eta_.resize(n);
    std::vector<Vec3> world(n);
    for (std::size_t i = 0; i < n; ++i) {
      world[i] = st.pose.toWorld(hs.points[i]);
      x_[i] = world[i].x();
      y_[i] = world[i].y();
    }
    waves.elevations(x_.data(), y_.data(), n, t, eta_.data());
    for (std::size_t i = 0; i < n; ++i) {
      // At the waterline: within the band, widened by half the distance the point moves in a
      // step so that a fast entry is not stepped over between two frames.
      const Vec3 v_point = st.linear_velocity + st.angular_velocity.cross(world[i] - st.pose.position);
      if (std::abs(world[i].z() - eta_[i]) > settings_.surface_band + 0.5 * v_point.norm() * dt) continue;
      // Speed of the hull into the water at this point: rigid-body velocity of the point less
      // the wave particle velocity at the surface, along the outward normal.
      const Vec3 surface(world[i].x(), world[i].y(), std::min(world[i].z(), eta_[i]));
      const Vec3 v_water = waves.isCalm() ? Vec3::Zero() : waves.kinematics(surface, t).velocity;
      const Vec3 n_world = st.pose.orientation * hs.normals[i];
      const double into = (v_point - v_water).dot(n_world);
      const double excess = into - settings_.entry_speed;
      if (excess <= 0.0) continue;
      // Expected droplets this step, drawn as floor(m) plus one with probability frac(m).
      const double expected = settings_.emission_rate * excess * dt;
      int count = int(expected);
      if (u(rng_) < expected - count) ++count;
      Vec3 out(n_world.x(), n_world.y(), 0.0);
      for (int c = 0; c < count; ++c) {
        Vec3 horizontal = out;
        if (horizontal.norm() < 0.2) {  // a flat bottom: droplets fan out all round
          const double a = 2.0 * kPi * u(rng_);
          horizontal = Vec3(std::cos(a), std::sin(a), 0.0);
        }
        horizontal.normalize();
        const Vec3 side = Vec3::UnitZ().cross(horizontal);
        // Cone about the outward horizontal, tilted 35-75 degrees up.
        const double elev = (35.0 + 40.0 * u(rng_)) * kPi / 180.0, spread = (u(rng_) - 0.5) * 1.2;
        const Vec3 dir = (std::cos(elev) * (horizontal + spread * side).normalized() + std::sin(elev) * Vec3::UnitZ());
        const double speed = std::min(settings_.max_launch_speed, settings_.launch_factor * excess * (0.5 + u(rng_)));
        SplashParticle p;
        p.position = Vec3(world[i].x(), world[i].y(), eta_[i] + 0.02);
        p.velocity = speed * dir + Vec3(v_water.x(), v_water.y(), 0.0);
        p.life = settings_.life_s * (0.5 + 0.5 * u(rng_));
        p.size = settings_.droplet_size * (0.5 + u(rng_));
        particles_.push_back(p);
        ++emitted_last_;
      }
    }
  }
  if (particles_.size() > settings_.max_particles)
    particles_.erase(particles_.begin(), particles_.begin() + std::ptrdiff_t(particles_.size() - settings_.max_particles));
}

}  // namespace bhydro::render
