// Indexed triangle meshes: the one geometric representation every force model, the panel
// solver and the renderer share. Triangles are counter-clockwise seen from outside, so that
// (v1 - v0) x (v2 - v0) points out of the body into the water.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "bhydro/limits.h"
#include "bhydro/types.h"

namespace bhydro {

struct TriangleMesh {
  std::vector<Vec3> vertices;                    // m, mesh coordinates
  std::vector<std::array<int, 3>> triangles;     // vertex indices, outward (counter-clockwise)
  std::vector<std::array<float, 3>> vertex_colors;  // optional RGB in [0, 1], empty or one per vertex
  std::string name;                              // file path or generator description, for messages

  std::size_t triangleCount() const { return triangles.size(); }
  // Area-weighted outward normal of triangle i: 0.5 (v1 - v0) x (v2 - v0); its norm is the area.
  Vec3 areaNormal(std::size_t i) const;
  Vec3 centroid(std::size_t i) const;
  double area(std::size_t i) const { return areaNormal(i).norm(); }
  double totalArea() const;
  // Signed enclosed volume by the divergence theorem, V = 1/3 sum (c . S n). Positive when outward.
  double signedVolume() const;
  void boundingBox(Vec3& lo, Vec3& hi) const;
  // Rigid transform and scaling of every vertex in place.
  void transform(const Pose& pose);
  void translate(const Vec3& offset);
  void scale(double factor);
};

// A pair of vertex indices of an edge used by only one triangle (or by more than two).
struct MeshEdge {
  int a = 0;
  int b = 0;
};

struct MeshReport {
  std::size_t welded_vertices = 0;           // duplicates merged on load
  std::size_t degenerate_dropped = 0;        // zero-area triangles removed
  std::vector<MeshEdge> open_edges;          // boundary edges (closed mesh: empty)
  std::vector<MeshEdge> non_manifold_edges;  // edges shared by more than two triangles
  bool closed = false;
  bool flipped = false;                      // the whole mesh was inverted and has been flipped
  std::vector<std::string> warnings;
};

struct MeshValidationOptions {
  double weld_tolerance = 1e-9;        // m, relative to the bounding-box diagonal times this
  double degenerate_area_ratio = 1e-14;  // a triangle with area below ratio * diag^2 is degenerate
  bool require_closed = false;         // open mesh is an error (otherwise: reported)
  bool fix_orientation = true;         // flip a uniformly inverted closed mesh (with a warning)
  // Triangles of the mesh at most (bhydro/limits.h): a larger file is refused right after reading.
  std::size_t max_triangles = limits::kMaxMeshTriangles;
  // With require_closed: triangles crossing each other (a self-intersecting hull counts volume
  // and waterplane twice) are an error naming them.
  bool check_self_intersection = true;
};

// Welds coincident vertices, drops degenerate triangles, finds open and non-manifold edges,
// checks that orientation is consistent (an error naming triangles if not) and outward
// (flipped with a warning if the whole closed mesh is inverted), rejects non-finite
// coordinates. Throws bhydro::Error with the mesh name and the offending items.
MeshReport validateMesh(TriangleMesh& mesh, const MeshValidationOptions& options = {});

// Pairs (i, j), i < j, of triangles whose interiors cross (an edge of one passes through the
// other), at most max_pairs of them; triangles sharing an edge or a vertex only touch there.
// Found through a uniform grid over the bounding box: about linear in the triangle count.
std::vector<std::pair<int, int>> findSelfIntersections(const TriangleMesh& mesh, std::size_t max_pairs = 8);

// Loads any format assimp reads (OBJ, STL ascii/binary, PLY, glTF, ...), merges all its
// meshes into one indexed mesh with welded vertices and validates it.
TriangleMesh loadMesh(const std::string& path, MeshReport* report = nullptr,
                      const MeshValidationOptions& options = {});

// Writes a Wavefront OBJ (vertices, triangles, 1-based indices).
void saveObj(const TriangleMesh& mesh, const std::string& path);

}  // namespace bhydro
