// Foam for the renderer, from the same wave field the bodies feel and from the bodies' hulls.
// Render-only: nothing here is fed back into the physics.
//
// Crest foam. A linear wave moves the surface particles horizontally by
//   xi(x, t) = -sum_j A_j coth(k_j h) (k_j / |k_j|) sin(theta_j),  theta_j = k_j . x - w_j t + phase_j
// (Airy orbit at z = 0; coth -> 1 in deep water; Newman 1977, sec. 6.2). The Jacobian of the map
// x -> x + xi, J = det(I + d xi / d x), falls below 1 where the surface is compressed, on the
// front of steep crests, and reaches 0 where linear waves would fold (Tessendorf, "Simulating
// Ocean Water", SIGGRAPH course notes 2001, sec. 4.1, uses J < threshold as a foam indicator).
// Foam = smoothstep from `jacobian_start` (none) down to `jacobian_full` (white).
//
// Hull foam. Water churned where a hull cuts the surface: foam that decays with the distance
// from the hull's bounding box (body axes) and, behind a moving hull, a wake trail of foam
// patches dropped at the stern that spread at the Kelvin half-angle (19.47 degrees) and fade.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "bhydro/waves.h"
#include "bhydro_render/splash_particles.h"

namespace bhydro::render {

// J = det(I + d xi/dx) at the calm-surface points (x_i, y_i) at time t (ramp included), one per
// point; exactly 1 in calm water.
void surfaceJacobians(const WaveField& waves, double t, const double* x, const double* y, std::size_t n,
                      double* jacobian_out);

struct FoamSettings {
  double jacobian_start = 0.82;    // J above which a crest carries no foam, -
  double jacobian_full = 0.6;      // J at and below which a crest is white, -
  double hull_foam_width = 0.4;    // m, e-folding distance of the foam round a hull at the waterline
  double hull_band = 0.6;          // m, above/below the waterline within which a hull makes foam
  double wake_min_speed = 0.3;     // m/s, slower hulls leave no wake
  double wake_interval_s = 0.2;    // s between wake patches
  double wake_life_s = 10.0;       // s, e-folding time of a wake patch's foam
  double wake_averaging_s = 4.0;   // s, time constant of the mean velocity a wake is made with
};

class FoamField {
 public:
  explicit FoamField(const FoamSettings& settings = {});

  // Records the bodies' positions at time t (wake patches) and their bounding boxes.
  void update(const std::vector<BodyMotion>& bodies, double t);
  // Foam in [0, 1] at n surface points (x, y, eta) (eta the wave elevation) at time t: crest foam
  // from the Jacobians (may be null: crest foam off) and hull and wake foam.
  void evaluate(const double* x, const double* y, const double* eta, const double* jacobian, std::size_t n,
                double t, float* foam_out) const;
  const FoamSettings& settings() const { return settings_; }
  // Crest foam for one Jacobian value (the smoothstep above).
  double crestFoam(double jacobian) const;

 private:
  struct Box {
    Pose pose;
    Vec3 lo, hi;  // body axes
  };
  struct WakePatch {
    Vec3 position;      // world, stern at the waterline
    double time = 0.0;  // s, when dropped
    double speed = 0.0; // m/s, of the hull then
    double half_width = 0.0;
  };
  FoamSettings settings_;
  std::vector<Box> boxes_;
  std::vector<std::deque<WakePatch>> wakes_;
  std::vector<double> last_drop_;
  std::vector<Vec3> mean_velocity_;  // m/s, world, horizontal: each hull's way through the water
  double last_update_ = -1e301;
};

}  // namespace bhydro::render
