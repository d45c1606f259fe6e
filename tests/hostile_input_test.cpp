// Hostile input through the library (issue 15): every malformed or absurd input gets a
// bhydro::Error naming the file, the field or the triangle and the value, or a warning where it
// is legal but suspect; and a simulation that blows up stops with the body, the component and
// the time (plugin/src/core/mesh, plugin/src/core/database/damping_passivity.cpp,
// plugin/src/bullet/scene_parser.cpp, simulation.cpp, hydro_world.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "bhydro/bem_solver.h"
#include "bhydro/error.h"
#include "bhydro/hydro_database.h"
#include "bhydro/limits.h"
#include "bhydro/mesh.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/scene.h"
#include "test_support.h"

namespace bhydro {
namespace {

// Runs `f`, which must throw a bhydro::Error whose message holds every one of `words`.
template <class F>
void expectErrorWith(F&& f, std::initializer_list<const char*> words) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one with '" << *words.begin() << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const char* w : words) EXPECT_NE(what.find(w), std::string::npos) << "'" << w << "' missing from: " << what;
  }
}

// Two closed boxes, the second shifted into the first: one mesh whose triangles cross.
TriangleMesh overlappingBoxes(double shift) {
  TriangleMesh a = makeBox(2, 2, 1, 1, 1, 1, 1);
  TriangleMesh b = a;
  b.translate(Vec3(shift, 0.3, 0.2));
  const int base = static_cast<int>(a.vertices.size());
  for (const auto& v : b.vertices) a.vertices.push_back(v);
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  a.name = "overlap.obj";
  return a;
}

TEST(HostileInputTest, SelfIntersectingHullIsNamedWithItsTriangles) {
  // Boxes 2 m long shifted by 1 m overlap; shifted by 3 m they are apart (two closed shells).
  EXPECT_FALSE(findSelfIntersections(overlappingBoxes(1.0)).empty());
  EXPECT_TRUE(findSelfIntersections(overlappingBoxes(3.0)).empty());
  for (const auto& [i, j] : findSelfIntersections(overlappingBoxes(1.0))) {
    EXPECT_LT(i, 12);  // one triangle from each box
    EXPECT_GE(j, 12);
  }
  TriangleMesh m = overlappingBoxes(1.0);
  MeshValidationOptions closed;
  closed.require_closed = true;
  expectErrorWith([&] { validateMesh(m, closed); }, {"overlap.obj", "intersects itself", "triangles (", "below the calm waterline"});
  // The same overlap lifted clear of the water is a warning (a deckhouse sunk into a deck).
  TriangleMesh high = overlappingBoxes(1.0);
  high.translate(Vec3(0, 0, 5));
  const MeshReport report = validateMesh(high, closed);
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings.back().find("above the calm waterline"), std::string::npos) << report.warnings.back();
}

TEST(HostileInputTest, ClosedHullsOfTheRepositoryDoNotIntersectThemselves) {
  // No false crossings on the shipped meshes and on a fine sphere of 10^5 triangles (adjacent
  // triangles share edges and vertices, which are contacts, not crossings).
  for (const char* f : {"meshes/box_barge.obj", "meshes/harbour_boat.obj", "meshes/seed_cylinder_1.obj",
                        "meshes/seed_cylinder_2.obj", "meshes/sphere_r1.obj", "meshes/wigley.obj"}) {
    MeshValidationOptions closed;
    closed.require_closed = true;
    EXPECT_NO_THROW(loadMesh(test::sourcePath(f), nullptr, closed)) << f;
  }
  const TriangleMesh sphere = makeSphere(1.0, 225, 224);
  ASSERT_GT(sphere.triangleCount(), 100000u);
  EXPECT_TRUE(findSelfIntersections(sphere).empty());
  // A dent pushed through the opposite wall: the sphere's north pole moved below its south pole
  // (off the axis, so that the crossings are not along the meridians the two caps share).
  TriangleMesh dented = makeSphere(1.0, 16, 32);
  for (auto& v : dented.vertices)
    if (v.z() > 0.99) v = Vec3(0.05, 0.03, -1.5);
  EXPECT_FALSE(findSelfIntersections(dented).empty());
}

TEST(HostileInputTest, DuplicateFacesAndNonManifoldEdgesAreReportedAsSuch) {
  MeshValidationOptions closed;
  closed.require_closed = true;
  TriangleMesh dup = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  dup.name = "dup.obj";
  dup.triangles.push_back(dup.triangles[3]);
  expectErrorWith([&] { validateMesh(dup, closed); }, {"dup.obj", "duplicate face", "triangles (3, "});
  // A fin: a triangle hung on one of the box's edges makes that edge shared by three triangles.
  TriangleMesh fin = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  fin.name = "fin.obj";
  const auto t0 = fin.triangles[0];
  fin.vertices.push_back(Vec3(5, 5, 5));
  fin.triangles.push_back({t0[0], t0[1], int(fin.vertices.size()) - 1});
  try {
    validateMesh(fin, closed);
    ADD_FAILURE() << "a non-manifold hull was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("non-manifold"), std::string::npos) << what;
    EXPECT_EQ(what.find("0 boundary edge"), std::string::npos) << what;
  }
}

TEST(HostileInputTest, MeshSizeAndPlyHeaderAreCheckedBeforeTheWork) {
  TriangleMesh box = makeBox(1, 1, 0.5, 0.5, 4, 4, 4);
  box.name = "big.obj";
  MeshValidationOptions small;
  small.max_triangles = 10;
  expectErrorWith([&] { validateMesh(box, small); }, {"big.obj", "triangles, more than the limit of 10"});
  // A PLY header claiming 2^31 vertices in a file of a few hundred bytes: refused before assimp
  // allocates them.
  const std::string dir = test::scratchDir("hostile_ply");
  const std::string ply = test::writeFile(dir + "/huge.ply",
                                          "ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\n"
                                          "property float x\nproperty float y\nproperty float z\n"
                                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                          "0123456789012345678901234567890123456789");
  expectErrorWith([&] { loadMesh(ply); }, {"huge.ply", "2147483648 vertex", "bytes after the header"});
  expectErrorWith([&] { bem::checkPanelBudget(limits::kMaxBemPanels + 1); }, {"10001 immersed panels", "GB"});
  EXPECT_NO_THROW(bem::checkPanelBudget(limits::kMaxBemPanels));
}

HydroDatabase dampingDatabase(double b33_scale, double b35) {
  HydroDatabase db;
  db.source = "neg.json";
  db.omega = {0.5, 1.0, 1.5, 2.0};
  db.heading = {0.0};
  for (double w : db.omega) {
    db.added_mass.push_back(Mat6::Identity() * 1000.0);
    Mat6 b = Mat6::Identity() * 100.0;
    b(2, 2) = b33_scale * 100.0 * w;
    b(2, 4) = b(4, 2) = b35;
    db.damping.push_back(b);
  }
  return db;
}

TEST(HostileInputTest, NegativeOrIndefiniteDampingIsRefusedOrWarnedWithTheFrequencies) {
  expectErrorWith([] { checkDampingPassivity(dampingDatabase(-1.0, 0.0)); },
                  {"neg.json", "heave", "B33", "negative", "0.5, 1, 1.5, 2"});
  EXPECT_TRUE(checkDampingPassivity(dampingDatabase(1.0, 0.0)).empty());
  // Negative at one frequency only, its integral positive: a warning with that frequency.
  HydroDatabase local = dampingDatabase(1.0, 0.0);
  local.damping[2](2, 2) = -20.0;
  const auto noise = checkDampingPassivity(local);
  ASSERT_FALSE(noise.empty());
  EXPECT_NE(noise[0].find("B33 is negative (-20 at omega = 1.5 rad/s)"), std::string::npos) << noise[0];
  // B35 = 500 with B33 and B55 of order 100: |B35| > sqrt(B33 B55), not semi-definite.
  const auto warnings = checkDampingPassivity(dampingDatabase(1.0, 500.0));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("not positive semi-definite"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("omega = 0.5"), std::string::npos) << warnings[0];
}

const char* kBox = R"("mesh": {"generator": "box", "length": 2, "beam": 2, "draft": 0.5, "freeboard": 0.5})";

std::string sceneText(const std::string& body_extra, const std::string& top_extra = "") {
  return std::string(R"({"bodies": [{"name": "b", )") + kBox + R"(, "mass": 2050)" + body_extra + "}]" + top_extra +
         "}";
}

TEST(HostileInputTest, SceneFieldsOutOfRangeAreNamed) {
  auto parse = [](const std::string& text) { return [text] { parseScene(text, "h.json"); }; };
  expectErrorWith(parse(R"({"current": {}})"), {"h.json", "current needs \"velocity\""});
  expectErrorWith(parse(R"({"wind": {}})"), {"h.json", "wind needs \"velocity\""});
  expectErrorWith(parse(R"({"dt": 1e999})"), {"h.json", "number overflow"});
  expectErrorWith(parse(sceneText(R"(, "inertia": [[0, 0, 0], [0, 0, 0], [0, 0, 0]])")),
                  {"h.json", "bodies[0].inertia", "positive definite"});
  expectErrorWith(parse(sceneText("", R"(, "output_interval": 1e300)")), {"h.json", "output_interval 1e+300"});
  expectErrorWith(parse(sceneText(R"(, "position": [1e300, 0, 0])")), {"bodies[0].position", "limit of 1e+08 m"});
  expectErrorWith(parse(sceneText(R"(, "velocity": [0, 0, 1e200])")), {"bodies[0].velocity", "limit of 1000 m/s"});
  expectErrorWith(parse(sceneText("", R"(, "duration": 1e30)")), {"h.json", "duration 1e+30 s", "limit of 1e+08 steps"});
  expectErrorWith(parse(sceneText("", R"(, "duration": -5)")), {"h.json", "duration must be positive"});
  expectErrorWith(parse(sceneText("", R"(, "threads": -1)")), {"h.json", "threads", "must be in [0, 1024]"});
  expectErrorWith(parse(sceneText("", R"(, "threads": 2.5)")), {"h.json", "threads", "must be an integer"});
  // A 1e6 m wave and one of H / lambda = 2: beyond breaking (a 4 s wave is 24.98 m long).
  expectErrorWith(parse(sceneText("", R"(, "waves": {"type": "regular", "amplitude": 1e6, "period": 4})")),
                  {"waves", "breaking limit 1/7"});
  expectErrorWith(parse(sceneText("", R"(, "waves": {"type": "regular", "amplitude": 24.98, "period": 4})")),
                  {"waves", "steepness H/lambda = 1.99", "breaking"});
  expectErrorWith(parse(sceneText("", R"(, "waves": {"type": "irregular", "hs": 40, "tp": 4})")),
                  {"waves", "significant height", "breaking"});
  expectErrorWith(parse(sceneText("", R"(, "water": {"depth": 5}, "waves": {"type": "regular", "amplitude": 2.5, "period": 20})")),
                  {"waves", "0.78 h"});
  // A steep but legal wave parses (with a warning on stderr).
  EXPECT_NO_THROW(parseScene(sceneText("", R"(, "waves": {"type": "regular", "amplitude": 1.5, "period": 4})"), "h.json"));
}

TEST(HostileInputTest, RunLengthOverrideGoesThroughTheSceneLimits) {
  const SceneDef scene = parseScene(sceneText(""), "h.json");
  expectErrorWith([&] { checkRunLength(scene, INFINITY, "--duration inf"); }, {"--duration inf", "finite"});
  expectErrorWith([&] { checkRunLength(scene, 1e12, "--duration 1e12"); }, {"1e+14 steps", "limit"});
  expectErrorWith([&] { checkRunLength(scene, -5, "--duration -5"); }, {"positive"});
  EXPECT_NO_THROW(checkRunLength(scene, 100.0, "--duration 100"));
}

TEST(HostileInputTest, BodiesPlacedAgainstTheirHullOrTheBedAreRefused) {
  // A CG 1e6 m from the hull would spin it at 2e7 rad/s.
  expectErrorWith([] { Simulation sim(parseScene(sceneText(R"(, "cg": [1e6, 0, 0])"), "h.json")); },
                  {"body 'b'", "cg (1e+06, 0, 0)", "outside the hull"});
  // The keel 0.5 m deep in water 0.3 m deep (bem refuses the same hull; so must run).
  expectErrorWith([] { Simulation sim(parseScene(sceneText("", R"(, "water": {"depth": 0.3})"), "h.json")); },
                  {"body 'b'", "keel reaches z = -0.5", "sea bed at z = -0.3"});
  // A generator without bounds on its resolution, or with an unknown parameter.
  MeshSourceDef sphere;
  sphere.generator = "sphere";
  sphere.params["n_lat"] = 1e9;
  expectErrorWith([&] { buildMesh(sphere); }, {"n_lat", "whole number from 1 to 2000"});
  sphere.params["n_lat"] = 2000;
  sphere.params["n_lon"] = 2000;
  expectErrorWith([&] { buildMesh(sphere); }, {"8e+06 triangles", "limit of 1000000"});
  sphere.params = {{"radius", 1.0}, {"n_latt", 10.0}};
  expectErrorWith([&] { buildMesh(sphere); }, {"no parameter 'n_latt'", "n_lat, n_lon, radius"});
}

TEST(HostileInputTest, DtCheckedAgainWhenABodyEntersTheWater) {
  // Dropped from 20 m with dt = 0.5 s: no waterplane at the start, so the start check passes; it
  // must fail as the box enters the water (heave period of a 2 x 2 box of 0.5 m draft: 1.42 s).
  Simulation sim(parseScene(sceneText(R"(, "position": [0, 0, 20])", R"(, "dt": 0.5, "duration": 10)"), "h.json"));
  expectErrorWith([&] { for (int i = 0; i < 20; ++i) sim.step(); },
                  {"dt = 0.5 s is unstable", "as it enters the water at t = ", "heave natural period"});
}

TEST(HostileInputTest, AStateThatBlowsUpStopsWithTheBodyTheComponentAndTheTime) {
  // A heave spring with omega dt = 3 (omega = 300 rad/s, dt = 0.01 s): explicit integration
  // multiplies the deviation by about -7 per step, so the hull passes 50 g within a few steps.
  // Froude-Krylov off, so that no hydrostatic dt check stops it first.
  const std::string scene = std::string(R"({"bodies": [{"name": "b", )") + kBox +
                            R"(, "mass": 1000, "position": [0, 0, 5], "dofs": ["heave"],
      "forces": {"froude_krylov": false}, "springs": [{"dof": "heave", "stiffness": 9e7}]}], "dt": 0.01})";
  Simulation sim(parseScene(scene, "h.json"));
  expectErrorWith([&] { for (int i = 0; i < 100; ++i) sim.step(); },
                  {"body 'b' at t = ", "beyond the limit of 50 g", "'spring'"});
  EXPECT_LT(sim.time(), 0.1);  // stopped within a few steps, long before anything non-finite
}

}  // namespace
}  // namespace bhydro
