// `bhydro stability` end to end (apps/bhydro/cmd_stability.cpp): the JSON of a box barge's GZ
// curve against the wall-sided formula, the plot beside it, and the bad input it must refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bhydro/types.h"
#include "test_support.h"

namespace bhydro {
namespace {

using test::runCli;
using test::scratchDir;
using test::writeFile;

// A 20 x 6 x 3 m box barge at 1.5 m draft (keel at z = -1.5 of its mesh), CG 1 m above the
// waterline, placed `sink` m higher than it floats: the computed sinkage is then `sink`.
std::string bargeScene(const std::string& dir, double mass_factor = 1.0, double lift = 0.0,
                       const std::string& extra = "", const std::string& file = "barge.json") {
  std::ostringstream s;
  s << R"({"bodies": [{"name": "barge", "mesh": {"generator": "box", "length": 20, "beam": 6, "draft": 1.5,
           "freeboard": 1.5, "nx": 4, "ny": 4, "nz": 4},)"
    << R"("position": [0, 0, )" << lift << R"(], "mass": )" << 1025.0 * 20 * 6 * 1.5 * mass_factor
    << R"(, "cg": [0, 0, 1.0])" << extra << "}]}";
  return writeFile(dir + "/" + file, s.str());
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

TEST(StabilityCli, IntactBargeCurveCriteriaAndPlot) {
  const std::string dir = scratchDir("stability_cli_intact");
  const std::string scene = bargeScene(dir, 1.0, 0.2);
  const auto r = runCli("stability " + scene + " --body barge --heel 0:60:2 --out " + dir + "/gz.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = readJson(dir + "/gz.json");
  const auto heel = j["heel_deg"].get<std::vector<double>>();
  const auto gz = j["gz"].get<std::vector<double>>();
  ASSERT_EQ(heel.size(), 31u);
  ASSERT_EQ(gz.size(), heel.size());
  const double BM = 36.0 / (12 * 1.5), GM = BM - 0.75 - 1.0;
  for (std::size_t i = 1; i < heel.size() && heel[i] <= 26.0; ++i) {
    const double phi = heel[i] * kPi / 180;
    const double wall_sided = std::sin(phi) * (GM + 0.5 * BM * std::tan(phi) * std::tan(phi));
    EXPECT_NEAR(gz[i], wall_sided, 0.005 * wall_sided) << heel[i];
  }
  EXPECT_NEAR(j["gm"].get<double>(), GM, 1e-5);
  // Placed 0.2 m too high, it sinks 0.2 m to its equilibrium.
  EXPECT_NEAR(j["equilibrium"]["sinkage"].get<double>(), 0.2, 1e-7);
  EXPECT_NEAR(j["equilibrium"]["heel_deg"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(j["equilibrium"]["trim_deg"].get<double>(), 0.0, 1e-6);
  ASSERT_EQ(j["criteria"].size(), 6u);
  for (const auto& c : j["criteria"]) {
    ASSERT_TRUE(c.contains("name") && c.contains("value") && c.contains("required") && c.contains("pass")) << c;
    EXPECT_EQ(c["pass"].get<bool>(), c["value"].get<double>() >= c["required"].get<double>()) << c;
  }
  EXPECT_EQ(j["criteria"][5]["name"], "initial GM");
  EXPECT_TRUE(j["criteria"][5]["pass"].get<bool>());  // 0.25 m >= 0.15 m
  EXPECT_TRUE(std::filesystem::exists(dir + "/gz.png")) << r.output;
  EXPECT_GT(std::filesystem::file_size(dir + "/gz.png"), 1000u);
}

// The 20 x 6 x 3 m barge of issue 10 at 1 m draft with a full-breadth midship compartment
// (holed at the side below water), a half-breadth one forward and a store aft whose vent to the
// sea is 1 m above the waterline on the -y side.
std::string damagedBargeScene(const std::string& dir) {
  return writeFile(dir + "/damaged.json", R"({"bodies": [{"name": "barge",
    "mesh": {"generator": "box", "length": 20, "beam": 6, "draft": 1, "freeboard": 2, "nx": 4, "ny": 4, "nz": 4},
    "mass": 123000, "cg": [0, 0, 0.5],
    "compartments": [
      {"name": "mid", "box": {"min": [-2, -3, -1], "max": [2, 3, 2]}},
      {"name": "side", "box": {"min": [4, 0, -1], "max": [8, 3, 2]}},
      {"name": "store", "box": {"min": [-8, -3, 0], "max": [-4, -1, 2]}}],
    "openings": [
      {"name": "breach", "from": "mid", "position": [0, -3, -0.5], "area": 0.2},
      {"name": "vent", "from": "store", "position": [-6, -3, 1], "area": 0.05}]}]})");
}

TEST(StabilityCli, DamagedBargeLostBuoyancyAddedWeightAndDownflooding) {
  const std::string dir = scratchDir("stability_cli_damaged");
  const std::string scene = damagedBargeScene(dir);
  auto run = [&](const std::string& args, const std::string& name) {
    const auto r = runCli("stability " + scene + " --body barge --no-plot " + args + " --out " + dir + "/" + name);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return readJson(dir + "/" + name);
  };
  // Intact: the vent immerses at atan(1 / 3) = 18.43 deg (the box heels about its waterplane centre).
  const auto intact = run("--heel 0:40:1", "intact.json");
  EXPECT_EQ(intact["method"], "intact");
  EXPECT_NEAR(intact["downflooding_angle_deg"].get<double>(), std::atan(1.0 / 3.0) * 180 / kPi, 0.05);
  EXPECT_EQ(intact["downflooding_opening"], "vent");
  EXPECT_EQ(intact["criteria"][1]["name"], "area 0-downflooding angle");
  // Full-breadth compartment open to the sea: draft 1 x 20 / 16 = 1.25 m.
  const auto mid = run("--flooded mid --heel 0:30:5", "mid.json");
  EXPECT_NEAR(1.0 + mid["equilibrium"]["sinkage"].get<double>(), 1.25, 1e-6);
  EXPECT_NEAR(mid["equilibrium"]["heel_deg"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(mid["water_volume"]["mid"].get<double>(), 4 * 6 * 1.25, 1e-5);
  // Half-breadth, off midship: lost buoyancy and added weight agree at the equilibrium.
  const auto lost = run("--flooded side --heel -20:40:5", "lost.json");
  const auto added = run("--flooded side --method added-weight --heel -20:40:5", "added.json");
  EXPECT_EQ(added["method"], "added-weight");
  EXPECT_LT(lost["equilibrium"]["heel_deg"].get<double>(), -0.5);
  EXPECT_GT(std::abs(lost["equilibrium"]["trim_deg"].get<double>()), 0.1);
  for (const char* key : {"sinkage", "heel_deg", "trim_deg"})
    EXPECT_NEAR(added["equilibrium"][key].get<double>(), lost["equilibrium"][key].get<double>(), 1e-6) << key;
  EXPECT_NEAR(added["total_mass"].get<double>(), 123000 + 1025 * lost["water_volume"]["side"].get<double>(), 1e-3);
  // Both damaged at once.
  const auto both = run("--flooded mid,side --heel 0:10:5", "both.json");
  EXPECT_GT(both["equilibrium"]["sinkage"].get<double>(), mid["equilibrium"]["sinkage"].get<double>());
  const auto r = runCli("stability " + scene + " --body barge --no-plot --flooded engine --out " + dir + "/x.json");
  EXPECT_FAILS_WITH(r, "unknown flooded compartment 'engine' (the body has: mid, side, store)");
}

TEST(StabilityCli, AutoAxisOfABargeAlongY) {
  const std::string dir = scratchDir("stability_cli_auto");
  const std::string scene = bargeScene(dir, 1.0, 0.0, R"(, "orientation_deg": [0, 0, 90])");
  const auto r = runCli("stability " + scene + " --body barge --heel 0:20:10 --axis auto --no-plot --out " + dir +
                        "/gz.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = readJson(dir + "/gz.json");
  EXPECT_NEAR(std::abs(j["axis_angle_deg"].get<double>()), 90.0, 1e-6);
  EXPECT_NEAR(j["gm"].get<double>(), 2.0 - 0.75 - 1.0, 1e-5);
  EXPECT_FALSE(std::filesystem::exists(dir + "/gz.png"));
}

TEST(StabilityCli, BadInputIsRefused) {
  const std::string dir = scratchDir("stability_cli_bad");
  const std::string scene = bargeScene(dir);
  const std::string out = " --no-plot --out " + dir + "/gz.json";
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body ship" + out), "no body named 'ship' (bodies: barge)");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --heel 0:80" + out), "expected three numbers");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --heel 40:0:2" + out), "TO must exceed FROM");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --heel 0:80:0" + out), "step must be positive");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --heel 0:100:5" + out), "[-90, 90]");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --heel 0:x:5" + out), "'x' is not a number");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --axis pitch" + out), "--axis must be");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --method pumps" + out), "--method must be");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --flooded engine" + out),
                    "unknown flooded compartment 'engine'");
  EXPECT_FAILS_WITH(runCli("stability " + bargeScene(dir, 2.5, 0.0, "", "heavy.json") + " --body barge" + out), "kg of buoyancy missing");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --out /nonexistent/dir/gz.json --no-plot"),
                    "cannot write");
  EXPECT_FAILS_WITH(runCli("stability " + scene + " --body barge --script /nonexistent.py --out " + dir + "/p.json"),
                    "was not drawn");
}

}  // namespace
}  // namespace bhydro
