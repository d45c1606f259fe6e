// The bhydro command line end to end, and every kind of bad input it must refuse clearly
// (apps/bhydro/cmd_hydrostatics.cpp, cmd_run.cpp, plugin/src/bullet/scene_parser.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bhydro/mesh_generators.h"
#include "test_support.h"

namespace bhydro {
namespace {

using test::runCli;
using test::scratchDir;
using test::writeFile;

using test::contains;

std::string boxObj(const std::string& dir, const std::string& name, double lift = 0.0) {
  TriangleMesh box = makeBox(4, 2, 1, 1, 2, 2, 2);
  box.translate(Vec3(0, 0, lift));
  const std::string path = dir + "/" + name;
  saveObj(box, path);
  return path;
}

TEST(CliTest, HydrostaticsJsonOfABox) {
  const std::string dir = scratchDir("cli_hydro_json");
  const auto r = runCli("hydrostatics " + boxObj(dir, "box.obj") + " --cg 0,0,-0.2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["volume"].get<double>(), 8.0, 1e-9);
  EXPECT_NEAR(j["waterplane_area"].get<double>(), 8.0, 1e-9);
  EXPECT_NEAR(j["center_of_buoyancy"][2].get<double>(), -0.5, 1e-9);
  // GM_T = B^2 / (12 T) + z_B - z_G = 1/3 - 0.5 + 0.2.
  EXPECT_NEAR(j["gm_transverse"].get<double>(), 1.0 / 3.0 - 0.3, 1e-9);
  EXPECT_NEAR(j["stiffness"][2][2].get<double>(), 1025 * 9.81 * 8.0, 1e-6);
  EXPECT_FALSE(j.contains("equilibrium"));
  const auto r2 = runCli("hydrostatics " + boxObj(dir, "box.obj") + " --cg 0,0,-0.2 --mass 4100 --json");
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  const auto j2 = nlohmann::json::parse(r2.output);
  // 4100 kg on 8 m^2: draft 0.5 m, so the box rises by 0.5 m.
  EXPECT_NEAR(j2["equilibrium"]["heave"].get<double>(), 0.5, 1e-8);
  EXPECT_NEAR(j2["volume"].get<double>(), 4.0, 1e-8);
}

TEST(CliTest, HydrostaticsRefusesBadMeshes) {
  const std::string dir = scratchDir("cli_bad_meshes");
  EXPECT_FAILS_WITH(runCli("hydrostatics " + dir + "/missing.obj"), "missing.obj");
  EXPECT_FAILS_WITH(runCli("hydrostatics " + writeFile(dir + "/text.stl", "hello, I am not a mesh\n")), "text.stl");
  EXPECT_FAILS_WITH(runCli("hydrostatics " + boxObj(dir, "high.obj", 5.0)), "below the calm waterline");
  // Open: a box without its last triangle.
  {
    std::ifstream in(boxObj(dir, "open.obj"));
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    text = text.substr(0, text.rfind("\nf ") + 1);
    writeFile(dir + "/open.obj", text);
    EXPECT_FAILS_WITH(runCli("hydrostatics " + dir + "/open.obj"), "open");
  }
  // Non-finite coordinate.
  writeFile(dir + "/nan.obj", "v 0 0 -1\nv 1 0 -1\nv 0 nan -1\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  const auto rn = runCli("hydrostatics " + dir + "/nan.obj");
  EXPECT_NE(rn.exit_code, 0) << rn.output;
  EXPECT_FALSE(contains(rn.output, "Segmentation"));
  // Inconsistent orientation: one face reversed.
  writeFile(dir + "/twisted.obj", "v 0 0 -1\nv 1 0 -1\nv 0 1 -1\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 4 1\n");
  EXPECT_FAILS_WITH(runCli("hydrostatics " + dir + "/twisted.obj"), "inconsistent");
  EXPECT_FAILS_WITH(runCli("hydrostatics " + boxObj(dir, "b.obj") + " --mass -5"), "mass");
  EXPECT_FAILS_WITH(runCli("hydrostatics " + boxObj(dir, "b.obj") + " --mass 1e9"), "sinks");
  EXPECT_FAILS_WITH(runCli("hydrostatics " + boxObj(dir, "b.obj") + " --cg 1,2"), "--cg");
  EXPECT_FAILS_WITH(runCli("hydrostatics " + boxObj(dir, "b.obj") + " --frobnicate"), "frobnicate");
}

TEST(CliTest, InvertedMeshIsFlippedWithAWarning) {
  const std::string dir = scratchDir("cli_inverted");
  writeFile(dir + "/inv.obj", "v 0 0 -1\nv 1 0 -1\nv 0 1 -1\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 2 4 3\nf 3 4 1\n");
  const auto r = runCli("hydrostatics " + dir + "/inv.obj --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "flipped")) << r.output;
}

TEST(CliTest, DegenerateTrianglesAreDroppedWithAWarning) {
  const std::string dir = scratchDir("cli_degenerate");
  writeFile(dir + "/d.obj",
            "v 0 0 -1\nv 1 0 -1\nv 0 1 -1\nv 0 0 1\nv 0.5 0 -1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\nf 1 5 2\n");
  const auto r = runCli("hydrostatics " + dir + "/d.obj");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "degenerate")) << r.output;
}

std::string sceneWith(const std::string& dir, const std::string& body_extra, const std::string& top_extra = "") {
  const std::string mesh = boxObj(dir, "box.obj");
  return writeFile(dir + "/scene.json", R"({"water": {"density": 1025, "depth": "inf"},
    "waves": {"type": "regular", "amplitude": 0.1, "period": 6.0, "heading_deg": 30, "ramp_s": 2},
    "bodies": [{"name": "box", "mesh": ")" + mesh + R"(", "mass": 4100, "cg": [0, 0, -0.3],
                "gyration": [0.8, 1.3, 1.4])" + body_extra + R"(}],
    "dt": 0.01, "duration": 2.0)" + top_extra + "}");
}

TEST(CliTest, RunWritesTheDocumentedCsvColumns) {
  const std::string dir = scratchDir("cli_run");
  const std::string scene = sceneWith(dir, R"(, "springs": [{"dof": "surge", "stiffness": 100}])");
  const auto r = runCli("run " + scene + " --out " + dir + "/out.csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(dir + "/out.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* c : {"time", "box.x", "box.y", "box.z", "box.roll", "box.pitch", "box.yaw", "box.vx", "box.wz",
                        "box.froude_krylov.fx", "box.froude_krylov.mz", "box.spring.fx"})
    EXPECT_TRUE(contains(header, c)) << c << " missing from " << header;
  int rows = 0;
  std::string line;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 200);
}

TEST(CliTest, RunRefusesMalformedScenes) {
  const std::string dir = scratchDir("cli_bad_scenes");
  EXPECT_FAILS_WITH(runCli("run " + dir + "/nope.json"), "nope.json");
  EXPECT_FAILS_WITH(runCli("run " + writeFile(dir + "/broken.json", "{\"dt\": 0.01,")), "not valid JSON");
  EXPECT_FAILS_WITH(runCli("run " + sceneWith(dir, ", \"colour\": [1, 0, 0]")), "bodies[0].colour");
  EXPECT_FAILS_WITH(runCli("run " + sceneWith(dir, "", ", \"dtt\": 0.01")), "dtt");
  EXPECT_FAILS_WITH(runCli("run " + sceneWith(dir, ", \"velocity\": \"fast\"")), "bodies[0].velocity");
  const std::string mesh = boxObj(dir, "box.obj");
  auto scene = [&](const std::string& mass, const std::string& dt) {
    return writeFile(dir + "/s.json", R"({"bodies": [{"name": "b", "mesh": ")" + mesh + R"(", "mass": )" + mass +
                                          R"(}], "dt": )" + dt + "}");
  };
  EXPECT_FAILS_WITH(runCli("run " + scene("-3", "0.01")), "bodies[0].mass must be positive");
  EXPECT_FAILS_WITH(runCli("run " + scene("\"heavy\"", "0.01")), "bodies[0].mass must be a number");
  EXPECT_FAILS_WITH(runCli("run " + scene("4000", "0")), "dt must be positive");
  EXPECT_FAILS_WITH(runCli("run " + scene("4000", "-0.1")), "dt must be positive");
  // Heave period of this box is ~2 s: a 0.5 s step is unstable and refused.
  EXPECT_FAILS_WITH(runCli("run " + scene("4000", "0.5")), "unstable");
  EXPECT_FAILS_WITH(runCli("run " + writeFile(dir + "/m.json", R"({"bodies": [{"mesh": "nowhere.obj", "mass": 1}]})")),
                    "nowhere.obj");
  EXPECT_FAILS_WITH(runCli("run " + writeFile(dir + "/w.json", R"({"waves": {"type": "regular", "amplitude": 1}})")),
                    "omega");
  EXPECT_FAILS_WITH(runCli("run " + sceneWith(dir, R"(, "springs": [{"dof": "twist", "stiffness": 1}])")), "twist");
}

}  // namespace
}  // namespace bhydro

namespace bhydro {
namespace {

TEST(CliTest, LockedDegreesOfFreedomStayPut) {
  // A wave from 45 degrees pushes the box in x and y; with only surge, heave and pitch free,
  // sway, roll and yaw stay at zero.
  const std::string dir = test::scratchDir("cli_dofs");
  const std::string scene = sceneWith(dir, R"(, "dofs": ["surge", "heave", "pitch"])");
  const auto r = test::runCli("run " + scene + " --out " + dir + "/out.csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(dir + "/out.csv");
  std::string line, last;
  std::getline(csv, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  while (std::getline(csv, line)) last = line;
  std::stringstream ls(last);
  std::map<std::string, double> v;
  for (std::size_t i = 0; std::getline(ls, line, ','); ++i) v[names[i]] = std::stod(line);
  EXPECT_EQ(v["box.y"], 0.0);
  EXPECT_EQ(v["box.roll"], 0.0);
  EXPECT_EQ(v["box.yaw"], 0.0);
  EXPECT_NE(v["box.x"], 0.0);
  EXPECT_FAILS_WITH(test::runCli("run " + sceneWith(dir, R"(, "dofs": ["surge", "wobble"])")), "wobble");
}

}  // namespace
}  // namespace bhydro
