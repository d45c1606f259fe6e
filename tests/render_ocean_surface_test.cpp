// The projected sea grid (render/src/ocean_surface.cpp): rows stop at the first row wholly on
// the horizon ring, where the rows above would add only triangles without area.
#include <gtest/gtest.h>

#include <cmath>

#include "../render/src/ocean_surface.h"
#include "bhydro_render/camera.h"

namespace bhydro::render {
namespace {

constexpr double kHorizon = 4000.0;

Eigen::Matrix4d inverseViewProjection(const Camera& camera) {
  return (camera.projection(16.0 / 9.0) * camera.view()).cast<double>().inverse();
}

double horizontalReach(const OceanSurface& sea, int row, int column, const Vec3& eye) {
  const float* v = &sea.vertices()[(std::size_t(row) * sea.columns() + column) * OceanSurface::kFloatsPerVertex];
  return std::hypot(v[0] - eye.x(), v[1] - eye.y());
}

TEST(RenderOceanSurface, RowsStopAtTheHorizonRing) {
  WaveField waves;  // calm: the grid's placement alone
  OceanSurface sea(106, 68, kHorizon);
  Camera level;  // looking about 10 degrees down: the top third of the screen is sky
  level.eye = Vec3(-30.0, -10.0, 6.0);
  level.target = Vec3(0.0, 0.0, 0.0);
  sea.update(waves, 0.0, level.eye, inverseViewProjection(level));
  const int used = sea.rowsUsed();
  EXPECT_LT(used, sea.rows() * 9 / 10);
  EXPECT_GT(used, sea.rows() / 3);
  EXPECT_EQ(sea.usedIndexCount(), std::size_t(used - 1) * (sea.columns() - 1) * 6);
  // The top row used lies wholly on the ring; the one below it does not.
  int below_on_ring = 0;
  for (int i = 0; i < sea.columns(); ++i) {
    EXPECT_NEAR(horizontalReach(sea, used - 1, i, level.eye), kHorizon, 1e-3 * kHorizon) << "column " << i;
    if (std::abs(horizontalReach(sea, used - 2, i, level.eye) - kHorizon) < 1e-3 * kHorizon) ++below_on_ring;
  }
  EXPECT_LT(below_on_ring, sea.columns());

  // Looking steeply down, every row meets the water within the ring: all are used.
  Camera down;
  down.eye = Vec3(0.0, -5.0, 40.0);
  down.target = Vec3(0.0, 0.0, 0.0);
  sea.update(waves, 0.0, down.eye, inverseViewProjection(down));
  EXPECT_EQ(sea.rowsUsed(), sea.rows());
  EXPECT_EQ(sea.usedIndexCount(), sea.indices().size());
}

}  // namespace
}  // namespace bhydro::render
