// Stability (plugin/src/core/analysis/stability.cpp): GZ curves against the wall-sided formula and
// an independent section integration, IS Code areas, GM, lost buoyancy and added weight against
// analytic and independent numeric solutions, the free-surface correction, downflooding.
#include "bhydro/stability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "bhydro/error.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"

namespace bhydro {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kRho = kDefaultDensity;

// A closed box from `lo` to `hi` (mesh coordinates), outward normals.
TriangleMesh boxMesh(const Vec3& lo, const Vec3& hi) {
  const Vec3 size = hi - lo;
  TriangleMesh m = makeBox(size.x(), size.y(), 0.5 * size.z(), 0.5 * size.z(), 1, 1, 2);
  m.translate(0.5 * (lo + hi));
  return m;
}

CompartmentDef compartment(const std::string& name, const Vec3& lo, const Vec3& hi, double water = 0.0) {
  CompartmentDef c;
  c.name = name;
  c.mesh = boxMesh(lo, hi);
  c.water_volume = water;
  return c;
}

// The box barge L x B x D at draft T (keel at z = -T), floating at its reference position.
StabilityDef barge(double L, double B, double D, double T, double zg) {
  StabilityDef d;
  d.hull = makeBox(L, B, T, D - T, 4, 4, 4);
  d.mass = kRho * L * B * T;
  d.cg = Vec3(0, 0, zg);
  return d;
}

std::vector<double> range(double from_deg, double to_deg, double step_deg) {
  std::vector<double> v;
  for (double a = from_deg; a <= to_deg + 1e-9; a += step_deg) v.push_back(a * kDeg);
  return v;
}

// --- An independent integration: a prismatic section (a polygon in the y-z plane, body axes)
// heeled by phi about x (y' = y cos - z sin, z' = y sin + z cos) and lowered by c, clipped below
// z = 0 (Sutherland-Hodgman), its area and first moment.
struct Section {
  double area = 0.0, ay = 0.0;  // area, int y dA (world)
};
using Polygon = std::vector<Eigen::Vector2d>;

Polygon rectangle(double y0, double y1, double z0, double z1) {
  return {{y0, z0}, {y1, z0}, {y1, z1}, {y0, z1}};
}

Section immersedSection(const Polygon& body, double phi, double c) {
  Polygon p;
  for (const auto& v : body)
    p.push_back({v.x() * std::cos(phi) - v.y() * std::sin(phi), v.x() * std::sin(phi) + v.y() * std::cos(phi) + c});
  Polygon clipped;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    if (a.y() <= 0.0) clipped.push_back(a);
    if ((a.y() < 0.0) != (b.y() < 0.0)) {
      const double s = a.y() / (a.y() - b.y());
      clipped.push_back(a + s * (b - a));
    }
  }
  Section s;
  for (std::size_t i = 0; i < clipped.size(); ++i) {
    const auto& a = clipped[i];
    const auto& b = clipped[(i + 1) % clipped.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    s.area += 0.5 * cross;
    s.ay += cross * (a.x() + b.x()) / 6.0;
  }
  return s;
}

double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm > 0.0) == (flo > 0.0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Wall-sided barge: GZ = sin(phi) (GM + BM tan^2(phi) / 2) until the deck edge immerses or the
// bilge emerges (here both at atan((D - T) / (B / 2)) = 26.57 deg), then the section integration.
TEST(Stability, BoxBargeGzMatchesWallSidedFormulaAndSectionIntegration) {
  const double L = 20, B = 6, D = 3, T = 1.5, zg = 1.0;
  StabilityAnalysis analysis(barge(L, B, D, T, zg));
  const double BM = B * B / (12.0 * T), GM = BM - T / 2 - zg;
  const double limit = std::atan((D - T) / (B / 2));
  const Polygon section = rectangle(-B / 2, B / 2, -T, D - T);
  for (double heel : range(2, 80, 2)) {
    const HeeledFloatation f = analysis.atHeel(heel);
    EXPECT_NEAR(f.trim, 0.0, 1e-9) << heel / kDeg;
    if (heel <= limit) {
      const double wall_sided = std::sin(heel) * (GM + 0.5 * BM * std::tan(heel) * std::tan(heel));
      EXPECT_NEAR(f.gz, wall_sided, 0.005 * std::abs(wall_sided)) << "heel " << heel / kDeg;
      EXPECT_NEAR(f.sinkage, 0.0, 1e-9) << "a wall-sided box heels about its waterplane centre";
    } else {
      const double c = bisect([&](double c) { return immersedSection(section, heel, c).area - B * T; }, -D, D);
      const Section s = immersedSection(section, heel, c);
      const double gz = -zg * std::sin(heel) - s.ay / s.area;  // G_y - B_y
      EXPECT_NEAR(f.gz, gz, 1e-6) << "heel " << heel / kDeg;
      EXPECT_NEAR(f.sinkage, -c, 1e-6) << "heel " << heel / kDeg;
    }
  }
}

// GM from the slope of the curve at the equilibrium equals hydrostatics' GM (a wall-sided box and
// a Wigley hull, which is not).
TEST(Stability, GmFromTheCurveSlopeEqualsHydrostaticGm) {
  for (int hull = 0; hull < 2; ++hull) {
    StabilityDef d;
    d.hull = hull == 0 ? makeBox(20, 6, 1.5, 1.5, 4, 4, 4) : makeWigleyHull(40, 6, 2.5, 2.5, 24, 8);
    d.cg = Vec3(0, 0, hull == 0 ? 0.8 : -0.2);
    d.mass = kRho * computeHydrostatics(d.hull, d.cg).volume;
    StabilityAnalysis analysis(d);
    const StabilityResult r = analysis.run(range(0, 10, 5));
    const double gm = computeHydrostatics(d.hull, d.cg).gm_transverse;
    EXPECT_NEAR(r.gm, gm, 1e-5 * std::abs(gm)) << "hull " << hull;
    EXPECT_NEAR(r.equilibrium.sinkage, 0.0, 1e-8);
    EXPECT_NEAR(r.equilibrium.heel, 0.0, 1e-8);
  }
}

TEST(Stability, AreasMatchTheAnalyticIntegralAndTheTrapezoidRule) {
  // The Hermite-Gauss area on samples of the wall-sided curve against its exact integral,
  // int_0^phi sin(GM + BM tan^2 / 2) = GM (1 - cos phi) + BM/2 (sec phi + cos phi - 2).
  const double GM = 0.7, BM = 2.0;
  std::vector<double> x = range(0, 30, 2), y;
  for (double a : x) y.push_back(std::sin(a) * (GM + 0.5 * BM * std::tan(a) * std::tan(a)));
  for (double to : {10.0, 17.0, 30.0}) {
    const double p = to * kDeg;
    const double exact = GM * (1 - std::cos(p)) + 0.5 * BM * (1 / std::cos(p) + std::cos(p) - 2);
    EXPECT_NEAR(areaUnderCurve(x, y, 0.0, p), exact, 1e-4 * exact) << to;
  }
  // The criteria of a barge's full curve against the trapezoid rule on the same 1-degree curve.
  StabilityAnalysis analysis(barge(20, 6, 3, 1.5, 1.0));
  const StabilityResult r = analysis.run(range(0, 60, 1));
  std::vector<double> heel, gz;
  for (const auto& p : r.curve) {
    heel.push_back(p.heel);
    gz.push_back(p.gz);
  }
  auto trapezoid = [&](double a, double b) {
    double s = 0.0;
    for (std::size_t i = 0; i + 1 < heel.size(); ++i)
      if (heel[i] >= a - 1e-9 && heel[i + 1] <= b + 1e-9) s += 0.5 * (gz[i] + gz[i + 1]) * (heel[i + 1] - heel[i]);
    return s;
  };
  ASSERT_EQ(r.criteria.size(), 6u);
  EXPECT_EQ(r.criteria[0].name, "area 0-30 deg");
  EXPECT_NEAR(r.criteria[0].value, trapezoid(0, 30 * kDeg), 5e-3 * r.criteria[0].value);
  EXPECT_EQ(r.criteria[1].name, "area 0-40 deg");
  EXPECT_NEAR(r.criteria[1].value, trapezoid(0, 40 * kDeg), 5e-3 * r.criteria[1].value);
  EXPECT_EQ(r.criteria[2].name, "area 30-40 deg");
  EXPECT_NEAR(r.criteria[2].value, trapezoid(30 * kDeg, 40 * kDeg), 5e-3 * r.criteria[2].value);
  // GZ at >= 30 deg: the largest value from 30 deg on; angle of maximum GZ; GM.
  double gz_max = 0.0, at = 0.0;
  for (std::size_t i = 0; i < heel.size(); ++i)
    if (gz[i] > gz_max) gz_max = gz[i], at = heel[i];
  EXPECT_NEAR(r.criteria[3].value, gz_max, 1e-3 * gz_max);
  EXPECT_NEAR(r.criteria[4].value, at / kDeg, 1.0);
  EXPECT_DOUBLE_EQ(r.criteria[5].value, r.gm);
  for (const auto& c : r.criteria) EXPECT_EQ(c.pass, c.value >= c.required) << c.name;
  // A short range leaves the criteria beyond it unevaluated, failed.
  const StabilityResult short_range = analysis.run(range(0, 20, 2));
  EXPECT_TRUE(std::isnan(short_range.criteria[0].value));
  EXPECT_FALSE(short_range.criteria[0].pass);
  EXPECT_TRUE(std::isfinite(short_range.criteria[5].value));
}

// Lost buoyancy: the 20 x 6 x 3 m barge at 1 m draft with a full-breadth midship compartment
// 4 m long, open to the sea, sinks to 1 x 20 / 16 = 1.25 m (the intact length carries the weight).
TEST(Stability, LostBuoyancyOfFullBreadthCompartmentGivesAnalyticDraft) {
  StabilityDef d = barge(20, 6, 3, 1.0, 0.5);
  d.compartments.push_back(compartment("mid", Vec3(-2, -3, -1), Vec3(2, 3, 2)));
  d.flooded = {"mid"};
  StabilityAnalysis analysis(d);
  const HeeledFloatation eq = analysis.equilibrium();
  EXPECT_NEAR(1.0 + eq.sinkage, 1.25, 1e-6);
  EXPECT_NEAR(eq.heel, 0.0, 1e-8);
  EXPECT_NEAR(eq.trim, 0.0, 1e-8);
  const StabilityResult r = analysis.run(range(0, 10, 5));
  ASSERT_EQ(r.water_volume.size(), 1u);
  EXPECT_NEAR(r.water_volume[0], 4 * 6 * 1.25, 1e-5);
  EXPECT_DOUBLE_EQ(r.total_mass, d.mass);
}

// Half-breadth compartment: the equilibrium against an independent solution on the prismatic
// sections (no trim by fore-and-aft symmetry): 20 A_hull(phi, c) - 4 A_comp(phi, c) = V and
// 20 M_hull - 4 M_comp = V y_G, with the 2-D polygon clipper of this file.
TEST(Stability, LostBuoyancyOfHalfBreadthCompartmentMatchesSectionSolution) {
  const double zg = 0.5;
  StabilityDef d = barge(20, 6, 3, 1.0, zg);
  d.compartments.push_back(compartment("side", Vec3(-2, 0, -1), Vec3(2, 3, 2)));
  d.flooded = {"side"};
  StabilityAnalysis analysis(d);
  const HeeledFloatation eq = analysis.equilibrium();

  const Polygon hull = rectangle(-3, 3, -1, 2), comp = rectangle(0, 3, -1, 2);
  const double V = 20 * 6 * 1.0;
  auto draft_at = [&](double phi) {
    return bisect([&](double c) { return 20 * immersedSection(hull, phi, c).area - 4 * immersedSection(comp, phi, c).area - V; },
                  -3, 3);
  };
  auto heeling = [&](double phi) {
    const double c = draft_at(phi);
    const double moment = 20 * immersedSection(hull, phi, c).ay - 4 * immersedSection(comp, phi, c).ay;
    return moment - V * (-zg * std::sin(phi));  // buoyancy's lever minus the CG's
  };
  const double phi = bisect(heeling, -30 * kDeg, -0.01 * kDeg);
  EXPECT_LT(eq.heel, -1.0 * kDeg) << "the flooded +y side sinks";
  EXPECT_NEAR(eq.heel, phi, 1e-6);
  EXPECT_NEAR(eq.sinkage, -draft_at(phi), 1e-6);
  EXPECT_NEAR(eq.trim, 0.0, 1e-8);
}

// Added weight and lost buoyancy agree at the equilibrium (the water the open compartment holds
// there, as a weight with its free surface at the sea's level): a compartment open at the keel,
// off the midship section and to one side, so that heel and trim both appear.
TEST(Stability, AddedWeightAndLostBuoyancyGiveTheSameEquilibrium) {
  StabilityDef d = barge(20, 6, 3, 1.0, 0.5);
  d.compartments.push_back(compartment("fore", Vec3(3, 0.5, -1), Vec3(8, 3, 2)));
  d.flooded = {"fore"};
  StabilityAnalysis lost(d);
  const StabilityResult rl = lost.run(range(-10, 10, 5));
  EXPECT_GT(std::abs(rl.equilibrium.trim), 0.5 * kDeg);
  EXPECT_GT(std::abs(rl.equilibrium.heel), 0.5 * kDeg);

  for (int given = 0; given < 2; ++given) {
    StabilityDef a = d;
    a.method = FloodingMethod::AddedWeight;
    if (given) a.compartments[0].water_volume = rl.water_volume[0];  // else: filled to the sea's level
    StabilityAnalysis added(a);
    const HeeledFloatation eq = added.equilibrium();
    EXPECT_NEAR(eq.heel, rl.equilibrium.heel, 1e-6) << given;
    EXPECT_NEAR(eq.trim, rl.equilibrium.trim, 1e-6) << given;
    EXPECT_NEAR(eq.sinkage, rl.equilibrium.sinkage, 1e-6) << given;
    EXPECT_NEAR(added.totalMass(), d.mass + kRho * rl.water_volume[0], 1e-6 * d.mass);
  }
}

// A slack rectangular tank l x b lowers GM by the free-surface correction rho i_t / Delta,
// i_t = l b^3 / 12 (the curve's slope against the solid GM of hydrostatics).
TEST(Stability, SlackTankFreeSurfaceCorrection) {
  const double l = 4, b = 4, water = 8;
  StabilityDef d = barge(20, 6, 3, 1.0, 0.5);
  d.mass -= kRho * water;  // ship + water float at 1 m draft
  d.compartments.push_back(compartment("tank", Vec3(-2, -2, -0.9), Vec3(2, 2, 1.1), water));
  StabilityAnalysis analysis(d);
  const StabilityResult r = analysis.run(range(0, 10, 5));
  const double delta = d.mass + kRho * water;
  EXPECT_NEAR(r.total_mass, delta, 1e-9 * delta);
  EXPECT_NEAR(r.equilibrium.sinkage, 0.0, 1e-8);
  const double water_z = -0.9 + 0.5 * water / (l * b);  // centroid of the level water
  const Vec3 solid_cg(0, 0, (d.mass * d.cg.z() + kRho * water * water_z) / delta);
  const double gm_solid = computeHydrostatics(d.hull, solid_cg).gm_transverse;
  const double fsc = kRho * (l * b * b * b / 12.0) / delta;
  EXPECT_NEAR(gm_solid - r.gm, fsc, 0.005 * fsc);
  EXPECT_NEAR(r.water_volume[0], water, 1e-9);
}

// An opening to the sea 1 m above the waterline at the -y side of the wall-sided barge immerses at
// atan(1 / 3) (the box heels about its waterplane centre up to 18.43 deg).
TEST(Stability, DownfloodingAngleFromAnOpeningAboveWater) {
  StabilityDef d = barge(20, 6, 3, 1.0, 0.5);
  d.compartments.push_back(compartment("store", Vec3(-2, -2.5, 0), Vec3(2, -0.5, 1.8)));
  OpeningDef vent;
  vent.name = "vent";
  vent.from = "store";
  vent.to = "sea";
  vent.position = Vec3(0, -3, 1.0);
  vent.area = 0.1;
  d.openings.push_back(vent);
  StabilityAnalysis analysis(d);
  const StabilityResult r = analysis.run(range(0, 60, 1));
  EXPECT_EQ(r.downflooding_opening, "vent");
  EXPECT_NEAR(r.downflooding_angle, std::atan(1.0 / 3.0), 0.05 * kDeg);
  EXPECT_EQ(r.criteria[1].name, "area 0-downflooding angle");
  std::vector<double> heel, gz;
  for (const auto& p : r.curve) {
    heel.push_back(p.heel);
    gz.push_back(p.gz);
  }
  EXPECT_NEAR(r.criteria[1].value, areaUnderCurve(heel, gz, 0, r.downflooding_angle), 1e-12);
  EXPECT_NEAR(r.criteria[2].value, 0.0, 1e-12) << "downflooding below 30 deg leaves no 30-40 area";
  EXPECT_FALSE(r.criteria[2].pass);
}

// "auto" heels about the axis of least stability: a barge lying along y heels about y, with the
// curve of the same barge along x heeled in roll.
TEST(Stability, AutoAxisFindsTheAxisOfLeastStability) {
  StabilityDef along_x = barge(20, 6, 3, 1.5, 1.0);
  StabilityDef along_y = along_x;
  Pose turn;
  turn.orientation = Quat(Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitZ()));
  along_y.hull.transform(turn);
  along_y.axis = HeelAxis::Auto;
  StabilityAnalysis roll(along_x), automatic(along_y);
  EXPECT_NEAR(std::abs(automatic.axisAngle()), 0.5 * kPi, 1e-9);
  for (double heel : range(10, 50, 20)) EXPECT_NEAR(automatic.atHeel(heel).gz, roll.atHeel(heel).gz, 1e-7);
  along_x.axis = HeelAxis::Auto;
  EXPECT_NEAR(StabilityAnalysis(along_x).axisAngle(), 0.0, 1e-12);
}

TEST(Stability, BadInputIsAClearError) {
  auto message = [](const StabilityDef& d) {
    try {
      StabilityAnalysis a(d);
      a.run(range(0, 10, 5));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  StabilityDef d = barge(20, 6, 3, 1.0, 0.5);
  d.compartments.push_back(compartment("mid", Vec3(-2, -3, -1), Vec3(2, 3, 2)));
  StabilityDef unknown = d;
  unknown.flooded = {"engine"};
  EXPECT_NE(message(unknown).find("unknown flooded compartment 'engine'"), std::string::npos) << message(unknown);
  StabilityDef heavy = d;
  heavy.mass = kRho * 20 * 6 * 3 * 1.1;
  EXPECT_NE(message(heavy).find("kg of buoyancy missing"), std::string::npos) << message(heavy);
  StabilityDef holed = d;  // a 16 m intact length cannot carry a 2.9 m draft's weight
  holed.mass = kRho * 20 * 6 * 2.9;
  holed.flooded = {"mid"};
  EXPECT_NE(message(holed).find("flooded compartments"), std::string::npos) << message(holed);
  StabilityDef porous = d;
  porous.compartments[0].permeability = 1.5;
  EXPECT_NE(message(porous).find("permeability must lie in [0, 1], got 1.5"), std::string::npos);
  StabilityDef overfull = d;
  overfull.compartments[0].water_volume = 100;
  EXPECT_NE(message(overfull).find("does not fit"), std::string::npos);
  StabilityDef massless = d;
  massless.mass = 0;
  EXPECT_NE(message(massless).find("mass must be positive"), std::string::npos);
  StabilityAnalysis a(d);
  EXPECT_THROW(a.run({0.0, 10 * kDeg, 5 * kDeg}), Error);
  EXPECT_THROW(a.run({0.0, 100 * kDeg}), Error);
}

}  // namespace
}  // namespace bhydro
