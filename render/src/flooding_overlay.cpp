#include "flooding_overlay.h"

#include <algorithm>
#include <cmath>

#include "bhydro/hydro_world.h"

namespace bhydro::render {

TriangleMesh compartmentWaterMesh(const Simulation& sim) {
  TriangleMesh all;
  for (const auto& body : sim.hydro().bodies()) {
    const auto* flooding = body->findForceModel<FloodingModel>();
    if (!flooding) continue;
    const Pose pose = body->state().pose;
    for (std::size_t i = 0; i < flooding->compartmentCount(); ++i) {
      if (!(flooding->compartment(i).volume > 0.0)) continue;
      const TriangleMesh w = flooding->waterMesh(i, pose);
      const int base = static_cast<int>(all.vertices.size());
      all.vertices.insert(all.vertices.end(), w.vertices.begin(), w.vertices.end());
      for (const auto& t : w.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
  }
  return all;
}

std::vector<HoleMarker> openHoles(const Simulation& sim) {
  std::vector<HoleMarker> holes;
  const auto& bodies = sim.hydro().bodies();
  const double t = sim.time();
  auto add = [&](const FloatingBody& body, const Vec3& point_mesh, double area) {
    holes.push_back({body.meshPose().toWorld(point_mesh), std::sqrt(std::max(area, 0.0) / kPi)});
  };
  for (std::size_t i = 0; i < bodies.size() && i < sim.scene().bodies.size(); ++i)
    for (const OpeningDef& o : sim.bodyDef(i).flooding.openings)
      if (o.to == "sea" && o.opens_at <= t && t < o.closes_at) add(*bodies[i], o.position, o.area);
  for (const DamageHole& h : sim.damageHoles())
    if (h.body < bodies.size()) add(*bodies[h.body], h.point_mesh, h.area);
  return holes;
}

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
