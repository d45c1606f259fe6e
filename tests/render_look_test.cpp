// The look of the renderer (issue 14): crest foam from the waves' own Jacobian, splashes only for
// a fast water entry, a sea whose crests and troughs read differently when the waves are steep
// and that carries no foam when calm, and sun shadows on a deck. Small images, a few seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bhydro/error.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/scene.h"
#include "bhydro_render/camera.h"
#include "bhydro_render/image.h"
#include "bhydro_render/scene_renderer.h"
#include "bhydro_render/splash_particles.h"
#include "bhydro_render/wave_foam.h"
#include "bhydro_render_capture/frame_capture.h"
#include "test_support.h"

namespace bhydro::render {
namespace {

// ---- Crest foam: the Jacobian of the horizontal displacement --------------------------------

TEST(WaveFoam, JacobianOfARegularWaveIsOneMinusSteepnessTimesCosine) {
  // Deep water, heading 0: xi_x = -A sin(theta), so J = 1 + d xi_x / dx = 1 - A k cos(theta).
  WaveFieldSettings settings;
  const double A = 0.8, omega = 1.6;
  const WaveField waves = WaveField::regular(settings, A, omega, 0.0, 0.3);
  const double k = omega * omega / settings.gravity, t = 2.7;
  std::vector<double> x, y, J(25);
  for (int i = 0; i < 25; ++i) {
    x.push_back(-20.0 + 1.7 * i);
    y.push_back(3.0 * std::sin(double(i)));  // y does not matter for a wave travelling along x
  }
  surfaceJacobians(waves, t, x.data(), y.data(), x.size(), J.data());
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(J[i], 1.0 - A * k * std::cos(k * x[i] - omega * t + 0.3), 1e-12) << "x = " << x[i];
}

TEST(WaveFoam, JacobianIsOneInCalmWaterAndRotatesWithHeading) {
  const WaveField calm = WaveField::calm();
  double x = 3.0, y = -2.0, J = 0.0;
  surfaceJacobians(calm, 1.0, &x, &y, 1, &J);
  EXPECT_EQ(J, 1.0);
  // A wave along y at a point equals the same wave along x at the rotated point.
  WaveFieldSettings s;
  const WaveField along_x = WaveField::regular(s, 0.5, 2.0, 0.0, 0.0);
  const WaveField along_y = WaveField::regular(s, 0.5, 2.0, kPi / 2, 0.0);
  double jx = 0.0, jy = 0.0, px = 1.3, py = 0.0, qx = 0.0, qy = 1.3;
  surfaceJacobians(along_x, 0.4, &px, &py, 1, &jx);
  surfaceJacobians(along_y, 0.4, &qx, &qy, 1, &jy);
  EXPECT_NEAR(jx, jy, 1e-12);
  // Crest foam: none at J = 1 (calm), full at and below jacobian_full.
  FoamField foam;
  EXPECT_EQ(foam.crestFoam(1.0), 0.0);
  EXPECT_EQ(foam.crestFoam(foam.settings().jacobian_full - 0.01), 1.0);
}

// A hull under way leaves a wake; the same hull surging to and fro with the waves' orbits
// (zero mean velocity, 1 m/s amplitude, 4 s period) leaves none, and a lingering hull's
// patches do not add up to white water.
TEST(WaveFoam, OnlyAHullUnderWayLeavesAWake) {
  const TriangleMesh hull = makeBox(4.0, 1.5, 0.5, 0.5);
  auto wake_foam_behind = [&](bool under_way) {
    FoamField foam;
    double x = 0.0;
    const double dt = 1.0 / 30.0;
    for (int i = 0; i <= 600; ++i) {  // 20 s
      const double t = i * dt;
      const double vx = under_way ? 2.0 : std::cos(2.0 * kPi * t / 4.0);
      x += vx * dt;
      BodyMotion b;
      b.hull = &hull;
      b.state.pose.position = Vec3(x, 0.0, 0.0);
      b.state.linear_velocity = Vec3(vx, 0.0, 0.0);
      foam.update({b}, t);
    }
    // Points 6 to 20 m astern of the hull's last position, beyond the hull foam's reach.
    double most = 0.0;
    for (double d = 6.0; d <= 20.0; d += 0.5) {
      const double px = x - 2.0 - d, py = 0.0, eta = 0.0;
      float f = 0.0f;
      foam.evaluate(&px, &py, &eta, nullptr, 1, 20.0, &f);
      most = std::max(most, double(f));
    }
    return most;
  };
  EXPECT_GT(wake_foam_behind(true), 0.2);
  EXPECT_LT(wake_foam_behind(false), 0.01);
}

// ---- Splashes --------------------------------------------------------------------------------

// A 1 m cube (body axes: z from -0.5 to 0.5) whose bottom is at height `bottom` moving at `vz`.
BodyMotion cube(const TriangleMesh& hull, double bottom, double vz) {
  BodyMotion b;
  b.hull = &hull;
  b.state.pose.position = Vec3(0.0, 0.0, bottom + 0.5);
  b.state.linear_velocity = Vec3(0.0, 0.0, vz);
  return b;
}

TEST(SplashEmitter, OnlyAFastWaterEntrySplashes) {
  const TriangleMesh hull = makeBox(1.0, 1.0, 0.5, 0.5);
  const WaveField calm = WaveField::calm();
  const double dt = 1.0 / 30.0;
  auto emitted = [&](double bottom, double vz) {
    SplashEmitter e;
    e.update({cube(hull, bottom, vz)}, calm, 1.0, dt);
    return e.emittedLastUpdate();
  };
  // 4 m/s into the water at the surface (a drop from about 0.8 m): a splash.
  EXPECT_GT(emitted(0.0, -4.0), 50u);
  // Below the entry speed (1.5 m/s), rising out of the water, or fast but 2 m above it: none.
  EXPECT_EQ(emitted(0.0, -1.2), 0u);
  EXPECT_EQ(emitted(0.0, 4.0), 0u);
  EXPECT_EQ(emitted(2.0, -4.0), 0u);
  // A faster entry throws more droplets.
  EXPECT_GT(emitted(0.0, -7.0), emitted(0.0, -4.0));
}

TEST(SplashEmitter, DropletsFlyBallisticallyAndFallBackIn) {
  const TriangleMesh hull = makeBox(1.0, 1.0, 0.5, 0.5);
  const WaveField calm = WaveField::calm();
  SplashEmitter a, b;
  const double dt = 1.0 / 30.0;
  a.update({cube(hull, 0.0, -5.0)}, calm, 1.0, dt);
  b.update({cube(hull, 0.0, -5.0)}, calm, 1.0, dt);
  ASSERT_FALSE(a.particles().empty());
  // Deterministic: the same input gives the same droplets.
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    EXPECT_EQ(a.particles()[i].position, b.particles()[i].position);
  // Every droplet leaves upwards at the surface.
  for (const auto& p : a.particles()) {
    EXPECT_GT(p.velocity.z(), 0.0);
    EXPECT_NEAR(p.position.z(), 0.02, 1e-12);
  }
  // Ballistic: after one more step (no new emission, the body gone) each droplet's vertical
  // speed dropped by g dt.
  const auto before = a.particles();
  a.update({}, calm, 1.0 + dt, dt);
  ASSERT_EQ(a.particles().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_NEAR(a.particles()[i].velocity.z(), before[i].velocity.z() - 9.81 * dt, 1e-12);
  // All are back in the water (or spent) within their life.
  for (int k = 2; k < 90; ++k) a.update({}, calm, 1.0 + k * dt, dt);
  EXPECT_TRUE(a.particles().empty());
}

// ---- Images ----------------------------------------------------------------------------------

constexpr int kW = 200, kH = 150;

double luminance(Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }
// Foam: bright and nearly grey (the water and the sky are blue).
bool foamLike(Rgb c) {
  const int hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
  return luminance(c) > 150.0 && hi - lo < 50;
}

SceneDef seaScene(const std::string& waves) {
  return parseScene(R"({"waves": )" + waves + R"(, "dt": 0.01, "bodies": []})", "look", ".");
}

// Looking down at the sea along +x, the sun (azimuth 200 degrees) behind: no glitter in view.
Camera lookAt(const Vec3& eye, const Vec3& target) {
  Camera c;
  c.eye = eye;
  c.target = target;
  return c;
}
Camera seaCamera() { return lookAt(Vec3(-20.0, -8.0, 14.0), Vec3(8.0, 3.0, 0.0)); }

TEST(RenderLook, SteepSeaCrestsDifferFromTroughsAndCarryFoam) {
  // Regular waves of steepness H / lambda = 1/10 (T = 4 s, lambda = 24.98 m, A = 1.25 m):
  // A k = 0.314, so J = 1 - 0.314 at the crests (foam) and 1.314 in the troughs (none).
  const double lambda = 9.81 * 16.0 / (2.0 * kPi), A = lambda / 20.0;
  Simulation sim(seaScene(R"({"type": "regular", "amplitude": )" + std::to_string(A) + R"(, "period": 4.0})"));
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  const auto look = captureLook(sim);
  SceneRenderer renderer(look, s);
  const Camera cam = seaCamera();
  const Image im = renderer.render(captureFrame(sim, look), cam);
  // Crest lines at x = n lambda, trough lines half a wavelength on (t = 0, phase 0).
  double crest_sum = 0.0, trough_sum = 0.0;
  int crest_n = 0, trough_n = 0, foam_near_crests = 0;
  for (int n = 0; n <= 1; ++n)
    for (double y = -6.0; y <= 6.0; y += 0.5)
      for (int half = 0; half <= 1; ++half) {
        const double x = (n + 0.5 * half) * lambda;
        Eigen::Vector2d p;
        if (!cam.project(Vec3(x, y, half ? -A : A), kW, kH, p)) continue;
        const int px = int(p.x()), py = int(p.y());
        if (px < 1 || py < 1 || px >= kW - 1 || py >= kH - 1) continue;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Rgb c = im.at(px + dx, py + dy);
            if (half) {
              trough_sum += luminance(c);
              ++trough_n;
            } else {
              crest_sum += luminance(c);
              ++crest_n;
              foam_near_crests += foamLike(c);
            }
          }
      }
  ASSERT_GT(crest_n, 100);
  ASSERT_GT(trough_n, 100);
  const double crest = crest_sum / crest_n, trough = trough_sum / trough_n;
  // Stated margin: crests at least 20 (of 255) brighter on average than troughs.
  EXPECT_GT(crest, trough + 20.0) << "crest " << crest << " trough " << trough;
  EXPECT_GT(foam_near_crests, 30) << "of " << crest_n;
  if (std::getenv("BHYDRO_LOOK_DEBUG")) {
    std::printf("crest %.1f trough %.1f foam %d of %d\n", crest, trough, foam_near_crests, crest_n);
    writePng(im, "/tmp/rl/steep.png");
  }
}

TEST(RenderLook, CalmWaterHasNoFoam) {
  Simulation sim(seaScene(R"({"type": "calm"})"));
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  const auto look = captureLook(sim);
  SceneRenderer renderer(look, s);
  const Image im = renderer.render(captureFrame(sim, look), seaCamera());
  int foam = 0;
  for (int y = kH / 3; y < kH; ++y)  // below the horizon
    for (int x = 0; x < kW; ++x) foam += foamLike(im.at(x, y));
  EXPECT_EQ(foam, 0);
  if (std::getenv("BHYDRO_LOOK_DEBUG")) writePng(im, "/tmp/rl/calm.png");
}

// The harbour boat in calm water, the sun low ahead (elevation 30 degrees, from +x): the cabin
// and its roof (up to 1.2 m above the after deck, aft edge at x = -2.6 m) shade the after deck.
TEST(RenderLook, ShadowsDarkenTheDeckUnderTheWheelhouse) {
  const SceneDef scene = parseScene(R"({
    "waves": {"type": "calm"}, "dt": 0.01,
    "bodies": [{"name": "boat", "mesh": "meshes/harbour_boat.obj", "mass": 3580, "cg": [-0.49, 0, 0.05]}]
  })", "boat", BHYDRO_SOURCE_DIR);
  Simulation sim(scene);
  auto render = [&](bool shadows) {
    RenderSettings s;
    s.width = kW;
    s.height = kH;
    s.shadows = shadows;
    s.sun_elevation_deg = 30.0;
    s.sun_azimuth_deg = 0.0;
    const auto look = captureLook(sim);
  SceneRenderer renderer(look, s);
    const Camera cam = lookAt(Vec3(-9.0, -6.0, 6.0), Vec3(-1.5, 0.0, 1.0));
    return std::make_pair(renderer.render(captureFrame(sim, look), cam), cam);
  };
  // Named, not structured bindings: clang 14 (C++17) cannot capture those in the lambda below.
  const auto lit_and_camera = render(false);
  const Image& lit = lit_and_camera.first;
  const Camera& cam = lit_and_camera.second;
  const Image shaded = render(true).first;
  const Pose mesh = sim.hydro().bodies()[0]->meshPose();
  auto deck = [](double x) { return 0.85 + 0.45 * std::pow((x + 4.0) / 8.0, 2.5); };  // make_harbour_boat.py
  auto pixel_luminance = [&](const Image& im, double x, double y) {
    Eigen::Vector2d p;
    EXPECT_TRUE(cam.project(mesh.toWorld(Vec3(x, y, deck(x) + 0.005)), kW, kH, p));
    return luminance(im.at(int(p.x()), int(p.y())));
  };
  // After deck, in the cabin's shadow: at least 25% darker with shadows on.
  for (const double x : {-3.5, -3.1})
    for (const double y : {-0.3, 0.0, 0.3}) {
      const double off = pixel_luminance(lit, x, y), on = pixel_luminance(shaded, x, y);
      EXPECT_LT(on, 0.75 * off) << "deck at x = " << x << ", y = " << y;
      if (std::getenv("BHYDRO_LOOK_DEBUG")) std::printf("deck %.1f %.1f: %.1f -> %.1f\n", x, y, off, on);
    }
  // Fore deck, in the sun either way: the same within 3 levels.
  if (std::getenv("BHYDRO_LOOK_DEBUG")) {
    writePng(lit, "/tmp/rl/boat_lit.png");
    writePng(shaded, "/tmp/rl/boat_shaded.png");
  }
  for (const double y : {-0.2, 0.2})
    EXPECT_NEAR(pixel_luminance(shaded, 2.3, y), pixel_luminance(lit, 2.3, y), 3.0);
}

// The solids' colour read at two samples a pixel (RenderSettings::two_colour_reads) against one
// read per sample, at 4x multisampling: the boat seen against the pier's pilings, half in front
// of the water, half under it, so the pixels along the hull's waterline and its edges against the
// pilings mix samples of every kind. The two compositions are the same where a pixel's solid
// samples share one colour, or two in equal shares; stated bounds: a mean difference under 0.3 of
// 255 per channel and under 1 % of the pixels more than 8 levels apart (the harbour clip at
// t = 15 s: 0.03 and 0.16 %, docs/performance-render.md).
TEST(RenderLook, TwoColourReadsComposeTheSolidsAsEachSampleDoes) {
  const SceneDef scene = parseScene(R"({
    "waves": {"type": "regular", "amplitude": 0.3, "period": 4.0}, "dt": 0.01,
    "bodies": [{"name": "boat", "mesh": "meshes/harbour_boat.obj", "mass": 3580, "cg": [-0.49, 0, 0.05]}],
    "static": [{"name": "piling", "shape": "cylinder", "radius": 0.25, "height": 6.0, "position": [2.0, 2.5, 0.0]},
               {"name": "piling2", "shape": "cylinder", "radius": 0.25, "height": 6.0, "position": [-1.5, 2.7, 0.0]}]
  })", "boat", BHYDRO_SOURCE_DIR);
  Simulation sim(scene);
  const auto look = captureLook(sim);
  const Camera cam = lookAt(Vec3(-4.0, -9.0, 3.0), Vec3(0.5, 1.0, 0.3));
  auto render = [&](bool two_reads) {
    RenderSettings s;
    s.width = kW;
    s.height = kH;
    s.samples = 4;
    s.two_colour_reads = two_reads;
    SceneRenderer renderer(look, s);
    return renderer.render(captureFrame(sim, look), cam);
  };
  const Image each = render(false), two = render(true);
  double sum = 0.0;
  int far_apart = 0, differ = 0;
  for (std::size_t i = 0; i < each.rgb.size(); i += 3) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(each.rgb[i + c]) - int(two.rgb[i + c]));
      sum += d;
      worst = std::max(worst, d);
    }
    far_apart += worst > 8;
    differ += worst > 0;
  }
  const double pixels = double(each.rgb.size() / 3);
  EXPECT_LT(sum / double(each.rgb.size()), 0.3);
  EXPECT_LT(far_apart / pixels, 0.01);
  // Not vacuous: the scene has pixels whose samples mix (edges), where the two may differ.
  EXPECT_GT(differ, 0);
  if (std::getenv("BHYDRO_LOOK_DEBUG")) {
    std::printf("mean %.3f, over 8: %d, differ: %d of %.0f\n", sum / double(each.rgb.size()), far_apart, differ, pixels);
    writePng(each, "/tmp/rl/reads_each.png");
    writePng(two, "/tmp/rl/reads_two.png");
  }
}

TEST(RenderLook, QualityNamesAreStrict) {
  EXPECT_EQ(parseRenderQuality("low", "--quality"), RenderQuality::kLow);
  EXPECT_EQ(parseRenderQuality("medium", "--quality"), RenderQuality::kMedium);
  EXPECT_EQ(parseRenderQuality("high", "--quality"), RenderQuality::kHigh);
  try {
    parseRenderQuality("ultra", "--quality");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--quality"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'ultra'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bhydro::render
