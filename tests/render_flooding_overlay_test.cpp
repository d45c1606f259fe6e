// Drawing flooding (render/src/flooding_overlay.cpp, scene_renderer.cpp): a frame of a box whose
// compartment holds water differs, in the region of the compartment, from the same frame with
// the compartment empty, and the water adds blue there; outside that region the frames agree.
// An open hole is drawn as a dark disc.
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/scene.h"
#include "bhydro_render/camera.h"
#include "bhydro_render/scene_renderer.h"
#include "bhydro_render_capture/frame_capture.h"

namespace bhydro::render {
namespace {

constexpr int kW = 200, kH = 150;

// A 4 m x 2 m x 2 m grey box at 1 m draft in calm water; its compartment is the box's aft half
// (x < 0) with `water` m^3 in it, and an orifice to the sea at `hole_opens_at`.
SceneDef compartmentScene(double water, double hole_opens_at = 1e9) {
  const std::string text = R"({
    "waves": {"type": "calm"},
    "dt": 0.01,
    "bodies": [{"name": "box", "mesh": {"generator": "box", "length": 4, "beam": 2, "draft": 1.0, "freeboard": 1.0},
                "mass": 8200, "color": [0.6, 0.6, 0.6], "dofs": [],
                "compartments": [{"name": "aft", "box": {"min": [-1.9, -0.9, -0.9], "max": [-0.1, 0.9, 0.9]},
                                  "water_volume": )" + std::to_string(water) + R"(}],
                "openings": [{"name": "hole", "from": "aft", "to": "sea", "position": [-1.0, -0.9, 0.5],
                              "area": 0.05, "opens_at": )" + std::to_string(hole_opens_at) + R"(}]}]
  })";
  return parseScene(text, "test", ".");
}

Camera sideCamera() {
  Camera c;
  c.eye = Vec3(0.0, -9.0, 2.0);
  c.target = Vec3(0.0, 0.0, 0.0);
  return c;
}

struct Region {
  int x0, y0, x1, y1;
};
// The screen box of the compartment's corners, shrunk by 2 pixels.
Region compartmentRegion(const Camera& cam) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (double x : {-1.9, -0.1})
    for (double y : {-0.9, 0.9})
      for (double z : {-0.9, 0.9}) {
        Eigen::Vector2d p;
        EXPECT_TRUE(cam.project(Vec3(x, y, z), kW, kH, p));
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
      }
  return {int(x0) + 2, int(y0) + 2, int(x1) - 2, int(y1) - 2};
}

struct Difference {
  double inside_blue = 0.0;   // mean of blue - red change inside the region
  double inside_abs = 0.0;    // mean absolute change inside
  double outside_abs = 0.0;   // mean absolute change outside, beyond a 3-pixel margin
};

Difference compare(const Image& a, const Image& b, const Region& r) {
  Difference d;
  int n_in = 0, n_out = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Rgb p = a.at(x, y), q = b.at(x, y);
      const double change = std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
      if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) {
        d.inside_abs += change;
        d.inside_blue += (double(q.b) - q.r) - (double(p.b) - p.r);
        ++n_in;
      } else if (x < r.x0 - 3 || x >= r.x1 + 3 || y < r.y0 - 3 || y >= r.y1 + 3) {
        d.outside_abs += change;
        ++n_out;
      }
    }
  d.inside_abs /= std::max(n_in, 1);
  d.inside_blue /= std::max(n_in, 1);
  d.outside_abs /= std::max(n_out, 1);
  return d;
}

Image frame(const SceneDef& scene, const Camera& cam) {
  Simulation sim(scene);
  sim.step();
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  const auto look = captureLook(sim);
  SceneRenderer renderer(look, s);
  return renderer.render(captureFrame(sim, look), cam);
}

TEST(RenderFloodingOverlay, CompartmentWaterShowsWhereTheCompartmentIs) {
  const Camera cam = sideCamera();
  const Region r = compartmentRegion(cam);
  ASSERT_GT(r.x1 - r.x0, 10);
  ASSERT_GT(r.y1 - r.y0, 10);
  // Half full: 0.5 x 1.8 x 1.8 x 1.8 m^3.
  const Image empty = frame(compartmentScene(0.0), cam);
  const Image flooded = frame(compartmentScene(0.5 * 1.8 * 1.8 * 1.8), cam);
  const Difference d = compare(empty, flooded, r);
  EXPECT_GT(d.inside_abs, 30.0) << d.inside_abs;      // clearly visible (sum of |dR|+|dG|+|dB|)
  EXPECT_GT(d.inside_blue, 10.0) << d.inside_blue;    // and bluer
  EXPECT_LT(d.outside_abs, 1.0) << d.outside_abs;     // the rest of the frame unchanged
}

TEST(RenderFloodingOverlay, OpenHoleIsADarkDisc) {
  const Camera cam = sideCamera();
  const Image closed = frame(compartmentScene(0.0), cam);
  const Image open = frame(compartmentScene(0.0, 0.0), cam);
  Eigen::Vector2d p;
  ASSERT_TRUE(cam.project(Vec3(-1.0, -1.0, 0.5), kW, kH, p));
  const Rgb before = closed.at(int(p.x()), int(p.y())), after = open.at(int(p.x()), int(p.y()));
  // Near black (the disc's colour 0.01 is 25 of 255 after the display transfer, plus a little
  // fog), on a lit grey hull side at least three times brighter.
  const int dark = after.r + after.g + after.b, lit = before.r + before.g + before.b;
  EXPECT_LT(dark, 100) << int(after.r) << " " << int(after.g) << " " << int(after.b);
  EXPECT_GT(lit, 3 * dark) << lit;
}

}  // namespace
}  // namespace bhydro::render
