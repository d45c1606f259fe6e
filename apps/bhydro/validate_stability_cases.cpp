// Validation cases of the stability core (plugin/src/core/analysis/stability.cpp): the GZ curve of
// a wall-sided box barge against sin(phi) (GM + BM tan^2(phi) / 2), and the damaged curves of the
// 20 x 6 x 3 m barge of issue 10 (lost buoyancy and added weight) with the analytic draft.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/mesh_generators.h"
#include "bhydro/stability.h"
#include "validation_case.h"

namespace bhydro::validation {
namespace {

constexpr double kDeg = kPi / 180.0;

StabilityDef barge(double T, double zg) {
  StabilityDef d;
  d.hull = makeBox(20, 6, T, 3 - T, 4, 4, 4);
  d.mass = kDefaultDensity * 20 * 6 * T;
  d.cg = Vec3(0, 0, zg);
  return d;
}

CompartmentDef boxCompartment(const std::string& name, const Vec3& lo, const Vec3& hi) {
  CompartmentDef c;
  c.name = name;
  const Vec3 size = hi - lo;
  c.mesh = makeBox(size.x(), size.y(), 0.5 * size.z(), 0.5 * size.z(), 1, 1, 2);
  c.mesh.translate(0.5 * (lo + hi));
  return c;
}

std::vector<double> degrees(double from, double to, double step) {
  std::vector<double> v;
  for (double a = from; a <= to + 1e-9; a += step) v.push_back(a * kDeg);
  return v;
}

Curve curveOf(const std::string& label, const StabilityResult& r, const std::string& style) {
  Curve c;
  c.label = label;
  c.style = style;
  for (const auto& p : r.curve) {
    c.x.push_back(p.heel / kDeg);
    c.y.push_back(p.gz);
  }
  return c;
}

Figure gzCurves(const Options& o) {
  Figure f;
  f.id = "stab_gz_barge";
  f.title = "GZ curves of a box barge 20 x 6 x 3 m: intact (wall-sided formula) and damaged";
  const double step = o.quick ? 2.0 : 1.0;

  // Intact, T = 1.5 m, KG = 2.5 m: deck edge and bilge at atan(1.5 / 3) = 26.57 deg.
  const double T = 1.5, zg = 1.0, BM = 36.0 / (12 * T), GM = BM - T / 2 - zg;
  StabilityAnalysis intact(barge(T, zg));
  const StabilityResult ri = intact.run(degrees(0, 80, step));
  Panel p1;
  p1.title = "intact, T = 1.5 m, GM = 0.25 m";
  p1.xlabel = "heel (deg)";
  p1.ylabel = "GZ (m)";
  p1.curves.push_back(curveOf("computed, free sinkage and trim", ri, "-"));
  Curve wall;
  wall.label = "sin(phi) (GM + BM tan^2(phi) / 2)";
  wall.style = "--";
  double worst = 0.0;
  const double limit = std::atan(1.5 / 3.0);
  for (const auto& p : ri.curve) {
    if (p.heel > limit + 1e-12) break;
    const double formula = std::sin(p.heel) * (GM + 0.5 * BM * std::tan(p.heel) * std::tan(p.heel));
    wall.x.push_back(p.heel / kDeg);
    wall.y.push_back(formula);
    if (p.heel > 0.0) worst = std::max(worst, std::abs(p.gz - formula) / formula);
  }
  p1.curves.push_back(wall);
  f.panels.push_back(p1);
  f.checks.push_back({"intact GZ vs the wall-sided formula up to deck-edge immersion, max relative error", worst, 0.005});
  f.checks.push_back({"intact GM from the curve's slope vs BM + z_B - z_G, relative error", std::abs(ri.gm - GM) / GM, 1e-5});

  // Damaged: T = 1 m, CG on the waterline; a full-breadth midship compartment 4 m long (draft
  // 1.25 m) and a half-breadth one (lost buoyancy and added weight).
  StabilityDef full = barge(1.0, 0.0);
  full.compartments.push_back(boxCompartment("mid", Vec3(-2, -3, -1), Vec3(2, 3, 2)));
  full.flooded = {"mid"};
  StabilityAnalysis full_damage(full);
  const double draft = 1.0 + full_damage.equilibrium().sinkage;
  f.checks.push_back({"full-breadth compartment: draft vs 1 x 20 / 16 = 1.25 m, relative error", std::abs(draft - 1.25) / 1.25, 0.005});

  StabilityDef half = barge(1.0, 0.0);
  half.compartments.push_back(boxCompartment("side", Vec3(-2, 0, -1), Vec3(2, 3, 2)));
  half.flooded = {"side"};
  const auto heels = degrees(-30, 60, step);
  StabilityAnalysis intact1(barge(1.0, 0.0));
  StabilityAnalysis lost(half);
  const StabilityResult rl = lost.run(heels);
  half.method = FloodingMethod::AddedWeight;
  StabilityAnalysis added(half);
  const StabilityResult ra = added.run(heels);
  Panel p2;
  p2.title = "T = 1 m, half-breadth compartment 4 m long at midship flooded";
  p2.xlabel = "heel (deg)";
  p2.ylabel = "GZ (m)";
  p2.curves.push_back(curveOf("intact", intact1.run(heels), "-"));
  p2.curves.push_back(curveOf("lost buoyancy (open to the sea)", rl, "-"));
  p2.curves.push_back(curveOf("added weight (its water held, free surface)", ra, "--"));
  f.panels.push_back(p2);
  f.checks.push_back({"added weight vs lost buoyancy: equilibrium heel difference (deg)",
                      std::abs(ra.equilibrium.heel - rl.equilibrium.heel) / kDeg, 1e-4});
  f.checks.push_back({"added weight vs lost buoyancy: equilibrium sinkage difference (m)",
                      std::abs(ra.equilibrium.sinkage - rl.equilibrium.sinkage), 1e-6});

  std::ostringstream c;
  c << "Left: the intact barge's righting lever, free to sink and trim at each heel, follows the "
       "wall-sided formula to within "
    << worst * 100 << " % until the deck edge and the bilge reach the water at 26.6 deg; beyond, the exact "
       "clipped-hull integrals take over (tests/stability_test.cpp checks them against an independent "
       "section integration). Right: the half-breadth damage lists the barge to "
    << rl.equilibrium.heel / kDeg << " deg with a sinkage of " << rl.equilibrium.sinkage
    << " m. The lost-buoyancy and added-weight curves cross zero at the same equilibrium (the classical "
       "check); away from it they differ, as they must: the added water is a fixed weight with a moving free "
       "surface while the open compartment's water follows the sea, and GZ is divided by different "
       "displacements (docs/theory-stability.md). The full-breadth compartment gives the analytic draft "
    << draft << " m (1.25 m).";
  f.commentary = c.str();
  return f;
}

const bool registered = registerCase({"stab_gz_barge", "GZ curves, intact and damaged box barge", gzCurves});

}  // namespace
}  // namespace bhydro::validation
