// Flooding core against analytic values (plugin/src/core/flooding/): the water geometry of a
// tilted box, the orifice, door and weir laws, cross-flooding's time constant, exact water
// conservation in waves with several openings, and the definition checks.
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/compartment_geometry.h"
#include "bhydro/error.h"
#include "bhydro/flooding.h"
#include "bhydro/flooding_flows.h"
#include "bhydro/mesh_generators.h"

namespace bhydro {
namespace {

const double rho = kDefaultDensity, g = kDefaultGravity;

// A box between two corners, nx x ny x nz panels per side (makeBox is centred, keel at -draft).
TriangleMesh boxMesh(const Vec3& lo, const Vec3& hi, int nx = 2, int ny = 2, int nz = 2) {
  const Vec3 e = hi - lo;
  TriangleMesh m = makeBox(e.x(), e.y(), 0.5 * e.z(), 0.5 * e.z(), nx, ny, nz);
  m.translate(0.5 * (lo + hi));
  return m;
}

std::vector<Vec3> posed(const TriangleMesh& m, const Pose& pose) {
  std::vector<Vec3> out;
  for (const auto& v : m.vertices) out.push_back(pose.toWorld(v));
  return out;
}

// A box of length Lx, cross-section B x H (y in [-B/2, B/2], z in [0, H] in its axes), rolled by
// phi about x. Below the world plane z = level, while that plane cuts both sides y = +-B/2, the
// section is the trapezoid between the heights h_-, h_+ = (level -+ (B/2) sin phi) / cos phi:
// V = Lx B (h_- + h_+) / 2, centroid y = (h_+ - h_-) B^2 / 12 / (B hm), z = (hm^2 + s^2 B^2 / 12) / (2 hm).
TEST(FloodingTest, TiltedBoxWaterIsExact) {
  const double Lx = 4.0, B = 3.0, H = 2.5, phi = 0.3;
  const TriangleMesh box = boxMesh(Vec3(-Lx / 2, -B / 2, 0), Vec3(Lx / 2, B / 2, H), 3, 3, 4);
  Pose pose;
  pose.orientation = Quat(Eigen::AngleAxisd(phi, Vec3::UnitX()));
  const std::vector<Vec3> w = posed(box, pose);
  for (double level : {0.6, 1.1, 1.7}) {
    const double hm_lo = (level + 0.5 * B * std::sin(phi)) / std::cos(phi);   // at y = -B/2 (world z = y sin + z cos)
    const double hm_hi = (level - 0.5 * B * std::sin(phi)) / std::cos(phi);   // at y = +B/2
    ASSERT_GT(hm_hi, 0.0);
    ASSERT_LT(hm_lo, H);
    const double hm = 0.5 * (hm_lo + hm_hi), s = (hm_hi - hm_lo) / B;
    const double volume = Lx * B * hm;
    const Vec3 centroid_body(0.0, s * B * B / 12.0 / hm, (hm * hm + s * s * B * B / 12.0) / (2.0 * hm));
    const Vec3 centroid = pose.toWorld(centroid_body);
    const ClippedWater c = clipBelowLevel(w, box.triangles, level, true, Vec3(0.3, -0.2, 0.1));
    EXPECT_NEAR(c.volume, volume, 1e-12 * volume) << level;
    EXPECT_NEAR(c.free_surface_area, Lx * B / std::cos(phi), 1e-12 * Lx * B) << level;
    const Vec3 got = Vec3(0.3, -0.2, 0.1) + c.first_moment / c.volume;
    EXPECT_LT((got - centroid).norm(), 1e-12 * H) << level;
    // Inverse: the level for the volume, to 1e-12 relative in volume, from a poor guess.
    const LevelSolution sol = solveLevelForVolume(w, box.triangles, 0.7 * volume, 0.7, box.signedVolume(), -5.0, Vec3::Zero());
    EXPECT_NEAR(sol.level, level, 1e-10) << level;
    EXPECT_NEAR(0.7 * sol.water.volume, 0.7 * volume, 1e-12 * volume) << level;
    EXPECT_LT(sol.evaluations, 12);
  }
  // A corner below the plane: the triangle of legs a = level / sin phi ... under a low level the
  // section is the triangle cut from the corner (y, z) = (+B/2, 0)... at world z_c = (B/2) sin phi
  // (the lowest corner is y = -B/2 for phi > 0: world z = -(B/2) sin phi).
  const double z_corner = -0.5 * B * std::sin(phi);
  const double d = 0.4;  // m above the lowest corner
  // Legs along the bottom (z = 0) and the side (y = -B/2): d / sin(phi) and d / cos(phi).
  const double tri_volume = Lx * 0.5 * (d / std::sin(phi)) * (d / std::cos(phi));
  const ClippedWater c = clipBelowLevel(w, box.triangles, z_corner + d);
  EXPECT_NEAR(c.volume, tri_volume, 1e-12 * tri_volume);
  const LevelSolution sol = solveLevelForVolume(w, box.triangles, tri_volume, 1.0, box.signedVolume(), z_corner, Vec3::Zero());
  EXPECT_NEAR(sol.level, z_corner + d, 1e-10);
  // Empty and full.
  EXPECT_NEAR(solveLevelForVolume(w, box.triangles, 0.0, 1.0, box.signedVolume(), 0.0, Vec3::Zero()).level, z_corner, 1e-12);
  const LevelSolution full = solveLevelForVolume(w, box.triangles, 2 * Lx * B * H, 1.0, box.signedVolume(), 0.0, Vec3::Zero());
  EXPECT_NEAR(full.water.volume, Lx * B * H, 1e-9);
}

TEST(FloodingTest, InsideAndCrossingTests) {
  const TriangleMesh box = boxMesh(Vec3(0, 0, 0), Vec3(2, 1, 1));
  EXPECT_NEAR(windingNumber(box, Vec3(1, 0.5, 0.5)), 1.0, 1e-12);
  EXPECT_NEAR(windingNumber(box, Vec3(3, 0.5, 0.5)), 0.0, 1e-12);
  EXPECT_NEAR(distanceToSurface(box, Vec3(1, 0.5, 1.3)), 0.3, 1e-12);
  EXPECT_NEAR(distanceToSurface(box, Vec3(1, 0.5, 0.8)), 0.2, 1e-12);
  EXPECT_TRUE(insideOrOnSurface(box, Vec3(1, 0.5, 1.0), 1e-9));
  EXPECT_FALSE(insideOrOnSurface(box, Vec3(1, 0.5, 1.01), 1e-9));
  const TriangleMesh touching = boxMesh(Vec3(2, 0, 0), Vec3(3, 1, 1));
  const TriangleMesh crossing = boxMesh(Vec3(0.5, -1, 0.2), Vec3(1.5, 2, 0.8));  // a plus sign
  EXPECT_FALSE(surfacesCross(box, touching, 1e-9));
  EXPECT_FALSE(surfacesCross(touching, box, 1e-9));
  EXPECT_TRUE(surfacesCross(box, crossing, 1e-9) || surfacesCross(crossing, box, 1e-9));
}

TEST(FloodingTest, FlowLaws) {
  // Bernoulli: Q = C_d a sqrt(2 dp / rho), signed.
  EXPECT_NEAR(orificeFlow(0.6, 0.1, rho * g * 2.0, rho), 0.6 * 0.1 * std::sqrt(2 * g * 2.0), 1e-14);
  EXPECT_NEAR(orificeFlow(0.6, 0.1, -rho * g * 2.0, rho), -0.6 * 0.1 * std::sqrt(2 * g * 2.0), 1e-14);
  EXPECT_EQ(orificeFlow(0.6, 0.1, 0.0, rho), 0.0);
  // Free weir q = C_d (2/3) sqrt(2 g) h^(3/2); equal heads: no flow; dry crest: none.
  EXPECT_NEAR(weirFlowPerLength(0.6, 0.3, -1.0, g), 0.6 * 2.0 / 3.0 * std::sqrt(2 * g) * std::pow(0.3, 1.5), 1e-14);
  EXPECT_NEAR(weirFlowPerLength(0.6, -1.0, 0.3, g), -0.6 * 2.0 / 3.0 * std::sqrt(2 * g) * std::pow(0.3, 1.5), 1e-14);
  EXPECT_EQ(weirFlowPerLength(0.6, 0.2, 0.2, g), 0.0);
  EXPECT_EQ(weirFlowPerLength(0.6, -0.2, -0.1, g), 0.0);
}

ForceContext contextAt(double t, double dt, const WaveField* waves, const Pose& pose = {}) {
  ForceContext c;
  c.time = t;
  c.dt = dt;
  c.waves = waves;
  c.state.pose = pose;
  return c;
}

// One box compartment `name` between lo and hi with one hole to the sea at its bottom centre.
FloodingDef boxWithBottomHole(const std::string& name, const Vec3& lo, const Vec3& hi, double area) {
  FloodingDef def;
  CompartmentDef c;
  c.name = name;
  c.mesh = boxMesh(lo, hi);
  def.compartments.push_back(c);
  OpeningDef hole;
  hole.name = "hole";
  hole.from = name;
  hole.position = Vec3(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), lo.z());
  hole.area = area;
  def.openings.push_back(hole);
  return def;
}

// A tank of plan 2 x 2 m, z in [0, 3], 1.5 m of water, draining to dry air: through a door of
// height 1 m (z in [1, 2]) whose lower half is under the inside level the flow is
// C_d w sqrt(2 g) (2/3) h^(3/2) (Torricelli over the wet height h = 0.5 m); over an edge (crest at
// z = 1.2) the free weir C_d (2/3) sqrt(2 g) L h^(3/2), h = 0.3 m; the weight acts at the water's
// centroid (1, 1, 0.75) shifted by the pose.
TEST(FloodingTest, DoorWeirAndWeight) {
  FloodingDef def;
  CompartmentDef tank;
  tank.name = "tank";
  tank.mesh = boxMesh(Vec3(0, 0, 0), Vec3(2, 2, 3));
  tank.water_volume = 6.0;
  def.compartments.push_back(tank);
  OpeningDef door;
  door.name = "door";
  door.from = "tank";
  door.position = Vec3(2, 1, 1.5);
  door.area = 0.8;  // width 0.8 m over the height 1 m
  door.height = 1.0;
  def.openings.push_back(door);
  WeirEdgeDef edge;
  edge.name = "sill";
  edge.from = "tank";
  edge.a = Vec3(0, 0.5, 1.2);
  edge.b = Vec3(0, 1.5, 1.2);
  def.edges.push_back(edge);
  def.validate(boxMesh(Vec3(-1, -1, -1), Vec3(3, 3, 4)), "test");
  // Sea far below: the wave field holds only dry air at these heights.
  Pose pose;
  pose.position = Vec3(10, 0, 50);
  FloodingModel model(def, Pose{}, rho, g);
  const WaveField calm;
  const Wrench w = model.compute(contextAt(0.0, 1e-3, &calm, pose));
  const double door_flow = 0.6 * 0.8 * std::sqrt(2 * g) * (2.0 / 3.0) * std::pow(0.5, 1.5);
  EXPECT_NEAR(-model.openingFlow(0), door_flow, 1e-3 * door_flow);
  const double weir_flow = 0.6 * (2.0 / 3.0) * std::sqrt(2 * g) * 1.0 * std::pow(0.3, 1.5);
  EXPECT_NEAR(-model.openingFlow(1), weir_flow, 1e-12 * weir_flow);
  EXPECT_NEAR(model.compartment(0).level, 51.5, 1e-12);
  EXPECT_NEAR(w.force.z(), -rho * g * 6.0, 1e-9);
  const Vec3 arm = Vec3(1, 1, 0.75);  // water centroid relative to the CG (the pose's origin)
  EXPECT_LT((w.moment - arm.cross(w.force)).norm(), 1e-9 * rho * g);
}

// Two tanks of plan areas A1, A2 joined at the bottom by an orifice a: the level difference
// D = h1 - h2 obeys dD/dt = -C_d a sqrt(2 g D) (1/A1 + 1/A2), so sqrt(D) falls linearly and the
// levels meet at T = 2 sqrt(D0) / (C_d a sqrt(2 g) (1/A1 + 1/A2)); D < 1 % D0 at t = 0.9 T.
TEST(FloodingTest, CrossFloodingTimeConstant) {
  const double A1 = 2.0 * 2.0, A2 = 3.0 * 2.0, a = 0.01, cd = 0.6;
  FloodingDef def;
  CompartmentDef c1, c2;
  c1.name = "a";
  c1.mesh = boxMesh(Vec3(-2, 0, 0), Vec3(0, 2, 3));
  c1.water_volume = A1 * 2.0;
  c2.name = "b";
  c2.mesh = boxMesh(Vec3(0, 0, 0), Vec3(3, 2, 3));
  c2.water_volume = A2 * 0.5;
  def.compartments = {c1, c2};
  OpeningDef o;
  o.name = "valve";
  o.from = "b";
  o.to = "a";
  o.position = Vec3(0, 1, 0);
  o.area = a;
  o.discharge_coefficient = cd;
  def.openings.push_back(o);
  def.validate(boxMesh(Vec3(-3, -1, -1), Vec3(4, 3, 4)), "test");
  FloodingModel model(def, Pose{}, rho, g);
  const WaveField calm;
  const double d0 = 1.5, k = cd * a * std::sqrt(2 * g) * (1 / A1 + 1 / A2);
  const double t_meet = 2.0 * std::sqrt(d0) / k;
  const double dt = 0.01;
  double t = 0.0, t_one_percent = -1.0, worst = 0.0;
  const double v_total = c1.water_volume + c2.water_volume;
  while (t < 1.2 * t_meet) {
    const ForceContext c = contextAt(t, dt, &calm);
    model.compute(c);
    model.endStep(contextAt(t + dt, dt, &calm));
    t += dt;
    const double d = model.compartment(0).level - model.compartment(1).level;
    if (t < 0.95 * t_meet) {
      const double exact = std::pow(std::sqrt(d0) - 0.5 * k * t, 2);
      worst = std::max(worst, std::abs(d - exact) / d0);
    }
    if (t_one_percent < 0 && d < 0.01 * d0) t_one_percent = t;
    ASSERT_GE(d, -1e-9) << "overshoot at t = " << t;
  }
  RecordProperty("t_one_percent_over_expected", std::to_string(t_one_percent / (0.9 * t_meet)));
  RecordProperty("worst_difference_over_d0", std::to_string(worst));
  EXPECT_NEAR(t_one_percent, 0.9 * t_meet, 0.02 * 0.9 * t_meet);
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(model.waterVolume(), v_total, 1e-12 * v_total);
  EXPECT_NEAR(model.compartment(0).level, model.compartment(1).level, 1e-6);
}

// A hold and a deck (open to the sky) in a rolling, heaving body in regular beam waves, with a
// sea hole, a door between them, a freeing port and a bulwark edge to the sea, and a pipe: the
// water that came in from the sea (the flows summed here, step by step) equals the change of
// the water on board to round-off, and no compartment is ever below empty or above full.
TEST(FloodingTest, ConservationInWavesWithSeveralOpenings) {
  FloodingDef def;
  CompartmentDef hold, wing, deck;
  hold.name = "hold";
  hold.mesh = boxMesh(Vec3(-4, -3, -2), Vec3(4, 1, 1), 4, 3, 3);
  hold.permeability = 0.9;
  wing.name = "wing";
  wing.mesh = boxMesh(Vec3(-4, 1, -2), Vec3(4, 3, 1), 4, 2, 3);
  wing.water_volume = 5.0;
  deck.name = "deck";
  deck.mesh = boxMesh(Vec3(-4, -3, 1), Vec3(4, 3, 2.5), 4, 3, 2);
  def.compartments = {hold, wing, deck};
  const auto opening = [](std::string name, std::string from, std::string to, Vec3 p, double area, double height) {
    OpeningDef o;
    o.name = name;
    o.from = from;
    o.to = to;
    o.position = p;
    o.area = area;
    o.height = height;
    return o;
  };
  def.openings = {opening("hole", "hold", "sea", Vec3(0, -3, -1.5), 0.3, 0.0),
                  opening("pipe", "wing", "hold", Vec3(-3, 1, -2), 0.05, 0.0),
                  opening("hatch", "deck", "hold", Vec3(2, -1, 1), 0.5, 0.0),
                  opening("port", "deck", "sea", Vec3(0, 3, 1.25), 0.4, 0.5)};
  WeirEdgeDef bulwark;
  bulwark.name = "bulwark";
  bulwark.from = "deck";
  bulwark.a = Vec3(-4, -3, 1.8);
  bulwark.b = Vec3(4, -3, 1.8);
  def.edges.push_back(bulwark);
  def.validate(boxMesh(Vec3(-5, -3, -2), Vec3(5, 3, 2.5)), "test");
  FloodingModel model(def, Pose{}, rho, g);
  const WaveField waves = WaveField::regular({}, 1.5, 1.0, 0.5 * kPi);
  const double dt = 0.01;
  double sea_in = 0.0;
  const double v0 = model.waterVolume();
  double v_max = 0.0;
  for (int i = 0; i < 6000; ++i) {
    const double t = i * dt;
    const auto pose_at = [](double time) {
      Pose p;
      p.position = Vec3(0, 0, 0.8 * std::sin(0.9 * time));
      p.orientation = Quat(Eigen::AngleAxisd(0.25 * std::sin(0.7 * time), Vec3::UnitX()));
      return p;
    };
    model.compute(contextAt(t, dt, &waves, pose_at(t)));
    for (std::size_t k = 0; k < model.openingCount(); ++k)
      if (k == 0 || k == 3 || k == 4) sea_in += model.openingFlow(k) * dt;  // the openings to the sea
    model.endStep(contextAt(t + dt, dt, &waves, pose_at(t + dt)));
    for (std::size_t c = 0; c < model.compartmentCount(); ++c) {
      ASSERT_GE(model.compartment(c).volume, -1e-12 * model.compartmentCapacity(c)) << c << " at t = " << t;
      ASSERT_LE(model.compartment(c).volume, model.compartmentCapacity(c) * (1 + 1e-12)) << c << " at t = " << t;
    }
    v_max = std::max(v_max, model.waterVolume());
  }
  EXPECT_GT(v_max, v0 + 20.0);  // the sea did come in
  const double scale = std::max(v_max, 1.0);
  RecordProperty("conservation_error_relative", std::to_string(std::abs(model.waterVolume() - v0 - sea_in) / scale));
  RecordProperty("max_water_m3", std::to_string(v_max));
  EXPECT_NEAR(model.waterVolume() - v0, sea_in, 1e-12 * scale);
  EXPECT_NEAR(model.seaInflowVolume(), sea_in, 1e-12 * scale);
}

// Stability limit: a hole of 1 m^2 in a 0.2 x 0.2 m trunk 1 m under the sea, dt = 0.1 s: one
// unlimited step would move 0.27 m^3, seven times what fills the trunk to the sea's level.
// Limited, the level reaches the sea's and stays there, never above it.
TEST(FloodingTest, LargeHoleInSmallCompartmentDoesNotOvershoot) {
  const FloodingDef def = boxWithBottomHole("trunk", Vec3(-0.1, -0.1, -1), Vec3(0.1, 0.1, 1), 1.0);
  FloodingModel model(def, Pose{}, rho, g);
  const WaveField calm;
  for (int i = 0; i < 50; ++i) {
    model.compute(contextAt(i * 0.1, 0.1, &calm));
    model.endStep(contextAt((i + 1) * 0.1, 0.1, &calm));
    ASSERT_LE(model.compartment(0).level, 1e-9) << "step " << i;
  }
  EXPECT_NEAR(model.compartment(0).level, 0.0, 1e-9);
  EXPECT_NEAR(model.compartment(0).volume, 0.04, 1e-10);
}

// An unvented compartment (Ruponen 2007's air pocket, isothermal): a 2 x 2 x 3 m box, z in
// [-2, 1], holed at its bottom 2 m below calm water, traps its 12 m^3 of air at p0. The water
// rises by x until the pressures meet at the hole, rho g (2 - x) = p0 (V0 / V_air - 1) with
// V_air = 4 (3 - x) (Boyle: p V = p0 V0), far short of the vented compartment's 2 m.
TEST(FloodingTest, TrappedAirObeysBoyle) {
  FloodingDef def = boxWithBottomHole("tank", Vec3(-1, -1, -2), Vec3(1, 1, 1), 0.01);
  def.compartments[0].vented = false;
  FloodingModel model(def, Pose{}, rho, g);
  const WaveField calm;
  const double dt = 0.01;
  for (int i = 0; i < 60000; ++i) {
    model.compute(contextAt(i * dt, dt, &calm));
    model.endStep(contextAt((i + 1) * dt, dt, &calm));
  }
  const double p0 = 101325.0, v0 = 12.0;
  double lo = 0.0, hi = 2.0;  // x: the rise; the pressure balance changes sign once in [0, 2]
  for (int i = 0; i < 200; ++i) {
    const double x = 0.5 * (lo + hi);
    (rho * g * (2 - x) - p0 * (v0 / (4 * (3 - x)) - 1) > 0 ? lo : hi) = x;
  }
  const double rise = 0.5 * (lo + hi);
  RecordProperty("rise", std::to_string(model.compartment(0).level + 2));
  RecordProperty("rise_boyle", std::to_string(rise));
  EXPECT_GT(rise, 0.4);
  EXPECT_LT(rise, 0.7);
  EXPECT_NEAR(model.compartment(0).level + 2.0, rise, 1e-6);
  EXPECT_NEAR(model.compartment(0).air_pressure, p0 * (v0 / (4 * (3 - rise)) - 1), 1e-2);
}

// Definitions: each mistake is an Error naming the field and its value.
class FloodingValidateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hull = boxMesh(Vec3(-10, -3, -1), Vec3(10, 3, 2));
    def = boxWithBottomHole("hold", Vec3(-2, -3, -1), Vec3(2, 3, 2), 0.5);
  }
  std::string error() const {
    try {
      def.validate(hull, "scene 's.json': bodies[0]");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  TriangleMesh hull;
  FloodingDef def;
};

TEST_F(FloodingValidateTest, GoodDefinitionPasses) { EXPECT_EQ(error(), ""); }

TEST_F(FloodingValidateTest, EachMistakeNamesItsField) {
  const auto expect = [&](auto change, const std::string& field, const std::string& value) {
    FloodingDef saved = def;
    change(def);
    const std::string e = error();
    EXPECT_NE(e.find("scene 's.json': bodies[0]." + field), std::string::npos) << e;
    EXPECT_NE(e.find(value), std::string::npos) << e;
    def = saved;
  };
  expect([](FloodingDef& d) { d.openings[0].position = Vec3(5, 0, -1); }, "openings[0].position", "[5, 0, -1]");
  expect([](FloodingDef& d) { d.compartments[0].mesh.triangles.pop_back(); }, "compartments[0].mesh", "open");
  expect([](FloodingDef& d) { d.compartments[0].mesh.translate(Vec3(0, 0, 0.5)); }, "compartments[0].mesh", "sticks out");
  expect([](FloodingDef& d) { d.compartments[0].mesh.translate(Vec3(9, 0, 0)); d.openings[0].position.x() = 9; },
         "compartments[0].mesh", "sticks out");
  expect(
      [](FloodingDef& d) {
        CompartmentDef c = d.compartments[0];
        c.name = "other";
        c.mesh = boxMesh(Vec3(1, -3, -1), Vec3(5, 3, 2));
        d.compartments.push_back(c);
      },
      "compartments[1]", "overlaps");
  expect([](FloodingDef& d) { d.compartments[0].permeability = 1.5; }, "compartments[0].permeability", "1.5");
  expect([](FloodingDef& d) { d.compartments[0].permeability = -0.1; }, "compartments[0].permeability", "-0.1");
  expect([](FloodingDef& d) { d.openings[0].to = "engine"; }, "openings[0].to", "engine");
  expect([](FloodingDef& d) { d.openings[0].from = "engine"; }, "openings[0].from", "engine");
  expect([](FloodingDef& d) { d.openings[0].area = -0.2; }, "openings[0].area", "-0.2");
  expect([](FloodingDef& d) { d.compartments[0].water_volume = -1; }, "compartments[0].water_volume", "-1");
  expect([](FloodingDef& d) { d.compartments[0].water_volume = 100; }, "compartments[0].water_volume", "72");
  expect([](FloodingDef& d) { d.openings[0].discharge_coefficient = 1.2; }, "openings[0].discharge_coefficient", "1.2");
  expect([](FloodingDef& d) { d.openings[0].opens_at = 5, d.openings[0].closes_at = 2; }, "openings[0].closes_at", "2 s");
  expect([](FloodingDef& d) { d.compartments[0].name = "sea"; }, "compartments[0].name", "sea");
  expect(
      [](FloodingDef& d) {
        WeirEdgeDef e;
        e.name = "sill";
        e.from = "hold";
        e.a = Vec3(0, 0, 2);
        e.b = Vec3(0, 9, 2);
        d.edges.push_back(e);
      },
      "edges[0].b", "[0, 9, 2]");
  expect(
      [](FloodingDef& d) {
        d.damage.enabled = true;
        d.damage.hole_area = -1;
        d.damage.impulse_threshold = 10;
      },
      "damage.hole_area", "-1");
}

// The water mesh for drawing: the compartment clipped below its level, closed by the free
// surface; its enclosed volume is the water's (a rolled box, permeability 0.8).
TEST(FloodingTest, WaterMeshEnclosesTheWater) {
  FloodingDef def;
  CompartmentDef c;
  c.name = "hold";
  c.mesh = boxMesh(Vec3(-2, -1.5, -1), Vec3(2, 1.5, 1), 3, 3, 3);
  c.permeability = 0.8;
  c.water_volume = 4.0;
  def.compartments.push_back(c);
  FloodingModel model(def, Pose{}, rho, g);
  Pose pose;
  pose.position = Vec3(1, 2, -0.5);
  pose.orientation = Quat(Eigen::AngleAxisd(0.35, Vec3(1, 0.2, 0).normalized()));
  const WaveField calm;
  model.compute(contextAt(0.0, 0.01, &calm, pose));
  const TriangleMesh water = model.waterMesh(0, pose);
  EXPECT_NEAR(water.signedVolume(), 4.0 / 0.8, 1e-9);
  for (const auto& v : water.vertices) EXPECT_LE(v.z(), model.compartment(0).level + 1e-12);
}

// Holes opened at run time go into the compartment that contains the point, or none.
TEST(FloodingTest, OpenHoleFindsItsCompartment) {
  FloodingDef def;
  CompartmentDef a, b;
  a.name = "fore";
  a.mesh = boxMesh(Vec3(0, -1, -1), Vec3(2, 1, 1));
  b.name = "aft";
  b.mesh = boxMesh(Vec3(-2, -1, -1), Vec3(0, 1, 1));
  def.compartments = {a, b};
  def.damage.enabled = true;
  FloodingModel model(def, Pose{}, rho, g);
  EXPECT_EQ(model.openingCount(), 0u);
  EXPECT_EQ(model.openHole(Vec3(-1, -1, -0.5), 0.1, 3.0), 0);  // on aft's side wall
  EXPECT_EQ(model.openHole(Vec3(1.5, 0.2, 0.0), 0.1, 3.0), 1);
  EXPECT_EQ(model.openHole(Vec3(9, 0, 0), 0.1, 3.0), -1);
  // Sea at z = 0 outside: the aft hole floods aft only once it is open.
  const WaveField calm;
  Pose pose;
  model.compute(contextAt(2.0, 0.01, &calm, pose));
  EXPECT_EQ(model.openingFlow(0), 0.0);
  model.compute(contextAt(3.5, 0.01, &calm, pose));
  EXPECT_NEAR(model.openingFlow(0), 0.6 * 0.1 * std::sqrt(2 * g * 0.5), 1e-9);
  model.endStep(contextAt(3.51, 0.01, &calm, pose));
  EXPECT_GT(model.compartment(1).volume, 0.0);
  EXPECT_EQ(model.compartment(0).volume, 0.0);
  std::vector<double> values;
  model.channelValues(values);
  EXPECT_EQ(values.size(), model.channelNames().size());
  EXPECT_EQ(model.channelNames().back(), "damage.flow");
  EXPECT_EQ(values[values.size() - 2], 2.0);
}

}  // namespace
}  // namespace bhydro
