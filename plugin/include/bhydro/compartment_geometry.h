// Geometry of the water in a compartment: a closed mesh clipped by the horizontal plane
// z = level (world axes), the level that holds a given volume of water, and the point and
// surface tests that FloodingDef::validate and hole placement use. Pure functions, no state.
// docs/theory-flooding.md, "Compartment water".
#pragma once

#include <array>
#include <vector>

#include "bhydro/mesh.h"

namespace bhydro {

// The part of a closed mesh below z = level. Every integral is taken over the clipped mesh
// surface alone, by the divergence theorem with fields whose flux through the free surface
// (normal +z, z = level) vanishes, so the free-surface polygon is never built:
//   V              = sum S_z <z - level>                         (F = (0, 0, z - level))
//   int (x - r0) dV = sum S_x / 3 sum_mid (x - r0_x)^2 / 2 ...  (F = ((x - r0_x)^2 / 2, 0, 0))
//   int (z - level) dV = sum S_z / 3 sum_mid (z - level)^2 / 2 (F = (0, 0, (z - level)^2 / 2))
//   A_free         = - sum S_z        (the surface is closed: its area normals sum to zero)
// with S the area normal of each clipped piece, <.> its vertex mean (exact for a linear
// integrand) and sum_mid over its edge midpoints (exact for a quadratic one).
struct ClippedWater {
  double volume = 0.0;           // m^3, geometric (before permeability)
  double free_surface_area = 0.0;  // m^2, dV/dlevel
  Vec3 first_moment = Vec3::Zero();  // m^4, int (x - reference) dV (only when asked for)
};

// Clips the triangles of `vertices` (world axes) below z = level. With want_moment, also the
// first moment about `reference` (choose it near the mesh, for round-off).
ClippedWater clipBelowLevel(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& triangles,
                            double level, bool want_moment = false, const Vec3& reference = Vec3::Zero());

struct LevelSolution {
  double level = 0.0;            // m, world z of the free surface
  ClippedWater water;            // at that level, with its first moment about `reference`
  int evaluations = 0;           // clip passes used
};

// The level at which permeability * V(level) = water_volume, by Newton's method on
// f(L) = mu V(L) - V_w with f'(L) = mu A_free(L), kept inside the bracket [z_min, z_max] of
// the mesh's extent (bisection whenever a Newton step leaves the bracket or A_free = 0), from
// `guess`, to |f| <= 1e-12 max(V_w, 1e-6 mu V_total) (or a bracket narrower than 1e-13 of the
// mesh's height). water_volume <= 0 gives the lowest point (empty), >= mu V_total the highest.
LevelSolution solveLevelForVolume(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& triangles,
                                  double water_volume, double permeability, double total_volume, double guess,
                                  const Vec3& reference);

// Generalised winding number of a closed, outward mesh about p (Van Oosterom & Strackee 1983,
// solid angle of each triangle): 1 inside, 0 outside, 1/2 on the surface.
double windingNumber(const TriangleMesh& mesh, const Vec3& p);
// Shortest distance from p to the mesh's surface (closest point on each triangle, Ericson,
// Real-Time Collision Detection, 2005, sec. 5.1.5).
double distanceToSurface(const TriangleMesh& mesh, const Vec3& p);
// Whether p lies inside the closed mesh or within `tolerance` of its surface.
bool insideOrOnSurface(const TriangleMesh& mesh, const Vec3& p, double tolerance);
// Whether some edge of `a` crosses a triangle of `b` transversally, strictly inside both (by
// more than `tolerance`): the surfaces cut through each other. Faces that touch do not count.
bool surfacesCross(const TriangleMesh& a, const TriangleMesh& b, double tolerance);

}  // namespace bhydro
