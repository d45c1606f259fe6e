// `bhydro validate --quick` end to end (apps/bhydro/cmd_validate.cpp and the validate_*.cpp cases):
// every figure's checks pass and the report and plots are written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace bhydro {
namespace {

TEST(ValidateTest, QuickValidationPassesAndWritesTheReport) {
  const std::string dir = test::scratchDir("validate_quick");
#ifdef BHYDRO_SANITIZED
  // Under ASan + UBSan (about 6 times slower) the cases of a few seconds each: convergence,
  // roll decay, linear Froude-Krylov, flooding, Hulme's hemisphere, slow drift, GZ. The seed
  // paper's figures (fig03_05, fig05b, fig08_09, fig10_15: 95 % of the quick run's 75 s of CPU
  // in Release) and MacCamy-Fuchs run in the release stage; the panel solver and the
  // simulation they use are under the sanitizers through their own tests (docs/development.md).
  const auto r = test::runCli("validate --quick --out " + dir +
                              " --only conv_hydrostatics,conv_time_step,fig02_roll_decay,fk_linear_cylinder,"
                              "flood_lost_buoyancy,flood_torricelli,ref_hemisphere_hulme,"
                              "slow_drift_moored_cylinder,stab_gz_barge");
#else
  const auto r = test::runCli("validate --quick --out " + dir);
#endif
  EXPECT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(dir + "/report.md")) << r.output;
  std::ifstream in(dir + "/index.json");
  const auto index = nlohmann::json::parse(in);
  ASSERT_GE(index["figures"].size(), 4u);
  for (const auto& id : index["figures"]) {
    const std::string stem = dir + "/" + id.get<std::string>();
    EXPECT_TRUE(std::filesystem::exists(stem + ".png")) << stem;
    std::ifstream fj(stem + ".json");
    const auto figure = nlohmann::json::parse(fj);
    for (const auto& c : figure["checks"]) EXPECT_TRUE(c["passed"].get<bool>()) << id << ": " << c["name"];
  }
}

TEST(ValidateTest, UnknownCaseIsAnError) {
  const auto r = test::runCli("validate --out " + test::scratchDir("validate_unknown") + " --only no_such_case");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--only"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bhydro
