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
