#include "ocean_surface.h"

#include <algorithm>
#include <cmath>

#include "bhydro/error.h"

namespace bhydro::render {

OceanSurface::OceanSurface(int columns, int rows, double horizon)
    : columns_(columns), rows_(rows), rows_used_(rows), horizon_(horizon) {
  if (columns < 8 || rows < 8) throw Error("ocean grid needs at least 8 x 8 vertices");
  const std::size_t count = std::size_t(columns) * rows;
  x_.resize(count);
  y_.resize(count);
  eta_.resize(count);
  fade_.resize(count);
  vertices_.resize(count * kFloatsPerVertex);
  jacobian_.resize(count);
  foam_.resize(count);
  for (int j = 0; j + 1 < rows; ++j)
    for (int i = 0; i + 1 < columns; ++i) {
      const unsigned a = j * columns + i, b = a + 1, c = a + columns, d = c + 1;
      indices_.insert(indices_.end(), {a, b, d, a, d, c});
    }
}

void OceanSurface::update(const WaveField& waves, double t, const Vec3& eye, const Eigen::Matrix4d& inv,
                          const FoamField* foam, bool crest_foam) {
  // Screen overshoot: 12% at the sides and bottom, so that a crest near the edge still covers it.
  const double margin = 0.12;
  const double h = std::max(eye.z(), 0.2);
  // Rows from the bottom of the screen up, until a row lies wholly on the horizon ring: every
  // row above it would too (its rays rise further), and the triangles between two such rows have
  // no area. A camera looking level leaves a third of the screen's rows above the horizon.
  rows_used_ = rows_;
  for (int j = 0; j < rows_; ++j) {
    const double v = -1.0 - margin + (2.0 + margin) * j / (rows_ - 1);  // bottom .. top of screen
    bool on_ring = true;
    for (int i = 0; i < columns_; ++i) {
      const double u = -1.0 - margin + (2.0 + 2.0 * margin) * i / (columns_ - 1);
      const Eigen::Vector4d a = inv * Eigen::Vector4d(u, v, -1.0, 1.0), b = inv * Eigen::Vector4d(u, v, 1.0, 1.0);
      const Vec3 d = (b.head<3>() / b.w() - a.head<3>() / a.w()).normalized();
      // Meet z = 0 at s = h / -d.z; rays at or above the horizon end on the horizon ring.
      Eigen::Vector2d horizontal(d.x(), d.y());
      if (horizontal.norm() < 1e-9) horizontal = Eigen::Vector2d(1, 0);
      double reach = d.z() < -1e-6 ? h / -d.z() * horizontal.norm() : horizon_;
      if (reach < horizon_) on_ring = false;
      reach = std::min(reach, horizon_);
      const Eigen::Vector2d p = Eigen::Vector2d(eye.x(), eye.y()) + reach * horizontal.normalized();
      const std::size_t k = std::size_t(j) * columns_ + i;
      x_[k] = p.x();
      y_[k] = p.y();
      fade_[k] = std::clamp((kFadeEnd - reach) / (kFadeEnd - kFadeStart), 0.0, 1.0);
    }
    if (on_ring) {
      rows_used_ = std::max(j + 1, 2);
      break;
    }
  }
  const std::size_t count = std::size_t(rows_used_) * columns_;
  waves.elevations(x_.data(), y_.data(), count, t, eta_.data());
  for (std::size_t k = 0; k < count; ++k) eta_[k] *= fade_[k];
  if (foam) {
    if (crest_foam) {
      surfaceJacobians(waves, t, x_.data(), y_.data(), count, jacobian_.data());
      // The far field's waves fade out (above), and so does their foam.
      for (std::size_t k = 0; k < count; ++k) jacobian_[k] = 1.0 + (jacobian_[k] - 1.0) * fade_[k];
    }
    foam->evaluate(x_.data(), y_.data(), eta_.data(), crest_foam ? jacobian_.data() : nullptr, count, t,
                   foam_.data());
  } else {
    std::fill(foam_.begin(), foam_.end(), 0.0f);
  }
  for (int j = 0; j < rows_used_; ++j)
    for (int i = 0; i < columns_; ++i) {
      const std::size_t k = std::size_t(j) * columns_ + i;
      // Normal from the neighbours (one-sided at the edges; the top row's upper neighbours would
      // lie on the same ring points, so one-sided there is what they gave).
      const std::size_t l = i > 0 ? k - 1 : k, r = i + 1 < columns_ ? k + 1 : k;
      const std::size_t dn = j > 0 ? k - columns_ : k, up = j + 1 < rows_used_ ? k + columns_ : k;
      const Vec3 ex(x_[r] - x_[l], y_[r] - y_[l], eta_[r] - eta_[l]);
      const Vec3 ey(x_[up] - x_[dn], y_[up] - y_[dn], eta_[up] - eta_[dn]);
      Vec3 n = ex.cross(ey);
      if (n.z() < 0) n = -n;
      n = n.norm() > 1e-12 ? Vec3(n.normalized()) : Vec3::UnitZ();
      float* out = &vertices_[k * kFloatsPerVertex];
      out[0] = float(x_[k]);
      out[1] = float(y_[k]);
      out[2] = float(eta_[k]);
      out[3] = float(n.x());
      out[4] = float(n.y());
      out[5] = float(n.z());
      out[6] = foam_[k];
    }
}

}  // namespace bhydro::render
