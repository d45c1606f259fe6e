// Flooding through scenes and the Simulation (scene keys compartments, openings, edges, damage;
// plugin/src/bullet/scene_parser.cpp, simulation.cpp, csv_recorder.cpp): Torricelli filling of a
// held box, the lost buoyancy of a holed barge, slack water's free-surface effect without
// making roll grow, the CSV channels and the errors of bad scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bhydro/csv_recorder.h"
#include "bhydro/error.h"
#include "bhydro/flooding.h"
#include "bhydro/scene.h"
#include "bhydro/stability.h"
#include "reference/torricelli_filling.h"

namespace bhydro {
namespace {

const double rho = kDefaultDensity, g = kDefaultGravity;

FloodingModel& floodingOf(Simulation& sim) {
  FloodingModel* m = sim.hydro().bodies()[0]->findForceModel<FloodingModel>();
  if (!m) throw Error("no flooding model");
  return *m;
}

// A 6 x 6 x 4 m box held fixed ("dofs": []) at 2 m draft, a 2 x 2 m compartment (A_c = 4 m^2)
// from the keel to 1 m above the sea, a hole of a = 0.04 m^2 in its bottom at h_out = 2 m below
// calm water. The water height h above the hole follows Torricelli,
//   sqrt(h_out - h) = sqrt(h_out) - C_d a sqrt(2 g) t / (2 A_c),
// checked within 0.5 % of h until the compartment holds 95 % of its final water A_c h_out; the
// flows summed step by step equal the water on board to 1e-9.
TEST(FloodingSceneTest, TorricelliFilling) {
  const SceneDef scene = parseScene(R"({
    "bodies": [{"name": "box", "mesh": {"generator": "box", "length": 6, "beam": 6, "draft": 2, "freeboard": 2},
      "mass": 73800, "dofs": [],
      "compartments": [{"name": "tank", "box": {"min": [-1, -1, -2], "max": [1, 1, 1]}}],
      "openings": [{"name": "hole", "from": "tank", "position": [0, 0, -2], "area": 0.04, "discharge_coefficient": 0.6}]}],
    "dt": 0.01, "duration": 90})",
                                    "torricelli.json");
  Simulation sim(scene);
  const double a_c = 4.0, h_out = 2.0;
  reference::TorricelliFillingDef def;
  def.compartment_area = a_c, def.hole_area = 0.04, def.discharge_coefficient = 0.6, def.hole_depth = h_out;
  def.max_time = 100.0;
  const reference::TorricelliFilling r = reference::runTorricelliFilling(sim, def);
  FloodingModel& m = floodingOf(sim);
  RecordProperty("worst_relative_error_of_h", std::to_string(r.worst_relative_error));
  RecordProperty("conservation_relative", std::to_string(std::abs(r.summed_flow_volume - r.volume) / r.volume));
  EXPECT_GT(r.steps, 5000);
  EXPECT_LT(r.worst_relative_error, 0.005);
  EXPECT_NEAR(r.summed_flow_volume, r.volume, 1e-9 * r.volume);
  EXPECT_NEAR(m.compartment(0).level + h_out, r.volume / a_c, 1e-9);
}

// The box barge 20 x 6 x 3 m floating at 1 m draft, a full-breadth midship compartment 4 m long
// open to the sea at the keel: lost buoyancy, the intact waterplane less the compartment's,
// carries the weight, draft 1 x 20 / 16 = 1.25 m (within 0.5 %), level with the sea inside.
// Linear drag damps the motion (Bullet's own velocity damping would bias the equilibrium: it
// damps the hydrodynamic impulse of each substep but not gravity, and the barge would rest at
// 1.259 m).
TEST(FloodingSceneTest, LostBuoyancyFullBreadth) {
  const SceneDef scene = parseScene(R"({
    "bodies": [{"name": "barge", "mesh": {"generator": "box", "length": 20, "beam": 6, "draft": 1, "freeboard": 2},
      "mass": 123000, "cg": [0, 0, 0.5], "dofs": ["heave", "roll", "pitch"],
      "forces": {"drag": {"linear": [0, 0, 3e5, 1e6, 1e7, 0]}},
      "compartments": [{"name": "midship", "box": {"min": [-2, -3, -1], "max": [2, 3, 2]}}],
      "openings": [{"name": "breach", "from": "midship", "position": [0, 0, -1], "area": 1.0}]}],
    "dt": 0.02, "duration": 200})",
                                    "lost_buoyancy.json");
  Simulation sim(scene);
  FloodingModel& m = floodingOf(sim);
  while (sim.time() < 60.0) sim.step();
  const double draft = 1.0 - sim.hydro().bodies()[0]->meshPose().position.z();
  RecordProperty("draft", std::to_string(draft));
  EXPECT_NEAR(draft, 1.25, 0.005 * 1.25);
  EXPECT_NEAR(m.compartment(0).level, 0.0, 0.005);
  EXPECT_NEAR(m.compartment(0).volume, 4 * 6 * 1.25, 0.005 * 30);
}

// The same barge with a half-breadth compartment (4 m long, y in [0, 3]) open at the keel: the
// time domain settles to the damaged equilibrium of the static calculation (StabilityAnalysis,
// lost buoyancy; bhydro stability) within 0.2 deg of heel and 1 % of draft.
TEST(FloodingSceneTest, LostBuoyancyHalfBreadthMatchesStabilityEquilibrium) {
  const SceneDef scene = parseScene(R"({
    "bodies": [{"name": "barge", "mesh": {"generator": "box", "length": 20, "beam": 6, "draft": 1, "freeboard": 2},
      "mass": 123000, "cg": [0, 0, 0.5], "dofs": ["heave", "roll", "pitch"],
      "forces": {"drag": {"linear": [0, 0, 3e5, 1e6, 1e7, 0]}},
      "compartments": [{"name": "side", "box": {"min": [-2, 0, -1], "max": [2, 3, 2]}}],
      "openings": [{"name": "breach", "from": "side", "position": [0, 1.5, -1], "area": 1.0}]}],
    "dt": 0.02, "duration": 200})",
                                    "half_breadth.json");
  StabilityDef def;
  def.hull = buildMesh(scene.bodies[0].mesh);
  def.mass = scene.bodies[0].mass;
  def.cg = scene.bodies[0].cg;
  def.compartments = scene.bodies[0].flooding.compartments;
  def.flooded = {"side"};
  def.method = FloodingMethod::LostBuoyancy;
  StabilityAnalysis analysis(def);
  const HeeledFloatation eq = analysis.equilibrium();
  ASSERT_LT(eq.heel, -1.0 * kPi / 180) << "the flooded +y side goes down";

  Simulation sim(scene);
  while (sim.time() < 80.0) sim.step();
  const Pose mesh_pose = sim.hydro().bodies()[0]->meshPose();
  const double heel = rollPitchYawFromQuaternion(mesh_pose.orientation)[0];
  const double draft = 1.0 - mesh_pose.position.z(), draft_static = 1.0 + eq.sinkage;
  RecordProperty("heel_deg", std::to_string(heel * 180 / kPi));
  RecordProperty("heel_static_deg", std::to_string(eq.heel * 180 / kPi));
  RecordProperty("draft", std::to_string(draft));
  RecordProperty("draft_static", std::to_string(draft_static));
  EXPECT_NEAR(heel * 180 / kPi, eq.heel * 180 / kPi, 0.2);
  EXPECT_NEAR(draft, draft_static, 0.01 * draft_static);
  EXPECT_NEAR(floodingOf(sim).compartment(0).level, 0.0, 0.01);
}

// Upward zero crossings of roll: the mean period over the record and the successive peaks.
struct RollRecord {
  double period = 0.0;
  std::vector<double> peaks;
};
RollRecord rollOf(Simulation& sim, double duration) {
  RollRecord r;
  std::vector<double> crossings;
  double previous = 0.0, previous_t = 0.0, peak = 0.0;
  bool first = true;
  while (sim.time() < duration) {
    sim.step();
    const double roll = rollPitchYawFromQuaternion(sim.hydro().bodies()[0]->meshPose().orientation)[0];
    const double t = sim.time();
    if (!first && previous < 0.0 && roll >= 0.0) {
      crossings.push_back(previous_t + (t - previous_t) * (-previous) / (roll - previous));
      if (peak > 0.0) r.peaks.push_back(peak);
      peak = 0.0;
    }
    peak = std::max(peak, std::abs(roll));
    previous = roll, previous_t = t, first = false;
  }
  if (crossings.size() >= 2) r.period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  return r;
}

std::string rollScene(bool slack) {
  // The same displacement (120 m^3) with and without 12 m^3 of slack water (0.5 m deep in a
  // closed 4 x 6 m compartment): the body's own mass makes up the difference.
  const std::string mass = slack ? "110700" : "123000";
  const std::string compartment = slack ? R"(, "compartments": [{"name": "tank", "box": {"min": [-2, -3, -1], "max": [2, 3, 2]},
      "water_volume": 12}])"
                                        : "";
  return R"({"bodies": [{"name": "barge", "mesh": {"generator": "box", "length": 20, "beam": 6, "draft": 1, "freeboard": 2},
      "mass": )" + mass + R"(, "cg": [0, 0, 0.5], "orientation_deg": [2, 0, 0], "dofs": ["heave", "roll"],
      "forces": {"roll_damping": {"linear": 100000}})" + compartment + R"(}], "dt": 0.005, "duration": 40})";
}

// Passivity and the free-surface effect: slack water in a closed compartment keeps roll
// decaying (every peak below the one before), and lengthens the period as the quasi-static
// free-surface correction says: GM_fluid = KB + BM - KG - i_fs / V, with KG the combined centre
// of the body (108 m^3 at 1.5 m) and the water (12 m^3 at 0.25 m above the keel) and
// i_fs = 4 x 6^3 / 12 = 72 m^4, V = 120 m^3; intact GM = 0.5 + 3 - 1.5 = 2. The periods
// 2 pi sqrt(I44 / (rho g V GM)) (the water adds weight, not inertia: docs/theory-flooding.md)
// then stand in the ratio sqrt((I_slack / GM_slack) / (I_intact / GM_intact)), within 2 %.
TEST(FloodingSceneTest, SlackWaterDecaysAndLengthensRoll) {
  Simulation intact(parseScene(rollScene(false), "intact.json"));
  Simulation slack(parseScene(rollScene(true), "slack.json"));
  const RollRecord a = rollOf(intact, 30.0), b = rollOf(slack, 30.0);
  ASSERT_GE(b.peaks.size(), 5u);
  for (std::size_t i = 1; i < b.peaks.size(); ++i) EXPECT_LT(b.peaks[i], b.peaks[i - 1]) << i;
  for (std::size_t i = 1; i < a.peaks.size(); ++i) EXPECT_LT(a.peaks[i], a.peaks[i - 1]) << i;
  const double inertia_intact = 123000.0 / 12 * (36 + 9), inertia_slack = 110700.0 / 12 * (36 + 9);
  const double kg = (108 * 1.5 + 12 * 0.25) / 120.0;
  const double gm_slack = 0.5 + 3.0 - kg - 72.0 / 120.0, gm_intact = 2.0;
  const double ratio = std::sqrt((inertia_slack / gm_slack) / (inertia_intact / gm_intact));
  RecordProperty("period_ratio", std::to_string(b.period / a.period));
  RecordProperty("period_ratio_expected", std::to_string(ratio));
  RecordProperty("period_intact", std::to_string(a.period));
  EXPECT_NEAR(b.period / a.period, ratio, 0.02 * ratio);
  EXPECT_NEAR(floodingOf(slack).compartment(0).volume, 12.0, 1e-12);
}

TEST(FloodingSceneTest, CsvHasCompartmentAndOpeningColumns) {
  Simulation sim(parseScene(R"({
    "bodies": [{"name": "barge", "mesh": {"generator": "box", "length": 20, "beam": 6, "draft": 1, "freeboard": 2},
      "mass": 123000, "cg": [0, 0, 0.5],
      "compartments": [{"name": "hold", "box": {"min": [-2, -3, -1], "max": [2, 3, 2]}, "permeability": 0.85}],
      "openings": [{"name": "breach", "from": "hold", "position": [0, -3, -0.5], "area": 0.2}],
      "edges": [{"name": "coaming", "from": "hold", "a": [-2, 0, 2], "b": [2, 0, 2]}],
      "damage": {"impulse_threshold": 1e5, "hole_area": 0.1}}], "dt": 0.01})",
                            "csv.json"));
  for (int i = 0; i < 10; ++i) sim.step();
  const CsvRecorder csv(sim.hydro());
  const auto& cols = csv.columns();
  const auto at = [&](const std::string& name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    EXPECT_NE(it, cols.end()) << name;
    return it - cols.begin();
  };
  const std::vector<double> row = csv.row();
  ASSERT_EQ(row.size(), cols.size());
  FloodingModel& m = floodingOf(sim);
  EXPECT_EQ(row[at("barge.hold.volume")], m.compartment(0).volume);
  EXPECT_GT(row[at("barge.hold.volume")], 0.0);
  EXPECT_EQ(row[at("barge.hold.level")], m.compartment(0).level);
  EXPECT_EQ(row[at("barge.breach.flow")], m.openingFlow(0));
  EXPECT_GT(row[at("barge.breach.flow")], 0.0);
  EXPECT_EQ(row[at("barge.coaming.flow")], 0.0);
  EXPECT_EQ(row[at("barge.damage.holes")], 0.0);
  // The wrench is that of the last substep's start, before its flow Q dt came in.
  const double before = m.compartment(0).volume - m.openingFlow(0) * 0.01;
  EXPECT_NEAR(row[at("barge.flooding.fz")], -rho * g * before, 1e-9 * rho * g * before);
  at("barge.damage.flow");
}

// A compartment from a mesh generator, moved by "offset", and one from a box: both closed,
// inside the hull, touching without overlapping; capacities permeability x volume.
TEST(FloodingSceneTest, GeneratorCompartmentWithOffset) {
  Simulation sim(parseScene(R"({
    "bodies": [{"name": "barge", "mesh": {"generator": "box", "length": 20, "beam": 6, "draft": 1, "freeboard": 2},
      "mass": 123000, "cg": [0, 0, 0.5],
      "compartments": [
        {"name": "fore", "mesh": {"generator": "box", "length": 4, "beam": 6, "draft": 1, "freeboard": 2, "nx": 2, "ny": 3, "nz": 2},
         "offset": [5, 0, 0], "permeability": 0.6, "water_volume": 10},
        {"name": "mid", "box": {"min": [-3, -3, -1], "max": [3, 3, 2]}}]}], "dt": 0.01})",
                            "generator.json"));
  FloodingModel& m = floodingOf(sim);
  ASSERT_EQ(m.compartmentCount(), 2u);
  EXPECT_NEAR(m.compartmentCapacity(0), 0.6 * 4 * 6 * 3, 1e-9);
  EXPECT_NEAR(m.compartmentCapacity(1), 6 * 6 * 3, 1e-9);
  sim.step();
  // 10 m^3 of water at permeability 0.6 over 4 x 6 m: 10 / (0.6 x 24) m above the keel.
  const double keel = sim.hydro().bodies()[0]->meshPose().position.z() - 1.0;
  EXPECT_NEAR(m.compartment(0).level - keel, 10.0 / (0.6 * 24.0), 1e-3);
}

// Bad scenes: clear errors naming the file and the field.
TEST(FloodingSceneTest, BadScenesNameTheField) {
  const auto error_of = [](const std::string& body_keys) {
    try {
      parseScene(R"({"bodies": [{"name": "barge", "mesh": {"generator": "box", "length": 20, "beam": 6, "draft": 1,
          "freeboard": 2}, "mass": 123000, )" + body_keys + "}]}",
                 "bad.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string hold = R"("compartments": [{"name": "hold", "box": {"min": [-2, -3, -1], "max": [2, 3, 2]})";
  const auto expect = [&](const std::string& keys, const std::string& field, const std::string& value) {
    const std::string e = error_of(keys);
    EXPECT_NE(e.find("scene 'bad.json': bodies[0]." + field), std::string::npos) << field << ": " << e;
    EXPECT_NE(e.find(value), std::string::npos) << field << ": " << e;
  };
  expect(hold + R"(, "permeability": 1.2}])", "compartments[0].permeability", "1.2");
  expect(hold + R"(}], "openings": [{"name": "o", "from": "hold", "to": "engine", "position": [0, 0, -1], "area": 1}])",
         "openings[0].to", "engine");
  expect(hold + R"(}], "openings": [{"name": "o", "from": "hold", "position": [0, 0, -1], "area": -1}])", "openings[0].area", "-1");
  expect(hold + R"(}], "openings": [{"name": "o", "from": "hold", "position": [6, 0, -1], "area": 1}])",
         "openings[0].position", "[6, 0, -1]");
  expect(R"("compartments": [{"name": "hold", "box": {"min": [-2, -3, -1], "max": [2, 3, 3]}}])", "compartments[0].mesh",
         "sticks out");
  expect(hold + R"(}, {"name": "aft", "box": {"min": [-4, -3, -1], "max": [0, 3, 2]}}])", "compartments[1]", "overlaps");
  expect(hold + R"(, "volume": 3}])", "compartments[0].volume", "not a known key");
  expect(hold + R"(}], "openings": [{"name": "o.p", "from": "hold", "position": [0, 0, -1], "area": 1}])",
         "openings[0].name", "o.p");
  expect(R"("compartments": [{"name": "hold", "box": {"min": [2, -3, -1], "max": [-2, 3, 2]}}])", "compartments[0].box.max",
         "must exceed");
  expect(hold + R"(}], "damage": {"impulse_threshold": 0, "hole_area": 0.1})", "damage.impulse_threshold", "0");
}

}  // namespace
}  // namespace bhydro
