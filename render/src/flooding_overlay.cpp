#include "flooding_overlay.h"

#include <algorithm>
#include <cmath>


namespace bhydro::render {

TriangleMesh holeDiscs(const std::vector<HoleMarker>& holes, const Camera& camera, int image_height,
                       double min_pixels, double lift) {
  TriangleMesh discs;
  const int sides = 16;
  const double pixel_angle = 2.0 * std::tan(0.5 * camera.fov_y_deg * kPi / 180.0) / image_height;
  for (const HoleMarker& h : holes) {
    const Vec3 to_eye = camera.eye - h.position;
    const double distance = to_eye.norm();
    if (!(distance > 1e-6)) continue;
    const Vec3 n = to_eye / distance;
    // Two axes across the line of sight.
    const Vec3 u = (std::abs(n.z()) < 0.9 ? n.cross(Vec3::UnitZ()) : n.cross(Vec3::UnitX())).normalized();
    const Vec3 v = n.cross(u);
    const double r = std::max(h.radius, 0.5 * min_pixels * pixel_angle * distance);
    const Vec3 centre = h.position + n * std::min(lift, 0.5 * distance);
    const int base = static_cast<int>(discs.vertices.size());
    discs.vertices.push_back(centre);
    for (int k = 0; k < sides; ++k) {
      const double a = 2.0 * kPi * k / sides;
      discs.vertices.push_back(centre + r * (std::cos(a) * u + std::sin(a) * v));
    }
    for (int k = 0; k < sides; ++k) discs.triangles.push_back({base, base + 1 + k, base + 1 + (k + 1) % sides});
  }
  return discs;
}

}  // namespace bhydro::render
