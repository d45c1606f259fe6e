// The scene key forces.second_order (docs/scene-format.md; plugin/src/bullet/scene_parser.cpp and
// simulation.cpp): Newman from the body's database file and the full QTF from a QTF file give, in a
// regular wave, the mean drift A^2 D as the second_order component's mean (bhydro rao's
// per-component analysis); bad keys and combinations are refused with the field named.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "bhydro/qtf_io.h"
#include "bhydro/rao_analysis.h"
#include "bhydro/scene.h"
#include "test_support.h"

namespace bhydro {
namespace {

// Surge drift per unit amplitude squared, N/m^2, linear in w on the table's grid.
double driftAt(double w) { return 2000.0 * w; }

HydroDatabase syntheticDatabase() {
  HydroDatabase db;
  db.source = "synthetic drift";
  db.omega = {1.0, 2.0, 3.0, 4.0};
  db.heading = {0.0};
  db.added_mass.assign(4, Mat6::Zero());
  db.damping.assign(4, Mat6::Zero());
  db.excitation.assign(1, std::vector<CVec6>(4, CVec6::Zero()));
  db.drift_near_field.assign(1, std::vector<Vec6>(4, Vec6::Zero()));
  for (std::size_t w = 0; w < 4; ++w) db.drift_near_field[0][w][0] = driftAt(db.omega[w]);
  return db;
}

std::string sphereScene(const std::string& database, const std::string& second_order) {
  return R"({"bodies": [{"name": "ball", "mesh": {"generator": "sphere", "radius": 1, "n_lat": 8, "n_lon": 16},
      "mass": 2146.76, "gyration": [0.6, 0.6, 0.6], )" +
         (database.empty() ? std::string() : "\"database\": \"" + database + "\", ") + R"("dofs": [],
      "forces": {"second_order": )" + second_order + R"(}}], "dt": 0.01})";
}

double meanSecondOrderSurge(const SceneDef& scene, double omega, double* amplitude) {
  RaoSettings s;
  s.omega = {omega};
  s.steepness = 0.01;
  s.periods = 4;
  s.ramp_periods = 2;
  s.settle_periods = 2;
  const RaoResult r = runRaoAnalysis(scene, s);
  *amplitude = r.wave_amplitude[0];
  return r.bodies[0].forces.at("second_order").mean[0][0];
}

TEST(SecondOrderSceneTest, NewmanAndQtfGiveTheMeanDriftInARegularWave) {
  const std::string dir = test::scratchDir("second_order_scene");
  const std::string db_path = dir + "/drift.json";
  saveDatabase(syntheticDatabase(), db_path);
  DifferenceQtf q = emptyDifferenceQtf({1.0, 2.0, 3.0, 4.0}, {0.0});
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j)
      q.values[0][i][j][0] = std::polar(0.5 * (driftAt(q.omega[i]) + driftAt(q.omega[j])), 0.3 * (q.omega[i] - q.omega[j]));
  const std::string qtf_path = dir + "/qtf.12d";
  saveDifferenceQtf(q, qtf_path);
  const double w = 2.5;
  double a = 0.0;
  const double newman = meanSecondOrderSurge(parseScene(sphereScene(db_path, R"({"method": "newman"})"), "newman"), w, &a);
  EXPECT_NEAR(newman, a * a * driftAt(w), 1e-3 * a * a * driftAt(w));
  // The QTF file alone (no database), at one of its frequencies (between them the diagonal is
  // interpolated bilinearly with the neighbouring off-diagonal values, docs/theory.md).
  const double w_node = 3.0;
  const double qtf = meanSecondOrderSurge(
      parseScene(sphereScene("", R"({"method": "qtf", "qtf": ")" + qtf_path + R"("})"), "qtf"), w_node, &a);
  EXPECT_NEAR(qtf, a * a * driftAt(w_node), 1e-3 * a * a * driftAt(w_node));
}

void expectSceneError(const std::string& scene, const std::string& part) {
  try {
    parseScene(scene, "scene.json");
    ADD_FAILURE() << "accepted: " << scene;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SecondOrderSceneTest, BadKeysAreRefusedNamingTheField) {
  expectSceneError(sphereScene("db.json", R"({"method": "pinkster"})"), "method");
  expectSceneError(sphereScene("db.json", R"({})"), "second_order");
  expectSceneError(sphereScene("db.json", R"({"method": "qtf"})"), "qtf");
  expectSceneError(sphereScene("db.json", R"({"method": "newman", "drift": "middle"})"), "drift");
  expectSceneError(sphereScene("db.json", R"({"method": "newman", "qtf": "a.12d"})"), "qtf");
  expectSceneError(sphereScene("", R"({"method": "newman"})"), "database");
  expectSceneError(sphereScene("db.json", R"({"method": "newman", "sped": 1})"), "sped");
  const std::string total = R"({"bodies": [{"name": "ball", "mesh": {"generator": "sphere", "radius": 1},
      "mass": 2146.76, "database": "auto",
      "forces": {"quadratic_velocity": "total", "second_order": {"method": "newman"}}}], "dt": 0.01})";
  expectSceneError(total, "counted twice");
}

}  // namespace
}  // namespace bhydro
