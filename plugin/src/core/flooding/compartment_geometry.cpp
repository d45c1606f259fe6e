// Compartment water geometry (bhydro/compartment_geometry.h; docs/theory-flooding.md).
#include "bhydro/compartment_geometry.h"

#include <algorithm>
#include <cmath>

namespace bhydro {
namespace {

// Adds one flat piece (a, b, c), coordinates relative to (r0_x, r0_y, level), to the integrals.
inline void addPiece(const Vec3& a, const Vec3& b, const Vec3& c, bool want_moment, ClippedWater& w) {
  const Vec3 s = 0.5 * (b - a).cross(c - a);
  w.volume += s.z() * (a.z() + b.z() + c.z()) * (1.0 / 3.0);
  w.free_surface_area -= s.z();
  if (want_moment) {
    // Edge-midpoint rule: exact for the quadratic integrands (x - r0)^2 / 2.
    const Vec3 m0 = 0.5 * (a + b), m1 = 0.5 * (b + c), m2 = 0.5 * (c + a);
    const Vec3 sq = 0.5 * (m0.cwiseProduct(m0) + m1.cwiseProduct(m1) + m2.cwiseProduct(m2));
    w.first_moment += (1.0 / 3.0) * s.cwiseProduct(sq);
  }
}

}  // namespace

ClippedWater clipBelowLevel(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& triangles,
                            double level, bool want_moment, const Vec3& reference) {
  ClippedWater w;
  const Vec3 origin(reference.x(), reference.y(), level);
  for (const auto& t : triangles) {
    const Vec3 p[3] = {vertices[t[0]] - origin, vertices[t[1]] - origin, vertices[t[2]] - origin};
    const bool below[3] = {p[0].z() < 0.0, p[1].z() < 0.0, p[2].z() < 0.0};
    const int n_below = below[0] + below[1] + below[2];
    if (n_below == 0) continue;
    if (n_below == 3) {
      addPiece(p[0], p[1], p[2], want_moment, w);
      continue;
    }
    // The polygon below the plane, in the triangle's (outward) order: 3 or 4 points.
    Vec3 q[4];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if (below[i]) q[n++] = p[i];
      if (below[i] != below[j]) {
        const double s = p[i].z() / (p[i].z() - p[j].z());
        q[n] = p[i] + s * (p[j] - p[i]);
        q[n].z() = 0.0;  // exactly on the plane
        ++n;
      }
    }
    addPiece(q[0], q[1], q[2], want_moment, w);
    if (n == 4) addPiece(q[0], q[2], q[3], want_moment, w);
  }
  if (want_moment) w.first_moment.z() += (level - reference.z()) * w.volume;  // about reference, not level
  return w;
}

LevelSolution solveLevelForVolume(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& triangles,
                                  double water_volume, double permeability, double total_volume, double guess,
                                  const Vec3& reference) {
  LevelSolution out;
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (const auto& v : vertices) {
    z_min = std::min(z_min, v.z());
    z_max = std::max(z_max, v.z());
  }
  const double capacity = permeability * total_volume;
  if (!(water_volume > 0.0) || !(capacity > 0.0) || vertices.empty()) {
    out.level = vertices.empty() ? 0.0 : z_min;
    return out;
  }
  if (water_volume >= capacity) {
    out.level = z_max;
    out.water = clipBelowLevel(vertices, triangles, z_max + 1e-9 * (z_max - z_min + 1.0), true, reference);
    out.evaluations = 1;
    return out;
  }
  const double tolerance = 1e-12 * std::max(water_volume, 1e-6 * capacity);
  const double height = z_max - z_min;
  double lo = z_min, hi = z_max;
  double level = std::clamp(guess, z_min, z_max);
  if (!(level > lo && level < hi)) level = lo + (water_volume / capacity) * height;  // wall-sided estimate
  for (int iteration = 0; iteration < 200; ++iteration) {
    out.water = clipBelowLevel(vertices, triangles, level, true, reference);
    ++out.evaluations;
    const double f = permeability * out.water.volume - water_volume;
    if (std::abs(f) <= tolerance) break;
    (f < 0.0 ? lo : hi) = level;
    if (hi - lo <= 1e-13 * height) break;
    const double slope = permeability * out.water.free_surface_area;
    double next = slope > 0.0 ? level - f / slope : lo - 1.0;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    level = next;
  }
  out.level = level;
  return out;
}

double windingNumber(const TriangleMesh& mesh, const Vec3& p) {
  // tan(Omega / 2) = a . (b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|)
  // (Van Oosterom & Strackee, IEEE Trans. Biomed. Eng. 30, 1983).
  double omega = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - p, b = mesh.vertices[t[1]] - p, c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * kPi);
}

namespace {

// Closest point to p on triangle (a, b, c): Ericson, Real-Time Collision Detection, sec. 5.1.5.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

double distanceToSurface(const TriangleMesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    best = std::min(best, (p - closestPointOnTriangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])).norm());
  return best;
}

bool insideOrOnSurface(const TriangleMesh& mesh, const Vec3& p, double tolerance) {
  return distanceToSurface(mesh, p) <= tolerance || windingNumber(mesh, p) > 0.5;
}

bool surfacesCross(const TriangleMesh& a, const TriangleMesh& b, double tolerance) {
  for (const auto& ta : a.triangles) {
    for (int e = 0; e < 3; ++e) {
      if (ta[e] > ta[(e + 1) % 3]) continue;  // each shared edge once (it appears in both directions)
      const Vec3& p = a.vertices[ta[e]];
      const Vec3& q = a.vertices[ta[(e + 1) % 3]];
      for (const auto& tb : b.triangles) {
        const Vec3& v0 = b.vertices[tb[0]];
        const Vec3& v1 = b.vertices[tb[1]];
        const Vec3& v2 = b.vertices[tb[2]];
        Vec3 n = (v1 - v0).cross(v2 - v0);
        const double len = n.norm();
        if (!(len > 0.0)) continue;
        n /= len;
        const double d0 = n.dot(p - v0), d1 = n.dot(q - v0);
        if (!((d0 > tolerance && d1 < -tolerance) || (d0 < -tolerance && d1 > tolerance))) continue;
        const Vec3 x = p + (d0 / (d0 - d1)) * (q - p);
        bool inside = true;
        const Vec3* v[3] = {&v0, &v1, &v2};
        for (int i = 0; i < 3 && inside; ++i) {
          const Vec3 edge = *v[(i + 1) % 3] - *v[i];
          inside = edge.cross(x - *v[i]).dot(n) / edge.norm() > tolerance;
        }
        if (inside) return true;
      }
    }
  }
  return false;
}

}  // namespace bhydro
