#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/mesh.h"

namespace bhydro {
namespace {

std::string describe(const TriangleMesh& mesh) { return "mesh '" + mesh.name + "'"; }

// Merges vertices closer than `tol` (sweep over vertices sorted by x) and returns the number merged.
std::size_t weldVertices(TriangleMesh& mesh, double tol) {
  const std::size_t n = mesh.vertices.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return mesh.vertices[a].x() < mesh.vertices[b].x() || (mesh.vertices[a].x() == mesh.vertices[b].x() && a < b);
  });
  std::vector<int> representative(n, -1);
  for (std::size_t oi = 0; oi < n; ++oi) {
    const std::size_t i = order[oi];
    if (representative[i] >= 0) continue;
    representative[i] = static_cast<int>(i);
    for (std::size_t oj = oi + 1; oj < n; ++oj) {
      const std::size_t j = order[oj];
      if (mesh.vertices[j].x() - mesh.vertices[i].x() > tol) break;
      if (representative[j] < 0 && (mesh.vertices[j] - mesh.vertices[i]).norm() <= tol)
        representative[j] = static_cast<int>(i);
    }
  }
  // Compact: new index for every representative, in original order (deterministic).
  std::vector<int> new_index(n, -1);
  std::vector<Vec3> vertices;
  std::vector<std::array<float, 3>> colors;
  const bool has_colors = mesh.vertex_colors.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    if (representative[i] == static_cast<int>(i)) {
      new_index[i] = static_cast<int>(vertices.size());
      vertices.push_back(mesh.vertices[i]);
      if (has_colors) colors.push_back(mesh.vertex_colors[i]);
    }
  }
  for (auto& t : mesh.triangles)
    for (int& v : t) v = new_index[representative[v]];
  const std::size_t merged = n - vertices.size();
  mesh.vertices = std::move(vertices);
  mesh.vertex_colors = std::move(colors);
  return merged;
}

void checkTriangleCount(const TriangleMesh& mesh, const MeshValidationOptions& options) {
  if (mesh.triangles.size() <= options.max_triangles) return;
  std::ostringstream s;
  s << describe(mesh) << " has " << mesh.triangles.size() << " triangles, more than the limit of "
    << options.max_triangles << " (docs/cli.md, \"Limits\")";
  throw Error(s.str());
}

// The same three vertices twice (in either orientation): a face pasted twice, which the edge
// count alone would only report as non-manifold edges.
void checkDuplicateFaces(const TriangleMesh& mesh, const MeshValidationOptions& options, MeshReport& report) {
  std::map<std::array<int, 3>, int> first;
  std::vector<std::pair<int, int>> duplicates;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    std::array<int, 3> key = mesh.triangles[i];
    std::sort(key.begin(), key.end());
    const auto [it, inserted] = first.emplace(key, static_cast<int>(i));
    if (!inserted) duplicates.emplace_back(it->second, static_cast<int>(i));
  }
  if (duplicates.empty()) return;
  std::ostringstream s;
  s << describe(mesh) << ": " << duplicates.size() << " duplicate face(s) (the same three vertices twice), e.g. triangles";
  for (std::size_t i = 0; i < std::min<std::size_t>(duplicates.size(), 6); ++i)
    s << " (" << duplicates[i].first << ", " << duplicates[i].second << ")";
  if (options.require_closed) throw Error(s.str());
  report.warnings.push_back(s.str());
}

// Crossings below the calm waterline z = 0 count volume and waterplane twice at rest: an error.
// Above it (a deckhouse sunk into the deck) they matter only when the hull heels or heaves that
// far: a warning.
void checkSelfIntersections(const TriangleMesh& mesh, MeshReport& report) {
  const auto pairs = findSelfIntersections(mesh, 256);
  if (pairs.empty()) return;
  auto lowest = [&](int t) {
    double z = mesh.vertices[std::size_t(mesh.triangles[std::size_t(t)][0])].z();
    for (int v : mesh.triangles[std::size_t(t)]) z = std::min(z, mesh.vertices[std::size_t(v)].z());
    return z;
  };
  std::vector<std::pair<int, int>> below;
  for (const auto& p : pairs)
    if (std::min(lowest(p.first), lowest(p.second)) < 0.0) below.push_back(p);
  const auto& named = below.empty() ? pairs : below;
  std::ostringstream s;
  s << describe(mesh) << " intersects itself: triangles";
  for (std::size_t i = 0; i < std::min<std::size_t>(named.size(), 6); ++i)
    s << " (" << named[i].first << ", " << named[i].second << ")";
  s << (named.size() > 6 ? " and more" : "") << " cross each other";
  if (!below.empty()) throw Error(s.str() + " below the calm waterline (its volume and waterplane would count twice)");
  report.warnings.push_back(s.str() + ", all above the calm waterline (the overlap counts twice if it is immersed)");
}

struct EdgeUse {
  int triangle;
  bool forward;  // traversed a -> b with a < b
};

}  // namespace

MeshReport validateMesh(TriangleMesh& mesh, const MeshValidationOptions& options) {
  MeshReport report;
  if (mesh.triangles.empty()) throw Error(describe(mesh) + " has no triangles");
  checkTriangleCount(mesh, options);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      std::ostringstream s;
      s << describe(mesh) << ": vertex " << i << " has a non-finite coordinate (" << mesh.vertices[i].x() << ", "
        << mesh.vertices[i].y() << ", " << mesh.vertices[i].z() << ")";
      throw Error(s.str());
    }
  }
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int v : mesh.triangles[i]) {
      if (v < 0 || static_cast<std::size_t>(v) >= mesh.vertices.size()) {
        std::ostringstream s;
        s << describe(mesh) << ": triangle " << i << " refers to vertex " << v << ", which does not exist";
        throw Error(s.str());
      }
    }
  }
  Vec3 lo, hi;
  mesh.boundingBox(lo, hi);
  const double diag = (hi - lo).norm();
  if (!(diag > 0.0)) throw Error(describe(mesh) + " has zero extent");

  report.welded_vertices = weldVertices(mesh, options.weld_tolerance * diag);

  // Degenerate triangles: repeated vertices or (near) zero area.
  std::vector<std::array<int, 3>> kept;
  kept.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    const double area =
        0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
    if (repeated || area <= options.degenerate_area_ratio * diag * diag) {
      ++report.degenerate_dropped;
      continue;
    }
    kept.push_back(t);
  }
  if (report.degenerate_dropped > 0) {
    std::ostringstream s;
    s << describe(mesh) << ": dropped " << report.degenerate_dropped << " degenerate (zero-area) triangle(s)";
    report.warnings.push_back(s.str());
  }
  mesh.triangles = std::move(kept);
  if (mesh.triangles.empty()) throw Error(describe(mesh) + " has only degenerate triangles");

  checkDuplicateFaces(mesh, options, report);

  // Edge topology.
  std::map<std::pair<int, int>, std::vector<EdgeUse>> edges;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(i), a < b});
    }
  }
  std::vector<std::pair<int, int>> inconsistent;
  for (const auto& [key, uses] : edges) {
    if (uses.size() == 1) report.open_edges.push_back({key.first, key.second});
    if (uses.size() > 2) report.non_manifold_edges.push_back({key.first, key.second});
    if (uses.size() == 2 && uses[0].forward == uses[1].forward)
      inconsistent.emplace_back(uses[0].triangle, uses[1].triangle);
  }
  report.closed = report.open_edges.empty() && report.non_manifold_edges.empty();

  if (!inconsistent.empty()) {
    std::ostringstream s;
    s << describe(mesh) << ": inconsistent triangle orientation: " << inconsistent.size()
      << " edge(s) are traversed in the same direction by both of their triangles, e.g. triangles";
    for (std::size_t i = 0; i < std::min<std::size_t>(inconsistent.size(), 8); ++i)
      s << " (" << inconsistent[i].first << ", " << inconsistent[i].second << ")";
    throw Error(s.str());
  }
  if (!report.non_manifold_edges.empty()) {
    std::ostringstream s;
    s << describe(mesh) << ": " << report.non_manifold_edges.size()
      << " non-manifold edge(s) shared by more than two triangles, e.g. vertices";
    for (std::size_t i = 0; i < std::min<std::size_t>(report.non_manifold_edges.size(), 6); ++i)
      s << " " << report.non_manifold_edges[i].a << "-" << report.non_manifold_edges[i].b;
    // A hull whose edges bound three or more faces encloses no single volume.
    if (options.require_closed) throw Error(s.str() + ": not a closed hull");
    report.warnings.push_back(s.str());
  }
  if (!report.open_edges.empty()) {
    std::ostringstream s;
    s << describe(mesh) << " is open: " << report.open_edges.size() << " boundary edge(s), e.g. vertices";
    for (std::size_t i = 0; i < std::min<std::size_t>(report.open_edges.size(), 6); ++i)
      s << " " << report.open_edges[i].a << "-" << report.open_edges[i].b;
    if (options.require_closed) throw Error(s.str());
    report.warnings.push_back(s.str() + " (buoyancy is exact only for closed meshes)");
  }

  if (options.require_closed && options.check_self_intersection) checkSelfIntersections(mesh, report);

  // Outward orientation: the enclosed volume, taken about the vertex centroid so that it also
  // means something for a hull left open above the waterline, must be positive.
  Vec3 c0 = Vec3::Zero();
  for (const auto& v : mesh.vertices) c0 += v;
  c0 /= static_cast<double>(mesh.vertices.size());
  double volume = 0.0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    volume += (mesh.centroid(i) - c0).dot(mesh.areaNormal(i)) / 3.0;
  if (volume < 0.0 && options.fix_orientation) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    report.flipped = true;
    report.warnings.push_back(describe(mesh) + ": triangles were oriented inwards; the mesh has been flipped");
  }
  return report;
}

}  // namespace bhydro
