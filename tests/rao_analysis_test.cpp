// RAOs from simulation by spectral analysis (plugin/src/bullet/rao_analysis.cpp), on the seed
// paper's first cylinder with hydrostatics, nonlinear Froude-Krylov and linear damping (so that
// the free oscillations die out: radiation damping is not in this scene).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bhydro/error.h"
#include "bhydro/rao_analysis.h"
#include "test_support.h"

namespace bhydro {
namespace {

SceneDef dampedCylinder() {
  return parseScene(R"({"bodies": [{"name": "cyl", "mesh": {"generator": "seed_cylinder_1"}, "mass": 3199.49,
      "cg": [0, 0, -0.515], "gyration": [0.742, 0.742, 0.7071],
      "forces": {"drag": {"linear": [3000, 3000, 6000, 1500, 1500, 1000]}},
      "springs": [{"dof": "surge", "stiffness": 100}]}], "dt": 0.01})",
                    "damped-cylinder");
}

RaoSettings quick(std::vector<double> omega, double steepness) {
  RaoSettings s;
  s.omega = std::move(omega);
  s.steepness = steepness;
  s.periods = 6;
  s.settle_periods = 15;
  return s;
}

TEST(RaoAnalysisTest, LongWavesAreFollowed) {
  // kR = 0.05: the body rides the wave, heave RAO -> 1 and pitch -> the wave slope k A.
  const double w = std::sqrt(9.81 * 0.05);
  const RaoResult r = runRaoAnalysis(dampedCylinder(), quick({w}, 0.01));
  ASSERT_EQ(r.bodies.size(), 1u);
  EXPECT_NEAR(r.bodies[0].rao[0][2], 1.0, 0.02);
  EXPECT_NEAR(r.bodies[0].rao[0][4], 1.0, 0.1);
  // Symmetry: head waves give no sway, roll or yaw.
  EXPECT_LT(r.bodies[0].rao[0][1], 1e-3);
  EXPECT_LT(r.bodies[0].rao[0][3], 1e-3);
}

TEST(RaoAnalysisTest, FirstHarmonicsIndependentOfHeightAndSecondQuadratic) {
  // Seed paper Fig. 15: first-order responses do not depend on the wave height for
  // lambda / H > 60; second-order ones scale with A^2.
  const double w = std::sqrt(9.81 * 0.5);
  SceneDef scene = dampedCylinder();
  std::vector<RaoResult> r;
  for (double steepness : {1.0 / 60.0, 1.0 / 120.0, 1.0 / 240.0}) r.push_back(runRaoAnalysis(scene, quick({w}, steepness)));
  for (int dof : {0, 2, 4}) {
    const double a = r[0].bodies[0].rao[0][dof], b = r[1].bodies[0].rao[0][dof];
    EXPECT_NEAR(a, b, 0.01 * b) << "dof " << dof;
  }
  // Second harmonic of the vertical Froude-Krylov force and the mean horizontal force (the
  // drift force) per A^2, at lambda / H = 120 and 240: equal within 2 %.
  auto per_a2 = [&](int i, bool mean) {
    const auto& f = r[i].bodies[0].forces.at("froude_krylov");
    const double A = r[i].wave_amplitude[0];
    return (mean ? f.mean[0][0] : f.second_amplitude[0][2]) / (A * A);
  };
  EXPECT_NEAR(per_a2(1, false), per_a2(2, false), 0.02 * per_a2(2, false));
  EXPECT_NEAR(per_a2(1, true), per_a2(2, true), 0.02 * per_a2(2, true));
  EXPECT_GT(per_a2(2, true), 0.0);  // the drift force pushes down-wave
}

TEST(RaoAnalysisTest, CliWritesTheDocumentedKeysAndRefusesBadLists) {
  const std::string dir = test::scratchDir("rao_cli");
  const std::string scene = test::writeFile(dir + "/s.json", R"({"bodies": [{"name": "cyl",
      "mesh": {"generator": "seed_cylinder_1"}, "mass": 3199.49, "cg": [0, 0, -0.515],
      "gyration": [0.742, 0.742, 0.7071], "forces": {"drag": {"linear": [3000, 3000, 6000, 1500, 1500, 1000]}}}],
      "dt": 0.01})");
  const auto r = test::runCli("rao " + scene + " --kR 0.3 --length 1 --periods 4 --settle-periods 4 --out " + dir +
                              "/r.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir + "/r.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["omega"].size(), 1u);
  EXPECT_EQ(j["wave_amplitude"].size(), 1u);
  const auto& motion = j["bodies"]["cyl"]["motion"];
  for (const char* key : {"mean", "first_amplitude", "first_phase_deg", "second_amplitude", "second_phase_deg", "rao"})
    EXPECT_EQ(motion[key][0].size(), 6u) << key;
  EXPECT_TRUE(j["bodies"]["cyl"]["forces"].contains("froude_krylov"));
  EXPECT_TRUE(j["bodies"]["cyl"]["forces"].contains("drag"));
  const auto bad = test::runCli("rao " + scene + " --kR 0.3,abc --length 1 --out " + dir + "/x.json");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--kR"), std::string::npos) << bad.output;
  const auto nolength = test::runCli("rao " + scene + " --kR 0.3 --out " + dir + "/x.json");
  EXPECT_NE(nolength.exit_code, 0);
  EXPECT_NE(nolength.output.find("--length"), std::string::npos) << nolength.output;
}

// The cases run on a pool of std::threads, one frequency each (rao_analysis.cpp), each in its own
// Simulation: on 1, 2 and 4 threads (4 > the 3 cases) every table is the same to the last bit
// (issue 15: determinism wherever threads are used).
TEST(RaoAnalysisTest, ResultsAreTheSameOnOneTwoAndFourThreads) {
  const SceneDef scene = dampedCylinder();
  RaoSettings s = quick({1.8, 2.4, 3.0}, 1.0 / 60.0);
  s.periods = 2;
  s.ramp_periods = 1;
  s.settle_periods = 1;
  auto tables = [](const HarmonicTable& t) {
    return std::vector<std::vector<Dof6>>{t.mean, t.first_amplitude, t.first_phase_deg, t.second_amplitude,
                                          t.second_phase_deg};
  };
  s.threads = 1;
  const RaoResult one = runRaoAnalysis(scene, s);
  ASSERT_EQ(one.bodies.size(), 1u);
  ASSERT_EQ(one.bodies[0].rao.size(), 3u);
  EXPECT_GT(one.bodies[0].rao[0][2], 0.05);  // the cylinder heaves: a real run
  for (const int threads : {2, 4}) {
    s.threads = threads;
    const RaoResult many = runRaoAnalysis(scene, s);
    ASSERT_EQ(many.bodies.size(), 1u) << threads << " threads";
    EXPECT_EQ(many.wave_amplitude, one.wave_amplitude) << threads << " threads";
    EXPECT_EQ(many.bodies[0].rao, one.bodies[0].rao) << threads << " threads";
    EXPECT_EQ(tables(many.bodies[0].motion), tables(one.bodies[0].motion)) << threads << " threads";
    ASSERT_EQ(many.bodies[0].forces.size(), one.bodies[0].forces.size()) << threads << " threads";
    for (const auto& [name, table] : one.bodies[0].forces)
      EXPECT_EQ(tables(many.bodies[0].forces.at(name)), tables(table)) << threads << " threads, force " << name;
  }
}

}  // namespace
}  // namespace bhydro
