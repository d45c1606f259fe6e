// Quadrature rules on a triangle in barycentric coordinates (internal header of the panel
// solver and its field evaluation).
#pragma once

namespace bhydro::bem::detail {

struct TriPoint {
  double l0, l1, l2, w;  // barycentric coordinates and weight (the weights sum to 1)
};
// Dunavant (1985) degree-4 rule, 6 points: barycentric (a, b, b) and permutations.
constexpr TriPoint kDunavant6[6] = {
    {0.108103018168070, 0.445948490915965, 0.445948490915965, 0.223381589678011},
    {0.445948490915965, 0.108103018168070, 0.445948490915965, 0.223381589678011},
    {0.445948490915965, 0.445948490915965, 0.108103018168070, 0.223381589678011},
    {0.816847572980459, 0.091576213509771, 0.091576213509771, 0.109951743655322},
    {0.091576213509771, 0.816847572980459, 0.091576213509771, 0.109951743655322},
    {0.091576213509771, 0.091576213509771, 0.816847572980459, 0.109951743655322}};
// Degree-2 rule, 3 interior points (Strang & Fix 1973).
constexpr TriPoint kTri3[3] = {{2.0 / 3, 1.0 / 6, 1.0 / 6, 1.0 / 3},
                               {1.0 / 6, 2.0 / 3, 1.0 / 6, 1.0 / 3},
                               {1.0 / 6, 1.0 / 6, 2.0 / 3, 1.0 / 3}};
// Degree-1 rule: the centroid.
constexpr TriPoint kCentroid[1] = {{1.0 / 3, 1.0 / 3, 1.0 / 3, 1.0}};

}  // namespace bhydro::bem::detail
