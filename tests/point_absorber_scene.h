// The RM3-like two-body heaving point absorber of docs/wec-point-absorber.md, coarse: a ring
// float sliding on a spar with a linear PTO between them (tests/coupled_radiation_test.cpp,
// tests/simulation_coupled_database_test.cpp).
#pragma once

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <string>
#include <vector>

#include "bhydro/bem_multibody.h"
#include "bhydro/coupled_radiation.h"
#include "bhydro/scene.h"

namespace bhydro::test {

// Float: ring of radii 2 m and 4 m, draft 1.5 m; spar: cylinder of radius 1 m, draft 8 m.
// Coarse panels so the whole check runs in seconds.
inline const char* kFloat = R"({"generator": "annulus", "inner_radius": 2, "outer_radius": 4, "draft": 1.5, "freeboard": 1,
                         "circumferential": 16, "side_submerged": 2, "side_above": 1, "radial": 2})";
inline const char* kSpar = R"({"generator": "cylinder", "radius": 1, "draft": 8, "freeboard": 2, "circumferential": 12,
                        "side_submerged": 6, "side_above": 1, "bottom_rings": 2, "deck_rings": 1})";
// Each mass is rho times the displacement of its *mesh* at the design draft, so that the bodies
// float where the panel solve sees them: the generators' sections are polygons inscribed in the
// circles, of area (n/2) sin(2 pi / n) R^2 (16 and 12 sides: 2.6 % and 4.5 % below pi R^2). With
// the circles' pi R^2 instead the float settled 5 cm and the spar 25 cm deeper than the hulls of
// the panel solve, and the time domain came out 1.5-2 % low (docs/wec-point-absorber.md).
inline double polygonArea(int sides, double radius) { return 0.5 * sides * std::sin(2 * kPi / sides) * radius * radius; }
inline const double kFloatMass = 1025.0 * (polygonArea(16, 4.0) - polygonArea(16, 2.0)) * 1.5;
inline const double kSparMass = 1025.0 * polygonArea(12, 1.0) * 8.0;
inline const double kPtoDamping = 1.5e5, kPtoStiffness = 2.0e4;  // N s/m, N/m

// `float_keys`, `spar_keys`: more keys of each body's object, e.g. R"("database": "f.json", )".
inline std::string pointAbsorberScene(double omega, double amplitude, double dt, const std::string& float_keys = "",
                                      const std::string& spar_keys = "") {
  const std::string w = std::to_string(omega), a = std::to_string(amplitude);
  return R"({"waves": {"type": "regular", "amplitude": )" + a + R"(, "omega": )" + w + R"(, "ramp_s": 25},
    "bodies": [
      {"name": "float", "mesh": )" + std::string(kFloat) + R"(, "mass": )" + std::to_string(kFloatMass) +
         R"(, "cg": [0, 0, -0.3], "gyration": [2.5, 2.5, 3], )" + float_keys + R"("dofs": ["heave"]},
      {"name": "spar", "mesh": )" + kSpar + R"(, "mass": )" + std::to_string(kSparMass) +
         R"(, "cg": [0, 0, -5.5], "gyration": [2.5, 2.5, 0.7], )" + spar_keys + R"("dofs": ["heave"]}],
    "joints": [{"name": "pto", "type": "slider", "bodies": ["float", "spar"], "anchor": [0, 0, 0], "axis": [0, 0, 1],
                "pto": {"stiffness": )" + std::to_string(kPtoStiffness) + R"(, "damping": )" + std::to_string(kPtoDamping) + R"(}}],
    "dt": )" + std::to_string(dt) + "}";
}

// The scene's hulls where they float (world coordinates, CGs as reference points, the mass and
// inertia Bullet integrates): the input of the joint panel solve.
inline std::vector<bem::MultiBodyHull> hullsOf(Simulation& sim) { return multiBodyHulls(sim.hydro()); }

}  // namespace bhydro::test
