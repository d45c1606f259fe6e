// Renders small frames headless and checks their pixels: sky above, water below, a body's
// silhouette where its projected position says, the pressure view's colours on a hull; and that
// rendering (with pressure recording) leaves the physics bit-for-bit unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "bhydro_render/camera.h"
#include "bhydro_render/scene_renderer.h"
#include "bhydro_render_capture/frame_capture.h"
#include "test_support.h"

namespace bhydro::render {
namespace {

constexpr int kW = 160, kH = 120;

// A 2 m x 2 m x 1 m red box floating at its half draft in gentle regular waves.
SceneDef boxScene(const std::string& extra_waves = "") {
  const std::string text = R"({
    "waves": {"type": "regular", "amplitude": 0.05, "period": 4.0)" + extra_waves + R"(},
    "dt": 0.01,
    "bodies": [{"name": "box", "mesh": {"generator": "box", "length": 2, "beam": 2, "draft": 0.5, "freeboard": 0.5},
                "mass": 2050, "color": [0.9, 0.1, 0.1]}]
  })";
  return parseScene(text, "test", ".");
}

struct Stats {
  double r = 0, g = 0, b = 0;
};
// Mean colour of the rows [y0, y1).
Stats rows(const Image& im, int y0, int y1) {
  Stats s;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < im.width; ++x) {
      const Rgb c = im.at(x, y);
      s.r += c.r;
      s.g += c.g;
      s.b += c.b;
      ++n;
    }
  s.r /= n;
  s.g /= n;
  s.b /= n;
  return s;
}

// Settings of the small test frames.
RenderSettings smallFrames(bool pressure_view = false) {
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  s.pressure_view = pressure_view;
  return s;
}

Camera sideCamera() {
  Camera c;
  c.eye = Vec3(-12.0, -3.0, 2.5);
  c.target = Vec3(0.0, 0.0, 0.3);
  return c;
}

TEST(RenderFrame, SkyAboveWaterBelow) {
  Simulation sim(boxScene());
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  const auto look = captureLook(sim);
  SceneRenderer renderer(look, s);
  const Image im = renderer.render(captureFrame(sim, look), sideCamera());
  ASSERT_EQ(im.width, kW);
  ASSERT_EQ(im.height, kH);
  // The horizon of this camera (looking about 10 degrees down, 45 degree field of view) lies
  // at about 0.5 - tan(10 deg) / (2 tan 22.5 deg) = 29% of the height from the top; check the
  // rows well away from it.
  const Stats sky = rows(im, 0, int(0.2 * kH));
  const Stats sea = rows(im, int(0.85 * kH), kH);
  // Sky: a bright blue (blue channel dominant, not dark).
  EXPECT_GT(sky.b, sky.r + 25) << sky.r << " " << sky.g << " " << sky.b;
  EXPECT_GT(sky.b, 150);
  // Water: blue-green, clearly darker than the sky.
  EXPECT_GT(sea.b, sea.r + 20) << sea.r << " " << sea.g << " " << sea.b;
  EXPECT_GT(sea.g, sea.r);
  EXPECT_LT(sea.r + sea.g + sea.b, 0.8 * (sky.r + sky.g + sky.b));
}

bool reddish(Rgb c) { return c.r > c.g + 60 && c.r > c.b + 60; }

TEST(RenderFrame, BodySilhouetteWhereProjected) {
  Simulation sim(boxScene());
  for (int i = 0; i < 20; ++i) sim.step();
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  const auto look = captureLook(sim);
  SceneRenderer renderer(look, s);
  const Camera cam = sideCamera();
  const Image im = renderer.render(captureFrame(sim, look), cam);
  const Vec3 cg = sim.hydro().bodies()[0]->state().pose.position;
  // A point on the box's dry side facing the camera (the -x face, 0.25 m above calm water).
  Eigen::Vector2d p;
  ASSERT_TRUE(cam.project(cg + Vec3(-1.0, 0.0, 0.25), kW, kH, p));
  const int x = int(std::lround(p.x())), y = int(std::lround(p.y()));
  ASSERT_TRUE(x > 2 && x < kW - 2 && y > 2 && y < kH - 2);
  int red = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) red += reddish(im.at(x + dx, y + dy));
  EXPECT_GE(red, 8) << "pixel " << x << "," << y;
  // Well beside the box (6 m to its side) there is no red.
  ASSERT_TRUE(cam.project(cg + Vec3(0.0, 6.0, 0.25), kW, kH, p));
  EXPECT_FALSE(reddish(im.at(int(p.x()), int(p.y()))));
  // And the box moved nowhere in the picture that its pose does not say: a red pixel count
  // in a box around the projected CG, none far away on the left edge.
  int left = 0;
  for (int yy = 0; yy < kH; ++yy) left += reddish(im.at(1, yy));
  EXPECT_EQ(left, 0);
}

TEST(RenderFrame, PressureViewColoursHullByDepth) {
  Simulation sim(boxScene());
  enablePressureRecording(sim);
  sim.step();
  const auto look = captureLook(sim);
  SceneRenderer renderer(look, smallFrames(true));
  Camera cam;
  cam.eye = Vec3(0.0, -6.0, 5.0);
  cam.target = Vec3(0.0, 0.0, -0.3);
  const Image im = renderer.render(captureFrame(sim, look), cam);
  EXPECT_GT(renderer.lastPressureScale(), 0.8 * 1025 * 9.81 * 0.5);  // about rho g T at the keel
  const Vec3 cg = sim.hydro().bodies()[0]->state().pose.position;
  Eigen::Vector2d deep, shallow, dry;
  ASSERT_TRUE(cam.project(Vec3(cg.x(), -1.0, -0.45), kW, kH, deep));
  ASSERT_TRUE(cam.project(Vec3(cg.x(), -1.0, -0.07), kW, kH, shallow));
  ASSERT_TRUE(cam.project(Vec3(cg.x(), -1.0, 0.3), kW, kH, dry));
  const Rgb d = im.at(int(deep.x()), int(deep.y())), sh = im.at(int(shallow.x()), int(shallow.y()));
  const Rgb dr = im.at(int(dry.x()), int(dry.y()));
  // Near the keel the scale is at its warm end, near the waterline at its cold end; the dry
  // side is grey (no channel far from the others).
  EXPECT_GT(int(d.r) - int(d.b), int(sh.r) - int(sh.b) + 60)
      << "deep " << int(d.r) << "," << int(d.g) << "," << int(d.b) << " shallow " << int(sh.r) << "," << int(sh.g)
      << "," << int(sh.b);
  EXPECT_GT(sh.b, sh.r);
  EXPECT_LT(std::abs(int(dr.r) - int(dr.b)), 40);
  // The scale itself: blue at 0, red at 1.
  EXPECT_GT(pressureColor(0.0).b, 200);
  EXPECT_GT(pressureColor(1.0).r, 200);
}

// A scene with contacts and irregular waves, so that any change of the physics would show.
SceneDef busyScene() {
  const std::string text = R"({
    "waves": {"type": "irregular", "hs": 0.8, "tp": 5, "components": 20, "seed": 2},
    "dt": 0.01,
    "bodies": [
      {"name": "a", "mesh": {"generator": "box", "length": 2, "beam": 1, "draft": 0.3, "freeboard": 0.3},
       "mass": 600, "position": [0, 0, 0.5]},
      {"name": "b", "mesh": {"generator": "sphere", "radius": 0.5}, "mass": 200, "position": [0.2, 0.1, 1.5]}],
    "static": [{"shape": "cylinder", "radius": 0.3, "height": 6, "position": [1.6, 0, -1]}]
  })";
  return parseScene(text, "busy", ".");
}

TEST(RenderFrame, RenderingNeverChangesThePhysics) {
  const int steps = 300;
  std::vector<Vec3> plain;
  {
    Simulation sim(busyScene());
    for (int i = 0; i < steps; ++i) {
      sim.step();
      for (const auto& b : sim.hydro().bodies()) plain.push_back(b->state().pose.position);
    }
  }
  std::vector<Vec3> drawn;
  {
    Simulation sim(busyScene());
    enablePressureRecording(sim);
    RenderSettings s;
    s.width = 64;
    s.height = 48;
    s.pressure_view = true;
    const auto look = captureLook(sim);
    SceneRenderer renderer(look, s);
    CameraDef cd;
    cd.mode = "follow";
    cd.body = "a";
    CameraRig rig(cd, *look);
    for (int i = 0; i < steps; ++i) {
      sim.step();
      for (const auto& b : sim.hydro().bodies()) drawn.push_back(b->state().pose.position);
      if (i % 25 == 0) {
        const Frame frame = captureFrame(sim, look);
        renderer.render(frame, rig.update(frame, 0.25));
      }
    }
  }
  ASSERT_EQ(plain.size(), drawn.size());
  for (std::size_t i = 0; i < plain.size(); ++i) ASSERT_EQ(plain[i], drawn[i]) << "sample " << i;
}

// The frame loop submits frame k + 1 before it collects frame k (clip_renderer.cpp): the
// pictures must be the ones drawn one at a time, in order, with each frame's own pressure
// scale; more frames in flight than the renderer holds, or a collect with none, are errors.
TEST(RenderFrame, FramesInFlightEqualFramesDrawnOneAtATime) {
  auto draw = [](bool overlapped) {
    Simulation sim(boxScene());
    enablePressureRecording(sim);
    const auto look = captureLook(sim);
    SceneRenderer renderer(look, smallFrames(true));
    std::vector<std::pair<Image, double>> pictures;
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < 40; ++i) sim.step();  // the box heaves: each frame differs
      const Frame frame = captureFrame(sim, look);
      if (!overlapped) {
        const Image im = renderer.render(frame, sideCamera());
        pictures.emplace_back(im, renderer.lastPressureScale());
        continue;
      }
      renderer.submit(frame, sideCamera());
      if (k > 0) {
        const Image im = renderer.collect();
        pictures.emplace_back(im, renderer.lastPressureScale());
      }
    }
    if (overlapped) {
      EXPECT_EQ(renderer.framesInFlight(), 1);
      const Image im = renderer.collect();
      pictures.emplace_back(im, renderer.lastPressureScale());
    }
    return pictures;
  };
  const auto one_at_a_time = draw(false), in_flight = draw(true);
  ASSERT_EQ(one_at_a_time.size(), 3u);
  ASSERT_EQ(in_flight.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(one_at_a_time[k].first.rgb == in_flight[k].first.rgb) << "frame " << k;
    EXPECT_EQ(one_at_a_time[k].second, in_flight[k].second) << "frame " << k;
  }
  EXPECT_FALSE(one_at_a_time[0].first.rgb == one_at_a_time[2].first.rgb);  // the frames differ
  EXPECT_NE(one_at_a_time[0].second, one_at_a_time[2].second);

  Simulation sim(boxScene());
  const auto look = captureLook(sim);
  SceneRenderer renderer(look, smallFrames());
  const Frame frame = captureFrame(sim, look);
  EXPECT_THROW(renderer.collect(), Error);
  for (int k = 0; k < SceneRenderer::kFramesInFlight; ++k) renderer.submit(frame, sideCamera());
  EXPECT_THROW(renderer.submit(frame, sideCamera()), Error);
  EXPECT_THROW(renderer.render(frame, sideCamera()), Error);
  renderer.collect();
  renderer.collect();
  EXPECT_NO_THROW(renderer.render(frame, sideCamera()));
}

TEST(RenderFrame, CameraProjectsTheTargetToTheCentre) {
  Camera c;
  c.eye = Vec3(3, -4, 2);
  c.target = Vec3(-1, 2, 0.5);
  Eigen::Vector2d p;
  ASSERT_TRUE(c.project(c.target, 200, 100, p));
  EXPECT_NEAR(p.x(), 100.0, 1e-6);
  EXPECT_NEAR(p.y(), 50.0, 1e-6);
  // A point behind the camera does not project.
  EXPECT_FALSE(c.project(c.eye - (c.target - c.eye), 200, 100, p));
  // Higher in the world is higher in the picture.
  ASSERT_TRUE(c.project(c.target + Vec3(0, 0, 1), 200, 100, p));
  EXPECT_LT(p.y(), 50.0);
}

TEST(CameraRig, FixedOrbitAndFollow) {
  Simulation sim(boxScene());
  const auto look = captureLook(sim);
  CameraDef fixed;
  fixed.mode = "fixed";
  fixed.position = Vec3(-10, 0, 3);
  fixed.target = Vec3(0, 0, 1);
  const Camera f = CameraRig(fixed, *look).update(captureFrame(sim, look), 0.1);
  EXPECT_EQ(f.eye, fixed.position);
  EXPECT_EQ(f.target, fixed.target);

  CameraDef orbit;
  orbit.mode = "orbit";
  orbit.target = Vec3(1, 2, 0);
  orbit.radius = 20;
  orbit.height = 5;
  orbit.period_s = 8.0;
  orbit.start_deg = 0.0;
  CameraRig orbit_rig(orbit, *look);
  const Camera o0 = orbit_rig.update(captureFrame(sim, look), 0.0);
  EXPECT_NEAR((o0.eye - Vec3(21, 2, 5)).norm(), 0.0, 1e-9);
  for (int i = 0; i < 200; ++i) sim.step();  // 2 s: a quarter turn
  const Camera o1 = orbit_rig.update(captureFrame(sim, look), 2.0);
  EXPECT_NEAR((o1.eye - Vec3(1, 22, 5)).norm(), 0.0, 1e-6);

  CameraDef follow;
  follow.mode = "follow";
  follow.body = "box";
  follow.offset = Vec3(-10, 0, 4);
  follow.smoothing_s = 0.5;
  CameraRig follow_rig(follow, *look);
  const Vec3 cg = sim.hydro().bodies()[0]->state().pose.position;
  const Camera c0 = follow_rig.update(captureFrame(sim, look), 0.0);
  EXPECT_NEAR((c0.target - cg).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c0.eye - cg).norm(), follow.offset.norm(), 0.2);  // behind the box's heading
  EXPECT_THROW(CameraRig([] {
                 CameraDef d;
                 d.mode = "follow";
                 d.body = "nobody";
                 return d;
               }(), *look),
               Error);
}

TEST(RenderFrame, RejectsAbsurdSizes) {
  Simulation sim(boxScene());
  RenderSettings s;
  s.width = 4;
  s.height = 4;
  EXPECT_THROW({ SceneRenderer r(captureLook(sim), s); }, Error);
}

}  // namespace
}  // namespace bhydro::render
