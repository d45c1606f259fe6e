// bhydro bem: a run end to end (written database read back) and each kind of bad input giving a
// clear message and a non-zero exit.
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/database_io.h"
#include "bhydro/mesh.h"
#include "bhydro/mesh_generators.h"
#include "test_support.h"

using namespace bhydro;
using bhydro::test::runCli;
using bhydro::test::scratchDir;

namespace {

std::string writeMesh(const TriangleMesh& m, const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name;
  saveObj(m, path);
  return path;
}

void expectFailure(const std::string& args, const std::string& message) {
  const auto r = runCli(args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in:\n" << r.output;
}

}  // namespace

TEST(bemCli, SolvesAndWritesJsonAndHdf5) {
  const std::string dir = scratchDir("bem_cli_ok");
  const std::string mesh = writeMesh(makeSphere(1.0, 8, 20), dir, "sphere.obj");
  for (const std::string out : {dir + "/hemi.json", dir + "/hemi.h5"}) {
    const auto r = runCli("bem " + mesh + " --cg 0,0,-0.2 --omega 1:3:3 --heading 0,90 --mass 2100 --gyration 0.5,0.5,0.5 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const HydroDatabase db = loadDatabase(out);
    ASSERT_EQ(db.omega.size(), 3u);
    EXPECT_NEAR(db.omega[1], 2.0, 1e-12);
    ASSERT_EQ(db.heading.size(), 2u);
    EXPECT_NEAR(db.heading[1], kPi / 2, 1e-12);
    EXPECT_NEAR(db.reference_point.z(), -0.2, 1e-12);
    // Heave added mass of the hemisphere between its w -> inf and w -> 0 limits, damping > 0.
    EXPECT_GT(db.damping[1](2, 2), 0.0);
    EXPECT_GT(db.added_mass[0](2, 2), 0.3 * 1025 * 2.0 / 3.0 * kPi);
    EXPECT_LT(db.added_mass[0](2, 2), 1.0 * 1025 * 2.0 / 3.0 * kPi);
    ASSERT_EQ(db.excitation.size(), 2u);
    EXPECT_GT(std::abs(db.excitation[0][0][2]), 0.0);
  }
}

TEST(bemCli, RejectsBadInput) {
  const std::string dir = scratchDir("bem_cli_bad");
  const TriangleMesh sphere = makeSphere(1.0, 8, 16);
  const std::string good = writeMesh(sphere, dir, "sphere.obj");
  // Open mesh: drop the top cap.
  TriangleMesh open = sphere;
  open.triangles.resize(open.triangles.size() - 4);
  const std::string open_path = writeMesh(open, dir, "open.obj");
  expectFailure("bem " + open_path + " --cg 0,0,0 --omega 1:2:2 --out " + dir + "/a.json", "open");
  // Inconsistently oriented: flip one triangle.
  TriangleMesh flipped = sphere;
  std::swap(flipped.triangles[5][1], flipped.triangles[5][2]);
  const std::string flipped_path = writeMesh(flipped, dir, "flipped.obj");
  expectFailure("bem " + flipped_path + " --cg 0,0,0 --omega 1:2:2 --out " + dir + "/a.json", "orient");
  // No immersed panels.
  TriangleMesh above = sphere;
  above.translate(Vec3(0, 0, 5));
  const std::string above_path = writeMesh(above, dir, "above.obj");
  expectFailure("bem " + above_path + " --cg 0,0,5 --omega 1:2:2 --out " + dir + "/a.json", "below the calm waterline");
  // Frequencies.
  expectFailure("bem " + good + " --cg 0,0,0 --omega 0:2:3 --out " + dir + "/a.json", "positive");
  expectFailure("bem " + good + " --cg 0,0,0 --omega -1:2:3 --out " + dir + "/a.json", "positive");
  expectFailure("bem " + good + " --cg 0,0,0 --omega 2:1:3 --out " + dir + "/a.json", "increasing");
  expectFailure("bem " + good + " --cg 0,0,0 --omega 1:2 --out " + dir + "/a.json", "W0:W1:N");
  // Unknown option, bad output extension, bad depths (negative, not a number, a hull through the
  // bed), bad lid.
  expectFailure("bem " + good + " --cg 0,0,0 --omega 1:2:2 --frobnicate --out " + dir + "/a.json", "frobnicate");
  expectFailure("bem " + good + " --cg 0,0,0 --omega 1:2:2 --out " + dir + "/a.txt", ".json");
  expectFailure("bem " + good + " --cg 0,0,0 --omega 1:2:2 --depth -30 --out " + dir + "/a.json", "-30");
  expectFailure("bem " + good + " --cg 0,0,0 --omega 1:2:2 --depth deep --out " + dir + "/a.json", "--depth");
  expectFailure("bem " + good + " --cg 0,0,0 --omega 1:2:2 --depth 0.5 --out " + dir + "/a.json", "below the sea bed");
  expectFailure("bem " + good + " --cg 0,0,0 --omega 1:2:2 --lid maybe --out " + dir + "/a.json", "--lid");
  expectFailure("bem " + good + " --cg 0,0,0 --omega 1:2:2 --solver sparse --out " + dir + "/a.json", "--solver");
}

TEST(bemCli, WarnsWhenTheCgIsOutsideTheHull) {
  const std::string dir = scratchDir("bem_cli_cg");
  const std::string mesh = writeMesh(makeSphere(1.0, 6, 12), dir, "sphere.obj");
  const auto r = runCli("bem " + mesh + " --cg 0,0,3 --omega 1:1:1 --quiet --out " + dir + "/a.json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("outside the hull"), std::string::npos) << r.output;
  const auto inside = runCli("bem " + mesh + " --cg 0,0,-0.1 --omega 1:1:1 --quiet --out " + dir + "/b.json");
  EXPECT_EQ(inside.exit_code, 0) << inside.output;
  EXPECT_EQ(inside.output.find("outside the hull"), std::string::npos) << inside.output;
}

// Finite depth: a sphere floating in 3 m of water; the database records the depth, and its heave
// damping differs from the infinite-depth run's (kh = 0.3 .. 1.2 at these frequencies).
TEST(bemCli, SolvesInFiniteDepth) {
  const std::string dir = scratchDir("bem_cli_depth");
  const std::string mesh = writeMesh(makeSphere(1.0, 8, 20), dir, "sphere.obj");
  const auto r = runCli("bem " + mesh + " --cg 0,0,-0.2 --omega 1:2:2 --depth 3 --quiet --out " + dir + "/d.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto deep = runCli("bem " + mesh + " --cg 0,0,-0.2 --omega 1:2:2 --quiet --out " + dir + "/i.json");
  ASSERT_EQ(deep.exit_code, 0) << deep.output;
  const HydroDatabase d = loadDatabase(dir + "/d.json"), i = loadDatabase(dir + "/i.json");
  EXPECT_EQ(d.depth, 3.0);
  EXPECT_TRUE(std::isinf(i.depth));
  EXPECT_FALSE(d.has_added_mass_zero);
  EXPECT_GT(d.damping[0](2, 2), 0.0);
  EXPECT_GT(std::abs(d.damping[0](2, 2) - i.damping[0](2, 2)), 0.02 * i.damping[0](2, 2));
}
