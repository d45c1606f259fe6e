// Splashes and spray for the renderer: droplets (drawn as point sprites) thrown up where a hull
// meets the water surface fast, as when a crate falls in, a bow slams into a crest, or a hull
// pushes through the water. Render-only: it reads the wave field, the time and the bodies'
// hulls and states, and never feeds anything back into the physics.
//
// Emission criterion: at sample points spread over each hull (area-weighted, fixed seed) lying
// within `surface_band` of the local wave elevation, the speed of the hull into the water,
// s = (v_hull - u_water) . n (n the outward hull normal, u the wave particle velocity there),
// exceeds `entry_speed`. Droplets leave at a speed proportional to s - entry_speed, in a cone
// about the outward horizontal normal tilted up, and fly ballistically (gravity only) until they
// fall back through the surface or reach their life. The same criterion covers a water entry
// (falling body, bottom face, n = -z), a slam (bow meeting a rising crest) and bow spray.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "bhydro/mesh.h"
#include "bhydro/types.h"
#include "bhydro/waves.h"

namespace bhydro::render {

// What the look effects need of a body in one frame: its hull (body axes) and its state.
struct BodyLook {
  const TriangleMesh* hull = nullptr;  // body axes, placed by state.pose
  BodyState state;                     // world axes
};

struct SplashSettings {
  double entry_speed = 1.5;           // m/s, speed into the water above which a hull splashes
  double surface_band = 0.25;         // m, |z - eta| within which a hull point is at the waterline
  double emission_rate = 40.0;        // droplets per second per sample point per m/s above entry_speed
  double launch_factor = 0.8;         // droplet speed / (s - entry_speed) at the mean, -
  double max_launch_speed = 9.0;      // m/s
  double life_s = 2.0;                // s, longest a droplet lives
  double droplet_size = 0.12;         // m, sprite diameter at launch
  double gravity = 9.81;              // m/s^2
  int samples_per_hull = 300;         // sample points on each hull
  std::size_t max_particles = 6000;   // oldest droplets give way beyond this
  std::uint32_t seed = 20031;         // fixed: the same run gives the same splashes
};

struct SplashParticle {
  Vec3 position = Vec3::Zero();  // m, world
  Vec3 velocity = Vec3::Zero();  // m/s
  double age = 0.0;              // s
  double life = 1.0;             // s
  double size = 0.1;             // m, sprite diameter
};

class SplashEmitter {
 public:
  explicit SplashEmitter(const SplashSettings& settings = {});

  // Advances the droplets by dt to time t (drops those back under the surface or past their
  // life) and emits new ones at the waterlines of `bodies`. A body's samples are made the first
  // time its hull is seen (keyed by its index in `bodies`).
  void update(const std::vector<BodyLook>& bodies, const WaveField& waves, double t, double dt);

  const std::vector<SplashParticle>& particles() const { return particles_; }
  std::size_t emittedLastUpdate() const { return emitted_last_; }
  const SplashSettings& settings() const { return settings_; }

 private:
  struct HullSamples {
    const TriangleMesh* hull = nullptr;
    std::vector<Vec3> points, normals;  // body axes
  };
  void sampleHull(HullSamples& s, const TriangleMesh& hull);

  SplashSettings settings_;
  std::mt19937 rng_;
  std::vector<HullSamples> hulls_;
  std::vector<SplashParticle> particles_;
  std::vector<double> x_, y_, eta_;  // scratch for batch elevations
  std::size_t emitted_last_ = 0;
};

}  // namespace bhydro::render
