// The sea surface as a triangle grid displaced on the CPU from the simulation's own WaveField
// (one elevations() batch a frame), so that the picture shows exactly the waves the bodies feel.
//
// A projected grid (Johanson 2004): the grid is regular on the screen, each vertex placed where
// its view ray meets the calm plane z = 0, then lifted to the wave elevation there. Every
// triangle covers a few pixels, near or far, which is what a software rasteriser (llvmpipe,
// whose triangle setup runs on one thread) needs. The grid overshoots the screen a little so that
// displaced crests and troughs never uncover its edges; rays above the horizon end on the horizon
// ring. Far away, where vertices lie further apart than the short waves, the displacement fades
// out (a level of detail of the same waves, not another wave model).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "bhydro/waves.h"
#include "bhydro_render/wave_foam.h"

namespace bhydro::render {

class OceanSurface {
 public:
  // columns x rows grid vertices (>= 8 each); horizon: distance of the horizon ring, m.
  OceanSurface(int columns, int rows, double horizon);

  // Re-samples the surface at time t for a camera at `eye` with inverse view-projection
  // `inv_view_proj` (OpenGL clip space). With `foam`, each vertex also gets its foam (hull and
  // wake foam, and crest foam from the waves' Jacobian when `crest_foam`); without, 0.
  void update(const WaveField& waves, double t, const Vec3& eye, const Eigen::Matrix4d& inv_view_proj,
              const FoamField* foam = nullptr, bool crest_foam = true);

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  // x, y, z, nx, ny, nz, foam per vertex (float, world axes; foam in [0, 1]).
  static constexpr int kFloatsPerVertex = 7;
  const std::vector<float>& vertices() const { return vertices_; }
  const std::vector<unsigned>& indices() const { return indices_; }
  // Rows the last update() filled (from the bottom of the screen up to the first row wholly on
  // the horizon ring; the rows above are left as they were and not drawn), the floats of their
  // vertices, and the indices of their triangles (a prefix of indices()).
  int rowsUsed() const { return rows_used_; }
  std::size_t usedVertexFloats() const { return std::size_t(rows_used_) * columns_ * kFloatsPerVertex; }
  std::size_t usedIndexCount() const { return std::size_t(rows_used_ - 1) * (columns_ - 1) * 6; }
  // Distance beyond which the displacement fades (m) and where it is gone.
  static constexpr double kFadeStart = 350.0;
  static constexpr double kFadeEnd = 900.0;

 private:
  int columns_, rows_;
  int rows_used_;
  double horizon_;
  std::vector<double> x_, y_, eta_, fade_, jacobian_;
  std::vector<float> foam_;
  std::vector<float> vertices_;
  std::vector<unsigned> indices_;
};

}  // namespace bhydro::render
