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
  // Node spacing graded towards the sharp edges, 0 (uniform) to 1 (cosine spacing): the wetted
  // side's rows towards the bilge and the waterline, the keel's rings towards the bilge
  // (docs/scene-format.md, "grading").
  double grading = 0.0;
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
// grading 0 (uniform) to 1 (cosine spacing) grades every face's panels towards its edges (the
// keel corners, bilges, stem and stern edges and the waterline).
TriangleMesh makeBox(double length, double beam, double draft, double freeboard, int nx = 10,
                     int ny = 6, int nz = 4, double grading = 0.0);

// Wigley hull y = (B/2) (1 - (2x/L)^2) (1 - (z/T)^2) for -T <= z <= 0, continued vertically
// up to the freeboard, closed by a flat deck.
TriangleMesh makeWigleyHull(double length, double beam, double draft, double freeboard, int nx = 24,
                            int nz = 8);

}  // namespace bhydro

namespace bhydro {

// Ro-ro ferry-like hull (issue 10's flooding demo): a flat bottom and wall sides, a parallel
// middle body, a fine parabolic entrance to a sharp vertical stem at x = +L/2 and a parabolic run
// to a transom at x = -L/2; closed by a flat upper deck. The car deck (bulkhead deck) is the
// plane z = depth - draft, the hull continues above it to the upper deck (the car-deck space,
// ferryCompartments() in bhydro/ferry_compartments.h). Mesh coordinates: calm water z = 0,
// keel z = -draft, x forward, y to port.
//   half-breadth b(x) = B/2                                 on the parallel middle body
//                     = B/2 (1 - s^2),  s = (x - x_e) / L_e  in the entrance (x_e = L/2 - L_e)
//                     = B/2 (1 - (1 - t) s^2), s = (x_r - x) / L_r in the run (x_r = -L/2 + L_r)
struct FerrySpec {
  double length = 120.0;           // m, transom to stem
  double beam = 20.0;              // m, of the parallel middle body
  double draft = 5.5;              // m, keel below calm water (the mesh's z = 0)
  double depth = 9.0;              // m, keel to the car deck
  double car_deck_height = 5.0;    // m, car deck to the upper deck (top of the hull)
  double entrance_length = 30.0;   // m, L_e, bow taper
  double run_length = 20.0;        // m, L_r, stern taper
  double transom_fraction = 0.6;   // t, transom half-breadth / (B/2), in (0, 1]
  int nx = 48;                     // panel columns along the length (split over the three parts)
  int ny = 6;                      // panels across the bottom, the deck and the transom
  int nz = 6;                      // panel rows below the waterline (nz/2 more to the car deck and above it)
};
TriangleMesh makeFerryHull(const FerrySpec& spec);
// b(x) above, m (0 outside the hull).
double ferryHalfBreadth(const FerrySpec& spec, double x);
// Exact waterplane area of the continuous hull, 2 int b dx = B (L_m + 2/3 L_e + L_r (1 - (1 - t)/3)),
// m^2; wall-sided, so the volume between two heights is this times their difference.
double ferryWaterplaneArea(const FerrySpec& spec);

}  // namespace bhydro
