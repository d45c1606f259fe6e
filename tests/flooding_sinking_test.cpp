// Sinking (issue 10, "Checks"): a box whose flooded water exceeds its reserve buoyancy goes
// down, comes to rest on the sea bed through Bullet's contacts, and stays finite with bounded
// velocities (plugin/src/core/flooding/ with the Bullet world of plugin/src/bullet/).
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "bhydro/scene.h"

namespace bhydro {
namespace {

// A 6 m x 3 m x 1.5 m box floating at 0.8 m draft (mass rho 6 3 0.8 = 14 760 kg): reserve
// buoyancy rho 6 3 0.7 = 12 915 kg. Its compartment (5.8 x 2.8 x 1.3 m, 21.1 m^3) opens to the
// sea through 0.5 m^2 in the keel at t = 2 s; vented, it fills to the sea's level and, once the
// deck is under, full: 21 640 kg of water, far beyond the reserve, so the box must sink in
// 10 m of water onto the bed (a static plane at z = -10).
std::string sinkingScene(bool hole) {
  return std::string(R"({
  "water": {"depth": 10.0},
  "waves": {"type": "calm"},
  "dt": 0.01, "duration": 40.0,
  "bodies": [{
    "name": "box",
    "mesh": {"generator": "box", "length": 6.0, "beam": 3.0, "draft": 0.8, "freeboard": 0.7, "nx": 4, "ny": 2, "nz": 2},
    "mass": 14760.0, "cg": [0.0, 0.0, -0.2], "gyration": [1.0, 1.8, 1.9],
    "damping": {"linear": 0.3, "angular": 0.3},
    "compartments": [{"name": "hold", "box": {"min": [-2.9, -1.4, -0.7], "max": [2.9, 1.4, 0.6]}}],
    "openings": [{"name": "hole", "from": "hold", "to": "sea", "position": [0.0, 0.0, -0.69], "area": 0.5,
                  "opens_at": )") +
         (hole ? "2.0" : "1e9") + R"(}]
  }],
  "static": [{"name": "seabed", "shape": "plane", "position": [0.0, 0.0, -10.0]}]
})";
}

struct Track {
  double min_keel = 1e9;       // m, lowest world z of the hull over the run
  double max_speed = 0.0;      // m/s
  double max_spin = 0.0;       // rad/s
  double final_keel = 0.0;     // m
  double final_speed = 0.0, final_spin = 0.0;
  double final_water = 0.0;    // m^3
  bool finite = true;
};

Track run(bool hole) {
  Simulation sim(parseScene(sinkingScene(hole), "sinking.json"));
  FloatingBody& body = *sim.hydro().bodies()[0];
  auto keel = [&] {
    double z = 1e9;
    const Pose p = body.state().pose;
    for (const Vec3& v : body.hull().vertices) z = std::min(z, p.toWorld(v).z());
    return z;
  };
  Track t;
  const int steps = static_cast<int>(std::lround(sim.scene().duration / sim.scene().dt));
  for (int i = 0; i < steps; ++i) {
    sim.step();
    const BodyState s = body.state();
    t.finite = t.finite && s.pose.position.allFinite() && s.linear_velocity.allFinite() && s.angular_velocity.allFinite();
    t.min_keel = std::min(t.min_keel, keel());
    t.max_speed = std::max(t.max_speed, s.linear_velocity.norm());
    t.max_spin = std::max(t.max_spin, s.angular_velocity.norm());
  }
  const BodyState s = body.state();
  t.final_keel = keel();
  t.final_speed = s.linear_velocity.norm();
  t.final_spin = s.angular_velocity.norm();
  t.final_water = body.findForceModel<FloodingModel>()->waterVolume();
  return t;
}

TEST(FloodingSinkingTest, HoledBoxSinksAndRestsOnTheBed) {
  const Track t = run(true);
  EXPECT_TRUE(t.finite);
  // On the bed: the keel within Bullet's collision margin (0.02 m) and a little penetration of
  // z = -10, never through it.
  EXPECT_NEAR(t.final_keel, -10.0, 0.1);
  EXPECT_GT(t.min_keel, -10.3);
  // At rest, and never fast: the terminal speed of the sinking box with Bullet's damping
  // (0.3 of the velocity per second) is a few m/s; a blow-up would be hundreds.
  EXPECT_LT(t.final_speed, 0.05);
  EXPECT_LT(t.final_spin, 0.05);
  EXPECT_LT(t.max_speed, 10.0);
  EXPECT_LT(t.max_spin, 2.0);
  // The compartment is full (21.11 m^3) once under water.
  EXPECT_NEAR(t.final_water, 5.8 * 2.8 * 1.3, 1e-6 * 21.1);
}

TEST(FloodingSinkingTest, IntactBoxStaysAfloat) {
  const Track t = run(false);
  EXPECT_TRUE(t.finite);
  EXPECT_NEAR(t.final_keel, -0.8, 0.02);
  EXPECT_EQ(t.final_water, 0.0);
}

}  // namespace
}  // namespace bhydro
