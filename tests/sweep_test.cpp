// Parameter sweeps (plugin/src/bullet/sweep.cpp): the grid, failures recorded, the same file for
// any number of threads, resuming an interrupted sweep, the statistics against a direct run.
#include "bhydro/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bhydro/csv_recorder.h"
#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "sweep_test_support.h"
#include "test_support.h"

namespace bhydro {
namespace {

const std::string kScene = test::sweepTestScene("0.3");

std::string sweepJson(const std::string& vary, const std::string& extra = "") {
  return std::string(R"({"scene": "scene.json", "vary": )") + vary +
         R"(, "outputs": [{"column": "buoy.z", "stats": ["mean", "std", "min", "max", "significant", "series"]},
                          {"column": "buoy.froude_krylov.fz", "stats": ["mean", "spectrum"]}])" + extra + "}";
}

SweepDef writeSweep(const std::string& dir, const std::string& vary, const std::string& extra = "") {
  test::writeFile(dir + "/scene.json", kScene);
  return parseSweep(sweepJson(vary, extra), dir + "/sweep.json", dir);
}

void expectSameResults(const SweepResults& a, const SweepResults& b) { test::expectSameSweepResults(a, b); }

TEST(Sweep, GridVariesTheLastPointerFastestAndZipPairs) {
  SweepDef s;
  s.pointers = {"/a", "/b"};
  s.values = {{1, 2}, {10, 20, 30}};
  const auto grid = sweepCases(s);
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0], (std::vector<double>{1, 10}));
  EXPECT_EQ(grid[1], (std::vector<double>{1, 20}));
  EXPECT_EQ(grid[5], (std::vector<double>{2, 30}));
  s.values = {{1, 2}, {10, 20}};
  s.zip = true;
  const auto zipped = sweepCases(s);
  ASSERT_EQ(zipped.size(), 2u);
  EXPECT_EQ(zipped[1], (std::vector<double>{2, 20}));
}

TEST(Sweep, BadSweepFilesNameTheKey) {
  const std::string dir = test::scratchDir("sweep_bad");
  EXPECT_THROW(writeSweep(dir, R"({"waves/amplitude": [1]})"), Error);  // not a pointer
  EXPECT_THROW(writeSweep(dir, R"({"/waves/amplitude": []})"), Error);
  EXPECT_THROW(writeSweep(dir, R"({"/waves/amplitude": ["big"]})"), Error);
  EXPECT_THROW(writeSweep(dir, R"({"/a": [1, 2], "/b": [1]})", R"(, "zip": true)"), Error);
  try {
    writeSweep(dir, R"({"/waves/amplitude": [1]})", R"(, "repeat": 3)");
    FAIL() << "an unknown key was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("repeat"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseSweep(R"({"scene": "s.json", "vary": {"/x": [1]}, "outputs": [{"column": "buoy.z", "stats": ["median"]}]})",
                          "s", dir),
               Error);
}

TEST(Sweep, FailedCasesAreRecordedAndTheSameForAnyThreadCount) {
  const std::string dir = test::scratchDir("sweep_threads");
  // Mass -5 is refused by the scene parser: cases 1 and 3 fail, 0 and 2 run.
  const SweepDef sweep = writeSweep(dir, R"({"/waves/amplitude": [0.1, 0.2], "/bodies/0/mass": [3220, -5]})");
  SweepSettings one;
  one.threads = 1;
  SweepSettings two;
  two.threads = 2;
  SweepSettings four;  // more threads than cases: each case on its own thread
  four.threads = 4;
  const SweepResults a = runSweep(sweep, dir + "/one.h5", one);
  const SweepResults b = runSweep(sweep, dir + "/two.h5", two);
  ASSERT_EQ(a.status, (std::vector<int>{0, 1, 0, 1}));
  EXPECT_NE(a.errors[1].find("mass"), std::string::npos) << a.errors[1];
  EXPECT_TRUE(a.errors[0].empty());
  expectSameResults(a, b);
  expectSameResults(a, runSweep(sweep, dir + "/four.h5", four));
  // And the files hold the same: read back, both equal the run.
  std::vector<std::pair<std::string, std::string>> requested;
  for (const auto& st : a.stats) requested.emplace_back(st.column, st.stat);
  expectSameResults(loadSweepResults(dir + "/one.h5", sweep.pointers, requested), a);
  expectSameResults(loadSweepResults(dir + "/two.h5", sweep.pointers, requested), a);
}

TEST(Sweep, StatisticsAreThoseOfTheCaseRunDirectly) {
  const std::string dir = test::scratchDir("sweep_stats");
  const SweepDef sweep = writeSweep(dir, R"({"/waves/amplitude": [0.3]})");
  const SweepResults r = runSweep(sweep, dir + "/r.h5", {});
  ASSERT_EQ(r.status[0], 0) << r.errors[0];
  // The same case by hand: amplitude 0.3, rows every 2 steps.
  SceneDef scene = parseScene(kScene, "scene", dir);
  scene.waves.amplitude = 0.3;
  Simulation sim(scene);
  CsvRecorder recorder(sim.hydro());
  const auto& cols = recorder.columns();
  const std::size_t z = std::find(cols.begin(), cols.end(), "buoy.z") - cols.begin();
  std::vector<double> series;
  for (int i = 0; i < 30; ++i) {
    sim.step();
    if ((i + 1) % 2 == 0) series.push_back(recorder.row()[z]);
  }
  EXPECT_EQ(r.stats[5].values[0], series);  // "series", bit for bit
  double mean = 0, var = 0;
  for (double v : series) mean += v / series.size();
  for (double v : series) var += (v - mean) * (v - mean) / series.size();
  EXPECT_NEAR(r.stats[0].values[0][0], mean, 1e-12);
  EXPECT_NEAR(r.stats[1].values[0][0], std::sqrt(var), 1e-12);
  EXPECT_EQ(r.stats[2].values[0][0], *std::min_element(series.begin(), series.end()));
  EXPECT_EQ(r.stats[3].values[0][0], *std::max_element(series.begin(), series.end()));
  EXPECT_DOUBLE_EQ(r.stats[4].values[0][0], 4.0 * r.stats[1].values[0][0]);  // significant = 4 std
  EXPECT_FALSE(r.stats[7].values[0].empty());  // the spectrum
  EXPECT_EQ(r.stats[7].values[0].size(), r.spectrum_omega[7].size());
}

TEST(Sweep, AnInterruptedSweepResumesToTheSameFile) {
  const std::string dir = test::scratchDir("sweep_resume");
  const SweepDef sweep = writeSweep(dir, R"({"/waves/amplitude": [0.1, 0.2, 0.3]})");
  const SweepResults whole = runSweep(sweep, dir + "/whole.h5", {});
  SweepSettings batch;
  batch.max_cases = 1;  // stops after one case, as a killed job would have left the file
  const SweepResults first = runSweep(sweep, dir + "/resumed.h5", batch);
  EXPECT_EQ(first.status, (std::vector<int>{0, -1, -1}));
  const SweepResults resumed = runSweep(sweep, dir + "/resumed.h5", {});
  expectSameResults(resumed, whole);
  // A file of another sweep is refused.
  const SweepDef other = writeSweep(dir, R"({"/waves/amplitude": [0.5]})");
  EXPECT_THROW(runSweep(other, dir + "/whole.h5", {}), Error);
}

}  // namespace
}  // namespace bhydro
