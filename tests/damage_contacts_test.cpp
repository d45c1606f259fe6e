// Damage from Bullet contacts (plugin/src/bullet/damage_contacts.cpp): a barge driven onto a
// rock below its waterline opens one hole at the contact, into its compartment, and floods; a
// gentle touch opens none.
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/error.h"
#include "bhydro/scene.h"

namespace bhydro {
namespace {

// A 6 m x 3 m box barge at 0.8 m draft (14 760 kg) with one compartment 0.02 m inside its
// shell, moving at `speed` in +x onto a rock (a static box) whose top lies 0.3 m below calm
// water and whose face is 1 m ahead of the bow: the contact is on the bow below the waterline.
// Its impulse is about m v (1 + e): 48 700 N s at 3 m/s, 3 200 N s at 0.2 m/s, against a
// threshold of 10 000 N s.
std::string collisionScene(double speed) {
  return R"({
  "water": {"depth": 10.0},
  "waves": {"type": "calm"},
  "dt": 0.01, "duration": 6.0,
  "bodies": [{
    "name": "barge",
    "mesh": {"generator": "box", "length": 6.0, "beam": 3.0, "draft": 0.8, "freeboard": 0.7, "nx": 4, "ny": 2, "nz": 2},
    "mass": 14760.0, "cg": [0.0, 0.0, -0.2], "gyration": [1.0, 1.8, 1.9],
    "velocity": [)" + std::to_string(speed) + R"(, 0.0, 0.0],
    "compartments": [{"name": "hold", "box": {"min": [-2.98, -1.48, -0.78], "max": [2.98, 1.48, 0.68]}}],
    "damage": {"impulse_threshold": 10000.0, "hole_area": 0.3}
  }],
  "static": [{"name": "rock", "shape": "box", "size": [2.0, 6.0, 9.7], "position": [5.0, 0.0, -5.15]},
             {"name": "seabed", "shape": "plane", "position": [0.0, 0.0, -10.0]}]
})";
}

TEST(DamageContactsTest, HardCollisionOpensOneHoleAtTheContact) {
  Simulation sim(parseScene(collisionScene(3.0), "collision.json"));
  const auto* flooding = sim.hydro().bodies()[0]->findForceModel<FloodingModel>();
  ASSERT_NE(flooding, nullptr);
  const std::size_t declared = flooding->openingCount();
  for (int i = 0; i < 600; ++i) sim.step();
  ASSERT_EQ(sim.damageHoles().size(), 1u);
  const DamageHole& h = sim.damageHoles()[0];
  EXPECT_EQ(h.body, 0u);
  EXPECT_EQ(flooding->openingCount(), declared + 1);
  EXPECT_EQ(h.opening, static_cast<int>(declared));
  // On the bow (x = 3) below the waterline, above the keel, between the rock's top and the keel.
  EXPECT_NEAR(h.point_mesh.x(), 3.0, 0.1);
  EXPECT_LT(h.point_mesh.z(), -0.2);
  EXPECT_GT(h.point_mesh.z(), -0.9);
  EXPECT_GT(h.impulse, 10000.0);
  EXPECT_GT(h.time, 0.2);   // the bow travels 1 m at 3 m/s first
  EXPECT_LT(h.time, 0.5);
  EXPECT_DOUBLE_EQ(h.area, 0.3);
  // The sea pours in through it.
  EXPECT_GT(flooding->compartment(0).volume, 1.0);
  EXPECT_GT(flooding->openingFlow(static_cast<std::size_t>(h.opening)), 0.0);
}

TEST(DamageContactsTest, GentleTouchOpensNothing) {
  Simulation sim(parseScene(collisionScene(0.2), "collision.json"));
  for (int i = 0; i < 600; ++i) sim.step();  // the bow reaches the rock at t = 5 s
  EXPECT_TRUE(sim.damageHoles().empty());
  EXPECT_EQ(sim.hydro().bodies()[0]->findForceModel<FloodingModel>()->compartment(0).volume, 0.0);
}

TEST(DamageContactsTest, DamageNeedsCompartments) {
  std::string text = collisionScene(3.0);
  const std::string c = R"("compartments": [{"name": "hold", "box": {"min": [-2.98, -1.48, -0.78], "max": [2.98, 1.48, 0.68]}}],)";
  text.erase(text.find(c), c.size());
  try {
    Simulation sim(parseScene(text, "collision.json"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("damage"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bhydro
