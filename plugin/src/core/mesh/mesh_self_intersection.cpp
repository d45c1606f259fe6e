// Self-intersections of a triangle mesh: pairs of triangles that cross each other, found through
// a uniform grid of the bounding box so that 10^5 triangles take a fraction of a second.
#include <algorithm>
#include <array>
#include <cmath>

#include "bhydro/mesh.h"

namespace bhydro {
namespace {

// Moller & Trumbore (1997), "Fast, minimum storage ray-triangle intersection": the segment
// p + t (q - p), t in (0, 1), crosses the open triangle (a, b, c) at barycentric (u, v). The
// tolerance keeps contacts along shared edges and vertices (which are not crossings) out.
bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double eps) {
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) <= eps * d.norm() * e1.norm() * e2.norm()) return false;  // parallel or coplanar
  const double inv = 1.0 / det;
  const Vec3 s = p - a;
  const double u = inv * s.dot(h);
  if (u <= eps || u >= 1.0 - eps) return false;
  const Vec3 r = s.cross(e1);
  const double v = inv * d.dot(r);
  if (v <= eps || u + v >= 1.0 - eps) return false;
  const double t = inv * e2.dot(r);
  return t > eps && t < 1.0 - eps;
}

// Two triangles cross when an edge of one crosses the interior of the other. Triangles sharing
// an edge only meet along it; sharing one vertex, only the edges away from it can cross.
bool trianglesCross(const TriangleMesh& m, int i, int j, double eps) {
  const auto& ti = m.triangles[std::size_t(i)];
  const auto& tj = m.triangles[std::size_t(j)];
  int shared = 0;
  for (int a : ti)
    for (int b : tj) shared += a == b;
  if (shared >= 2) return false;
  auto edgesCross = [&](const std::array<int, 3>& s, const std::array<int, 3>& t) {
    const Vec3 &a = m.vertices[std::size_t(t[0])], &b = m.vertices[std::size_t(t[1])], &c = m.vertices[std::size_t(t[2])];
    for (int e = 0; e < 3; ++e) {
      const int p = s[e], q = s[(e + 1) % 3];
      if (shared == 1 && (std::find(t.begin(), t.end(), p) != t.end() || std::find(t.begin(), t.end(), q) != t.end()))
        continue;
      if (segmentCrossesTriangle(m.vertices[std::size_t(p)], m.vertices[std::size_t(q)], a, b, c, eps)) return true;
    }
    return false;
  };
  return edgesCross(ti, tj) || edgesCross(tj, ti);
}

}  // namespace

std::vector<std::pair<int, int>> findSelfIntersections(const TriangleMesh& mesh, std::size_t max_pairs) {
  std::vector<std::pair<int, int>> found;
  const std::size_t n = mesh.triangles.size();
  if (n < 2 || max_pairs == 0) return found;
  Vec3 lo, hi;
  mesh.boundingBox(lo, hi);
  const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(1e-12 * (hi - lo).norm() + 1e-300));
  // About one triangle per cell, at most 128 cells along an axis.
  const double cell = std::cbrt(extent.prod() / double(n));
  std::array<int, 3> dims;
  for (int k = 0; k < 3; ++k) dims[std::size_t(k)] = std::clamp(int(std::ceil(extent[k] / std::max(cell, 1e-300))), 1, 128);
  auto cellOf = [&](const Vec3& p, int k) {
    return std::clamp(int((p[k] - lo[k]) / extent[k] * dims[std::size_t(k)]), 0, dims[std::size_t(k)] - 1);
  };
  std::vector<Vec3> box_lo(n), box_hi(n);
  std::vector<std::array<int, 6>> range(n);
  std::vector<std::vector<int>> cells(std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]));
  auto index = [&](int x, int y, int z) { return (std::size_t(z) * std::size_t(dims[1]) + std::size_t(y)) * std::size_t(dims[0]) + std::size_t(x); };
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    box_lo[t] = mesh.vertices[std::size_t(tri[0])].cwiseMin(mesh.vertices[std::size_t(tri[1])]).cwiseMin(mesh.vertices[std::size_t(tri[2])]);
    box_hi[t] = mesh.vertices[std::size_t(tri[0])].cwiseMax(mesh.vertices[std::size_t(tri[1])]).cwiseMax(mesh.vertices[std::size_t(tri[2])]);
    auto& r = range[t];
    for (int k = 0; k < 3; ++k) {
      r[std::size_t(k)] = cellOf(box_lo[t], k);
      r[std::size_t(k + 3)] = cellOf(box_hi[t], k);
    }
    for (int z = r[2]; z <= r[5]; ++z)
      for (int y = r[1]; y <= r[4]; ++y)
        for (int x = r[0]; x <= r[3]; ++x) cells[index(x, y, z)].push_back(int(t));
  }
  const double eps = 1e-9;
  const double slack = 1e-12 * (hi - lo).norm();
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const auto& list = cells[index(x, y, z)];
        for (std::size_t a = 0; a < list.size(); ++a)
          for (std::size_t b = a + 1; b < list.size(); ++b) {
            const int i = std::min(list[a], list[b]), j = std::max(list[a], list[b]);
            const auto &ri = range[std::size_t(i)], &rj = range[std::size_t(j)];
            // Each pair is tested once, in the first cell the two share.
            if (x != std::max(ri[0], rj[0]) || y != std::max(ri[1], rj[1]) || z != std::max(ri[2], rj[2])) continue;
            if ((box_lo[std::size_t(i)].array() > box_hi[std::size_t(j)].array() + slack).any() ||
                (box_lo[std::size_t(j)].array() > box_hi[std::size_t(i)].array() + slack).any())
              continue;
            if (trianglesCross(mesh, i, j, eps)) {
              found.emplace_back(i, j);
              if (found.size() >= max_pairs) {
                std::sort(found.begin(), found.end());
                return found;
              }
            }
          }
      }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace bhydro
