// FloodingDef::validate (bhydro/flooding.h): every definition error a scene can make, reported
// with the field that holds it and its value.
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "bhydro/compartment_geometry.h"
#include "bhydro/error.h"
#include "bhydro/flooding.h"

namespace bhydro {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string vec(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

double diagonal(const TriangleMesh& mesh) {
  Vec3 lo, hi;
  mesh.boundingBox(lo, hi);
  return (hi - lo).norm();
}

// A closed, consistently oriented surface uses every directed edge exactly once and its reverse once.
bool isClosed(const TriangleMesh& mesh, std::string& why) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (count != 1 || back != 1) {
      why = "edge between vertices " + std::to_string(edge.first) + " " + vec(mesh.vertices[edge.first]) + " and " +
            std::to_string(edge.second) + " " + vec(mesh.vertices[edge.second]) +
            (back == 0 ? " is open (used by one triangle only)" : " is not shared by exactly two consistently oriented triangles");
      return false;
    }
  }
  return true;
}

Vec3 volumeCentroid(const TriangleMesh& mesh) {
  // int x dV = sum over triangles of (S . c) ... by the divergence theorem with F = x^2/2 e_x etc.
  Vec3 moment = Vec3::Zero();
  double volume = 0.0;
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
    const auto& t = mesh.triangles[i];
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const double v6 = a.dot(b.cross(c));  // 6 x the signed volume of the tetrahedron (0, a, b, c)
    volume += v6;
    moment += v6 * (a + b + c) / 4.0;
  }
  return volume != 0.0 ? Vec3(moment / volume) : Vec3::Zero();
}

}  // namespace

void FloodingDef::validate(const TriangleMesh& hull, const std::string& source) const {
  const std::string prefix = source.empty() ? std::string() : source + ".";
  const auto fail = [&](const std::string& field, const std::string& what) { throw Error(prefix + field + " " + what); };
  const double hull_tolerance = 1e-4 * diagonal(hull) + 1e-9;

  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < compartments.size(); ++i) {
    const CompartmentDef& c = compartments[i];
    const std::string field = "compartments[" + std::to_string(i) + "]";
    if (c.name.empty()) fail(field + ".name", "must not be empty");
    if (c.name == "sea") fail(field + ".name", "must not be \"sea\" (the name of the outside)");
    if (!index.emplace(c.name, i).second) fail(field + ".name", "'" + c.name + "' is used by two compartments");
    if (c.mesh.triangles.empty()) fail(field + ".mesh", "has no triangles");
    std::string why;
    if (!isClosed(c.mesh, why)) fail(field + ".mesh", "(" + c.mesh.name + ") must be a closed surface: its " + why);
    const double volume = c.mesh.signedVolume();
    if (!(volume > 0.0)) fail(field + ".mesh", "(" + c.mesh.name + ") must enclose a positive volume with outward normals, got " + num(volume) + " m^3");
    if (!(c.permeability >= 0.0 && c.permeability <= 1.0)) fail(field + ".permeability", "must be in [0, 1], got " + num(c.permeability));
    if (!(c.water_volume >= 0.0)) fail(field + ".water_volume", "must be >= 0, got " + num(c.water_volume) + " m^3");
    const double capacity = c.permeability * volume;
    if (c.water_volume > capacity * (1.0 + 1e-12))
      fail(field + ".water_volume", "is " + num(c.water_volume) + " m^3, more than fits (permeability x volume = " + num(capacity) + " m^3)");
    if (!c.vented && !(c.air_pressure > 0.0)) fail(field + ".air_pressure", "must be positive, got " + num(c.air_pressure) + " Pa");
    for (const Vec3& v : c.mesh.vertices)
      if (!insideOrOnSurface(hull, v, hull_tolerance))
        fail(field + ".mesh", "(" + c.mesh.name + ") sticks out of the hull: vertex " + vec(v) + " is outside it");
    if (surfacesCross(c.mesh, hull, hull_tolerance))
      fail(field + ".mesh", "(" + c.mesh.name + ") sticks out of the hull: its surface cuts through the hull's");
  }
  // Overlaps: surfaces cutting through each other, one's vertex or interior point strictly inside
  // the other, or a lattice point strictly inside both.
  for (std::size_t i = 0; i < compartments.size(); ++i)
    for (std::size_t j = i + 1; j < compartments.size(); ++j) {
      const TriangleMesh& a = compartments[i].mesh;
      const TriangleMesh& b = compartments[j].mesh;
      const double tol = 1e-6 * std::min(diagonal(a), diagonal(b)) + 1e-12;
      const auto strictly_inside = [&](const TriangleMesh& m, const Vec3& p) {
        return windingNumber(m, p) > 0.5 && distanceToSurface(m, p) > tol;
      };
      bool overlap = surfacesCross(a, b, tol) || surfacesCross(b, a, tol) ||
                     strictly_inside(b, volumeCentroid(a)) || strictly_inside(a, volumeCentroid(b));
      for (std::size_t k = 0; k < a.vertices.size() && !overlap; ++k) overlap = strictly_inside(b, a.vertices[k]);
      for (std::size_t k = 0; k < b.vertices.size() && !overlap; ++k) overlap = strictly_inside(a, b.vertices[k]);
      // Faces that coincide hide an overlap from the tests above (two boxes sharing their sides):
      // probe a 6 x 6 x 6 lattice, offset off any round fraction, in the common bounding box.
      Vec3 lo_a, hi_a, lo_b, hi_b;
      a.boundingBox(lo_a, hi_a);
      b.boundingBox(lo_b, hi_b);
      const Vec3 lo = lo_a.cwiseMax(lo_b), hi = hi_a.cwiseMin(hi_b);
      if (((hi - lo).array() > tol).all())
        for (int n = 0; n < 216 && !overlap; ++n) {
          const Vec3 f((n % 6 + 0.3819660113) / 6.0, ((n / 6) % 6 + 0.6180339887) / 6.0, (n / 36 + 0.4142135624) / 6.0);
          const Vec3 p = lo + f.cwiseProduct(hi - lo);
          overlap = strictly_inside(a, p) && strictly_inside(b, p);
        }
      if (overlap)
        fail("compartments[" + std::to_string(j) + "]", "'" + compartments[j].name + "' overlaps compartments[" + std::to_string(i) +
                                                              "] '" + compartments[i].name + "' (compartments may touch, not overlap)");
    }

  std::set<std::string> opening_names;
  const auto check_side = [&](const std::string& field, const std::string& name, bool sea_allowed) -> const CompartmentDef* {
    if (sea_allowed && name == "sea") return nullptr;
    const auto it = index.find(name);
    if (it == index.end()) {
      std::string known;
      for (const auto& [n, k] : index) known += (known.empty() ? "" : ", ") + n;
      fail(field, "names an unknown compartment '" + name + "' (known: " + (known.empty() ? "none" : known) +
                      (sea_allowed ? ", or \"sea\")" : ")"));
    }
    return &compartments[it->second];
  };
  const auto check_point = [&](const std::string& field, const Vec3& p, const CompartmentDef* c) {
    if (!c) return;
    const double tol = 1e-3 * diagonal(c->mesh) + 1e-9;
    if (!insideOrOnSurface(c->mesh, p, tol))
      fail(field, "is " + vec(p) + ", outside compartment '" + c->name + "' (by " + num(distanceToSurface(c->mesh, p)) + " m)");
  };
  const auto check_common = [&](const std::string& field, const std::string& name, const std::string& from,
                                const std::string& to, double cd) {
    if (name.empty()) fail(field + ".name", "must not be empty");
    if (!opening_names.insert(name).second) fail(field + ".name", "'" + name + "' is used by two openings or edges");
    if (to == from) fail(field + ".to", "is '" + to + "', the same compartment as \"from\"");
    if (!(cd > 0.0 && cd <= 1.0)) fail(field + ".discharge_coefficient", "must be in (0, 1], got " + num(cd));
  };
  for (std::size_t i = 0; i < openings.size(); ++i) {
    const OpeningDef& o = openings[i];
    const std::string field = "openings[" + std::to_string(i) + "]";
    const CompartmentDef* from = check_side(field + ".from", o.from, false);
    const CompartmentDef* to = check_side(field + ".to", o.to, true);
    check_common(field, o.name, o.from, o.to, o.discharge_coefficient);
    if (!(o.area > 0.0)) fail(field + ".area", "must be positive, got " + num(o.area) + " m^2");
    if (!(o.height >= 0.0)) fail(field + ".height", "must be >= 0, got " + num(o.height) + " m");
    if (!(o.opens_at < o.closes_at))
      fail(field + ".closes_at", "is " + num(o.closes_at) + " s, not after opens_at = " + num(o.opens_at) + " s");
    if (!o.position.allFinite()) fail(field + ".position", "must be finite, got " + vec(o.position));
    check_point(field + ".position", o.position, from);
    check_point(field + ".position", o.position, to);
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const WeirEdgeDef& e = edges[i];
    const std::string field = "edges[" + std::to_string(i) + "]";
    const CompartmentDef* from = check_side(field + ".from", e.from, false);
    const CompartmentDef* to = check_side(field + ".to", e.to, true);
    check_common(field, e.name, e.from, e.to, e.discharge_coefficient);
    if (!((e.b - e.a).norm() > 0.0)) fail(field + ".b", "is " + vec(e.b) + ", the same point as a: an edge needs a length");
    check_point(field + ".a", e.a, from);
    check_point(field + ".b", e.b, from);
    check_point(field + ".a", e.a, to);
    check_point(field + ".b", e.b, to);
  }
  if (damage.enabled) {
    if (!(damage.impulse_threshold > 0.0)) fail("damage.impulse_threshold", "must be positive, got " + num(damage.impulse_threshold) + " N s");
    if (!(damage.hole_area > 0.0)) fail("damage.hole_area", "must be positive, got " + num(damage.hole_area) + " m^2");
    if (!(damage.discharge_coefficient > 0.0 && damage.discharge_coefficient <= 1.0))
      fail("damage.discharge_coefficient", "must be in (0, 1], got " + num(damage.discharge_coefficient));
    if (compartments.empty()) fail("damage", "needs compartments for the holes to flood");
  }
}

}  // namespace bhydro
