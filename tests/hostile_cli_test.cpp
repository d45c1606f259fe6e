// Hostile input through the built `bhydro` (issue 15): each case answers within a second or two
// with a non-zero exit and a message naming the file, the field and the value, or runs with a
// warning where the input is legal but suspect (apps/bhydro/*, plugin/src/bullet/*).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "bhydro/database_io.h"
#include "bhydro/hydro_database.h"
#include "bhydro/mesh_generators.h"
#include "test_support.h"

namespace bhydro {
namespace {

using test::runCli;
using test::scratchDir;
using test::writeFile;

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// A non-zero exit (never a crash) with every word of the list in the output.
void expectFails(const test::CommandResult& r, std::initializer_list<const char*> words) {
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_FALSE(contains(r.output, "Segmentation") || contains(r.output, "terminate called")) << r.output;
  for (const char* w : words) EXPECT_TRUE(contains(r.output, w)) << "'" << w << "' missing from: " << r.output;
}

std::string boxObj(const std::string& dir, const std::string& name, const Vec3& shift = Vec3::Zero()) {
  TriangleMesh box = makeBox(2, 2, 0.5, 0.5, 2, 2, 2);
  box.translate(shift);
  saveObj(box, dir + "/" + name);
  return dir + "/" + name;
}

// A scene of one 2 x 2 x 1 m box floating at its design draft (2050 kg).
std::string scene(const std::string& dir, const std::string& body_extra, const std::string& top_extra = "",
                  const std::string& name = "s.json") {
  return writeFile(dir + "/" + name, R"({"bodies": [{"name": "b", "mesh": ")" + boxObj(dir, "box.obj") +
                                         R"(", "mass": 2050, "cg": [0, 0, -0.1])" + body_extra +
                                         R"(}], "dt": 0.01, "duration": 0.1)" + top_extra + "}");
}

TEST(HostileCliTest, WorkWithoutBoundsIsRefusedBeforeItStarts) {
  const std::string dir = scratchDir("hostile_cli_bounds");
  expectFails(runCli("mesh generate sphere --set n_lat=1e9 --out " + dir + "/s.obj"), {"n_lat", "from 1 to 2000"});
  expectFails(runCli("mesh generate sphere --set n_lat=1e10 --set n_lon=10 --out " + dir + "/s.obj"), {"n_lat"});
  expectFails(runCli("mesh generate box --set nx=2000 --set ny=2000 --out " + dir + "/b.obj"),
              {"triangles, more than the limit of 1000000"});
  const std::string box = boxObj(dir, "box.obj");
  expectFails(runCli("bem " + box + " --cg 0,0,0 --omega 1:2:100000000 --out " + dir + "/d.json --quiet"),
              {"--omega", "100000000 frequencies", "limit of 10000"});
  expectFails(runCli("run " + scene(dir, "") + " --duration 1e12"), {"--duration 1e+12 s", "steps", "limit of 1e+08"});
  expectFails(runCli("run " + scene(dir, "") + " --duration inf"), {"--duration", "finite", "got inf"});
  expectFails(runCli("run " + scene(dir, "") + " --duration 1e30"), {"--duration 1e+30 s", "steps"});
  expectFails(runCli("run " + scene(dir, "") + " --duration -5"), {"--duration", "positive", "got -5"});
  expectFails(runCli("run " + scene(dir, "") + " --duration soon"), {"--duration", "'soon' is not a number"});
  expectFails(runCli("run " + scene(dir, "") + " --threads -2"), {"--threads", "'-2' is not an integer in [0, 1024]"});
  expectFails(runCli("run " + scene(dir, "") + " --threads many"), {"--threads", "'many'"});
  // A sphere of 30000 triangles has 15000 immersed panels: refused with the memory they need.
  ASSERT_EQ(runCli("mesh generate sphere --set n_lat=150 --set n_lon=100 --out " + dir + "/fine.obj").exit_code, 0);
  expectFails(runCli("bem " + dir + "/fine.obj --cg 0,0,0 --omega 1:2:3 --out " + dir + "/d.json --quiet"),
              {"immersed panels would need about", "GB", "limit is 10000 panels"});
  const auto render = runCli("render " + scene(dir, "") + " --start 1e12 --out " + dir + "/x.png");
  if (!contains(render.output, "unknown command")) expectFails(render, {"--start + --duration", "limit of 1e+08"});
}

TEST(HostileCliTest, NonsenseThatUsedToRunSilentlyIsRefused) {
  const std::string dir = scratchDir("hostile_cli_nonsense");
  expectFails(runCli("run " + scene(dir, R"(, "cg": [1e6, 0, 0])")), {"s.json", "body 'b'", "outside the hull"});
  expectFails(runCli("run " + scene(dir, "", R"(, "water": {"depth": 0.3})")), {"s.json", "keel", "sea bed"});
  expectFails(runCli("run " + scene(dir, R"(, "inertia": [[0, 0, 0], [0, 0, 0], [0, 0, 0]])")),
              {"bodies[0].inertia", "positive definite"});
  expectFails(runCli("run " + scene(dir, "", R"(, "output_interval": 1e300)")), {"output_interval", "finite"});
  expectFails(runCli("run " + scene(dir, R"(, "position": [1e300, 0, 0])")), {"bodies[0].position", "limit"});
  expectFails(runCli("run " + scene(dir, R"(, "velocity": [1e200, 0, 0])")), {"bodies[0].velocity", "m/s"});
  expectFails(runCli("run " + scene(dir, "", R"(, "waves": {"type": "regular", "amplitude": 1e6, "period": 8})")),
              {"waves", "breaking limit 1/7"});
  expectFails(runCli("run " + scene(dir, "", R"(, "waves": {"type": "regular", "amplitude": 25, "period": 4})")),
              {"waves", "H/lambda = 2.0", "breaking"});
  expectFails(runCli("mesh generate sphere --set n_latt=3 --out " + dir + "/s.obj"),
              {"no parameter 'n_latt'", "n_lat, n_lon, radius"});
  const std::string box = boxObj(dir, "box.obj");
  expectFails(runCli("hydrostatics " + box + " --density 0"), {"--density", "positive"});
  // dt = 0.5 s with the box dropped from 20 m: refused as it enters the water.
  expectFails(runCli("run " + scene(dir, R"(, "position": [0, 0, 20])", R"(, "dt": 0.5, "duration": 10)")),
              {"dt = 0.5 s is unstable", "as it enters the water"});
}

TEST(HostileCliTest, LegalButSuspectInputRunsWithAWarning) {
  const std::string dir = scratchDir("hostile_cli_warnings");
  const auto far = runCli("run " + scene(dir, R"(, "position": [1e7, 0, 0])"));
  EXPECT_EQ(far.exit_code, 0) << far.output;
  EXPECT_TRUE(contains(far.output, "warning") && contains(far.output, "1e+07 m from the origin")) << far.output;
  // H / lambda = 3 / 24.98 = 0.12: steep, not broken.
  const auto steep = runCli("run " + scene(dir, "", R"(, "waves": {"type": "regular", "amplitude": 1.5, "period": 4})"));
  EXPECT_EQ(steep.exit_code, 0) << steep.output;
  EXPECT_TRUE(contains(steep.output, "warning") && contains(steep.output, "steep")) << steep.output;
}

TEST(HostileCliTest, DatabasesThatFeedEnergyAreRefused) {
  const std::string dir = scratchDir("hostile_cli_database");
  HydroDatabase db;
  db.source = "negative damping";
  db.omega = {0.5, 1.0, 2.0, 4.0};
  db.heading = {0.0};
  for (std::size_t i = 0; i < db.omega.size(); ++i) {
    db.added_mass.push_back(Mat6::Identity() * 500.0);
    Mat6 b = Mat6::Identity() * 50.0;
    b(2, 2) = -2000.0;
    db.damping.push_back(b);
  }
  db.excitation = db.froude_krylov = db.diffraction = {std::vector<CVec6>(db.omega.size(), CVec6::Zero())};
  saveDatabase(db, dir + "/neg.json");
  expectFails(runCli("run " + scene(dir, R"(, "database": "neg.json", "forces": {"radiation": "convolution"})")),
              {"body 'b'", "heave", "B33", "negative", "0.5, 1, 2, 4"});
  writeFile(dir + "/overflow.json", "{\"omega\": [1e999]}");
  expectFails(runCli("run " + scene(dir, R"(, "database": "overflow.json", "forces": {"radiation": "convolution"})")),
              {"overflow.json", "number overflow"});
}

TEST(HostileCliTest, ABlowUpStopsWithTheBodyComponentAndTimeAndKeepsTheCsv) {
  const std::string dir = scratchDir("hostile_cli_blowup");
  // A heave spring with omega dt = 3: unstable; stopped at 50 g within a few steps.
  const std::string s = writeFile(dir + "/blow.json", R"({"bodies": [{"name": "b", "mesh": ")" +
                                                           boxObj(dir, "box.obj") + R"(", "mass": 1000,
      "position": [0, 0, 5], "dofs": ["heave"], "forces": {"froude_krylov": false},
      "springs": [{"dof": "heave", "stiffness": 9e7}]}], "dt": 0.01, "duration": 10})");
  const auto r = runCli("run " + s + " --out " + dir + "/blow.csv");
  expectFails(r, {"body 'b' at t = ", "beyond the limit of 50 g", "'spring'", "blow.csv"});
  std::ifstream csv(dir + "/blow.csv");
  std::string header, line, last;
  std::getline(csv, header);
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  EXPECT_TRUE(contains(header, "b.spring.fz")) << header;
  EXPECT_GE(rows, 1);
  EXPECT_LE(rows, 10);
  // The last row is whole (flushed): as many fields as the header.
  auto fields = [](const std::string& t) { return std::count(t.begin(), t.end(), ',') + 1; };
  EXPECT_EQ(fields(last), fields(header));
}

TEST(HostileCliTest, MessagesNameWhatIsWrong) {
  const std::string dir = scratchDir("hostile_cli_messages");
  // Duplicate face and non-manifold edge: said so, not "open: 0 boundary edge(s)".
  TriangleMesh box = makeBox(2, 2, 0.5, 0.5, 1, 1, 1);
  box.triangles.push_back(box.triangles[0]);
  saveObj(box, dir + "/dup.obj");
  const auto dup = runCli("hydrostatics " + dir + "/dup.obj");
  expectFails(dup, {"dup.obj", "duplicate face"});
  EXPECT_FALSE(contains(dup.output, "0 boundary edge")) << dup.output;
  // Self-intersecting: two overlapping boxes in one file.
  {
    TriangleMesh a = makeBox(2, 2, 0.5, 0.5, 1, 1, 1), b = a;
    b.translate(Vec3(1, 0.3, 0.1));
    const int base = int(a.vertices.size());
    for (const auto& v : b.vertices) a.vertices.push_back(v);
    for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    saveObj(a, dir + "/twice.obj");
    expectFails(runCli("hydrostatics " + dir + "/twice.obj"), {"twice.obj", "intersects itself", "triangles ("});
  }
  // A 500 kg unit cube 5 m under water floats up: said so.
  TriangleMesh cube = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  cube.translate(Vec3(0, 0, -5));
  saveObj(cube, dir + "/deep.obj");
  expectFails(runCli("hydrostatics " + dir + "/deep.obj --cg 0,0,-5 --mass 500"),
              {"deep.obj", "wholly under water", "exceeds its weight by", "525 kg"});
  expectFails(runCli("run " + scene(dir, "", R"(, "current": {})")), {"s.json", "current needs \"velocity\""});
  expectFails(runCli("run " + scene(dir, "", R"(, "wind": {})")), {"s.json", "wind needs \"velocity\""});
  expectFails(runCli("run " + scene(dir, "", R"(, "output_interval": 1e999)")), {"s.json", "number overflow"});
  const std::string hull = boxObj(dir, "box.obj");
  expectFails(runCli("bem " + hull + " --cg 0,0,0 --omega 1:inf:3 --out " + dir + "/d.json --quiet"),
              {"W1 = inf is not a finite frequency"});
  expectFails(runCli("rao " + scene(dir, "") + " --kR 1 --out " + dir + "/r.json"), {"--kR needs --length"});
  expectFails(runCli("rao " + scene(dir, "") + " --kR 1 --length 0 --out " + dir + "/r.json"),
              {"--length must be positive and finite (m), got 0"});
  expectFails(runCli("rao " + scene(dir, "") + " --kR 1 --length -2 --out " + dir + "/r.json"),
              {"--length must be positive"});
  expectFails(runCli("run " + dir), {"is a directory, not a scene file"});
  expectFails(runCli("frobnicate x.json"), {"unknown command 'frobnicate'", "run"});
  writeFile(dir + "/huge.ply",
            "ply\nformat ascii 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n");
  expectFails(runCli("mesh check " + dir + "/huge.ply"), {"huge.ply", "2147483648 vertex", "bytes after the header"});
}

}  // namespace
}  // namespace bhydro
