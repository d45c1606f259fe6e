// Parametric hulls, all closed (above the waterline too) and outward-oriented, with calm water
// at z = 0 of the mesh coordinates unless a parameter says otherwise.
#pragma once

#include "bhydro/mesh.h"

namespace bhydro {

// Vertical circular cylinder: keel at z = -draft, deck at z = freeboard. The seed paper's
// cylinders: R = 1, T = 1 (320 panels: 160 side, 160 bottom) and R = 4, T = 7.9 (360 panels).
struct CylinderSpec {
  double radius = 1.0;           // m
  double draft = 1.0;            // m, depth of the keel below calm water
  double freeboard = 0.5;        // m, height of the deck above calm water
  int circumferential = 32;      // panels around
  int side_submerged = 5;        // panel rows on the side below z = 0
  int side_above = 2;            // panel rows on the side above z = 0
  int bottom_rings = 5;          // rings on the keel disc (the centre ring is triangles)
  int deck_rings = 2;            // rings on the deck disc
};
TriangleMesh makeVerticalCylinder(const CylinderSpec& spec);

// A vertical annular cylinder (a ring float around a spar, as the RM3 point absorber's), axis z,
// calm water at z = 0: outer and inner walls, keel and deck rings.
struct AnnulusSpec {
  double inner_radius = 1.0;     // m
  double outer_radius = 2.0;     // m, > inner_radius
  double draft = 1.0;            // m
  double freeboard = 0.5;        // m
  int circumferential = 32;      // panels around
  int side_submerged = 3;        // rows on each wall below z = 0
  int side_above = 1;            // rows on each wall above z = 0
  int radial = 2;                // rings on the keel and on the deck
};
TriangleMesh makeAnnularCylinder(const AnnulusSpec& spec);

// A vertical cylinder standing on the sea bed of water of depth `depth` (its base at z = -depth,
// which the finite-depth panel solver drops as not wetted): `around` panels around, `rows` rows
// down the wetted wall, one row and one deck ring above the water.
TriangleMesh makeBottomMountedCylinder(double radius, double depth, int around, int rows, double freeboard = 0.5);

// The seed paper's meshes (Papanikolaou & Spanos 2003): cylinder 1 with 160 side and
// 160 bottom panels below water; cylinder 2 with 240 side and 120 bottom panels.
TriangleMesh makeSeedCylinder1(double freeboard = 0.5);
TriangleMesh makeSeedCylinder2(double freeboard = 2.0);

// Sphere by latitude-longitude panels, centre at `center`.
TriangleMesh makeSphere(double radius, int n_lat = 16, int n_lon = 32, const Vec3& center = Vec3::Zero());

// Rectangular box barge: length along x, beam along y, keel at z = -draft, deck at +freeboard.
TriangleMesh makeBox(double length, double beam, double draft, double freeboard, int nx = 10,
                     int ny = 6, int nz = 4);

// Wigley hull y = (B/2) (1 - (2x/L)^2) (1 - (z/T)^2) for -T <= z <= 0, continued vertically
// up to the freeboard, closed by a flat deck.
TriangleMesh makeWigleyHull(double length, double beam, double draft, double freeboard, int nx = 24,
                            int nz = 8);

}  // namespace bhydro
