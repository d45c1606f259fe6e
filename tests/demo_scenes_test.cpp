// Every demo: its committed scene file equals what the demo builds, and it runs headless for
// 5 s of simulated time with every number finite, every body inside the scene, and no hull
// vertex deep inside a static body (no tunnelling through the pier, quay or sea bed).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "demo_registry.h"
#include "test_support.h"

namespace bhydro::demos {
namespace {

TEST(DemoScenes, TheRequiredDemosAreRegistered) {
  for (const char* name : {"harbour", "debris", "moored_buoys", "seed_cylinder", "steep_wave", "flooding", "harbour_leak"})
    EXPECT_NE(findDemo(name), nullptr) << name;
  EXPECT_NE(findDemo(defaultDemoName()), nullptr);
  EXPECT_EQ(findDemo("nosuch"), nullptr);
}

TEST(DemoScenes, CommittedSceneFilesMatchTheDemos) {
  for (const Demo* d : allDemos()) {
    const std::string path = test::sourcePath("demos/scenes/" + d->name + ".json");
    EXPECT_EQ(test::readFile(path), sceneText(*d)) << path << " is stale: run bhydro demos --write-scenes demos/scenes";
    // And the file loads as a scene by itself.
    EXPECT_NO_THROW(loadScene(path)) << path;
  }
}

// Depth (m) by which a world point lies inside a static body; <= 0 outside.
double insideDepth(const Simulation::StaticBody& s, const Vec3& world) {
  const Vec3 p = s.pose.orientation.conjugate() * (world - s.pose.position);
  const StaticSceneDef& d = *s.def;
  if (d.shape == "plane") return -p.z();
  if (d.shape == "box") {
    const Vec3 h = 0.5 * d.size;
    return std::min({h.x() - std::abs(p.x()), h.y() - std::abs(p.y()), h.z() - std::abs(p.z())});
  }
  if (d.shape == "cylinder")
    return std::min(d.radius - std::hypot(p.x(), p.y()), 0.5 * d.height - std::abs(p.z()));
  return 0.0;  // meshes: not checked
}

void runDemo(const Demo& demo, double seconds) {
  SceneDef scene = loadDemoScene(demo);
  Simulation sim(scene);
  const long steps = std::lround(seconds / scene.dt);
  const double tolerance = 0.2;  // m: Bullet's contact margins and one step's penetration
  double worst = 0.0;
  std::string worst_what;
  for (long i = 0; i < steps; ++i) {
    ASSERT_NO_THROW(sim.step()) << demo.name << " at step " << i;
    if (i % 5 != 4 && i + 1 != steps) continue;
    for (const auto& body : sim.hydro().bodies()) {
      const BodyState st = body->state();
      ASSERT_TRUE(st.pose.position.allFinite() && st.linear_velocity.allFinite() && st.angular_velocity.allFinite() &&
                  std::isfinite(st.pose.orientation.norm()))
          << demo.name << ": " << body->name() << " non-finite at t = " << sim.time();
      const Vec3& p = st.pose.position;
      ASSERT_LT(std::abs(p.x()), 60.0) << demo.name << ": " << body->name() << " left the scene";
      ASSERT_LT(std::abs(p.y()), 60.0) << demo.name << ": " << body->name() << " left the scene";
      ASSERT_LT(p.z(), 12.0) << demo.name << ": " << body->name() << " flew off";
      ASSERT_GT(p.z(), -15.0) << demo.name << ": " << body->name() << " sank out of the scene";
      for (const auto& v : body->hull().vertices) {
        const Vec3 w = st.pose.toWorld(v);
        for (const auto& s : sim.staticBodies()) {
          const double d = insideDepth(s, w);
          if (d > worst) {
            worst = d;
            worst_what = body->name() + " in " + s.def->name + " at t = " + std::to_string(sim.time());
          }
        }
      }
    }
  }
  EXPECT_LT(worst, tolerance) << demo.name << ": a hull vertex went " << worst << " m deep: " << worst_what;
  // Floating things float: at the end every body is near the surface, none resting on the bed.
  const double amp = sim.hydro().waves().amplitudeBound();
  for (const auto& body : sim.hydro().bodies())
    EXPECT_LT(std::abs(body->state().pose.position.z()), amp + 3.0) << demo.name << ": " << body->name();
}

TEST(DemoScenes, HarbourRunsHeadless) { runDemo(*findDemo("harbour"), 5.0); }
TEST(DemoScenes, DebrisRunsHeadless) { runDemo(*findDemo("debris"), 5.0); }
TEST(DemoScenes, MooredBuoysRunHeadless) { runDemo(*findDemo("moored_buoys"), 5.0); }
TEST(DemoScenes, SeedCylinderRunsHeadless) { runDemo(*findDemo("seed_cylinder"), 5.0); }
TEST(DemoScenes, SteepWaveRunsHeadless) { runDemo(*findDemo("steep_wave"), 5.0); }
// The first seconds, before the ferry's gash opens and before the workboat has sunk.
TEST(DemoScenes, FloodingRunsHeadless) { runDemo(*findDemo("flooding"), 5.0); }
TEST(DemoScenes, HarbourLeakRunsHeadless) { runDemo(*findDemo("harbour_leak"), 3.0); }

TEST(DemoScenes, TheBoatReachesThePier) {
  // The harbour's point: the boat drifts onto the pilings (x = 9.3 m) and stays on this side.
  Simulation sim(loadDemoScene(*findDemo("harbour")));
  const FloatingBody* boat = sim.hydro().findBody("boat");
  ASSERT_NE(boat, nullptr);
  double max_bow = -1e9;
  for (int i = 0; i < 1200; ++i) {
    sim.step();
    for (const auto& v : boat->hull().vertices) max_bow = std::max(max_bow, boat->state().pose.toWorld(v).x());
  }
  EXPECT_GT(max_bow, 8.5);   // got to the first row of pilings
  EXPECT_LT(max_bow, 14.0);  // and never through the pier
}

TEST(DemoScenes, RenderBlockIsParsedStrictly) {
  const std::string base = R"({"bodies": [{"name": "b", "mesh": {"generator": "sphere"}, "mass": 100}], "render": )";
  EXPECT_NO_THROW(parseScene(base + R"({"camera": {"mode": "follow", "body": "b"}}})", "r", "."));
  EXPECT_THROW(parseScene(base + R"({"camera": {"mode": "follow", "body": "x"}}})", "r", "."), Error);
  EXPECT_THROW(parseScene(base + R"({"camera": {"mode": "dolly"}}})", "r", "."), Error);
  EXPECT_THROW(parseScene(base + R"({"colour": 1}})", "r", "."), Error);
  EXPECT_THROW(parseScene(base + R"({"traces": [{"body": "b", "quantity": "speed"}]}})", "r", "."), Error);
  try {
    parseScene(base + R"({"camera": {"zoom": 2}}})", "r", ".");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("render.camera.zoom"), std::string::npos) << e.what();
  }
  const std::string damped = R"({"bodies": [{"name": "b", "mesh": {"generator": "sphere"}, "mass": 100,
      "damping": {"linear": 0.1, "angular": 0.3}}]})";
  const SceneDef s = parseScene(damped, "d", ".");
  EXPECT_DOUBLE_EQ(s.bodies[0].linear_damping, 0.1);
  EXPECT_DOUBLE_EQ(s.bodies[0].angular_damping, 0.3);
  EXPECT_THROW(parseScene(R"({"bodies": [{"name": "b", "mesh": {"generator": "sphere"}, "mass": 100,
      "damping": {"linear": 1.5}}]})", "d", "."), Error);
}

}  // namespace
}  // namespace bhydro::demos
