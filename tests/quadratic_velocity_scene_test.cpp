// The scene key forces.quadratic_velocity (docs/scene-format.md; plugin/src/bullet/simulation.cpp):
// "total" adds the diffraction and radiation velocities to the quadratic pressure through
// QuadraticVelocityModel, with the panel velocities of "database": "auto" (computed once and
// cached beside the database), and refuses scenes that cannot have them. The seed paper's claim
// (Fig. 6: the corrected drift of the floating cylinder at low kR) is a check of bhydro validate
// (apps/bhydro/validate_seed_cases.cpp, cylinder1Responses).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "bhydro/bem_panel_velocities.h"
#include "bhydro/bem_solver.h"
#include "bhydro/database_cache.h"
#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/rao_analysis.h"
#include "bhydro/scene.h"
#include "bhydro/wetted_surface.h"
#include "test_support.h"

namespace bhydro {
namespace {

const double kRadius = 1.0;
const double kOmega = std::sqrt(kDefaultGravity * 1.0 / kRadius);  // kR = 1

// A hemisphere (sphere of radius 1 floating at its equator) held fixed (no free degree of
// freedom) in head seas, with diffraction from the automatic database.
std::string fixedHemisphere(const std::string& quadratic_velocity) {
  return R"({"bodies": [{"name": "ball", "mesh": {"generator": "sphere", "radius": 1, "n_lat": 12, "n_lon": 24},
      "mass": 2146.76, "gyration": [0.6, 0.6, 0.6], "database": "auto", "dofs": [],
      "forces": {"diffraction": true, "quadratic_velocity": ")" +
         quadratic_velocity + R"("}}], "dt": 0.01})";
}

// Mean surge force of the wave components per rho g A^2 R from bhydro rao's analysis.
double meanSurgeForce(const RaoResult& r) {
  double mean = 0.0;
  for (const auto& [name, t] : r.bodies[0].forces)
    if (name == "froude_krylov" || name == "diffraction" || name == "quadratic_velocity") mean += t.mean[0][0];
  return mean / (kDefaultDensity * kDefaultGravity * r.wave_amplitude[0] * r.wave_amplitude[0] * kRadius);
}

class QuadraticVelocitySceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = test::scratchDir("quadratic_velocity_cache");
    setenv("BHYDRO_CACHE_DIR", cache_.c_str(), 1);
  }
  void TearDown() override { unsetenv("BHYDRO_CACHE_DIR"); }
  std::string cache_;
};

// The fixed hemisphere at kR = 1, H / lambda = 1/100, from the scene through the automatic
// database (velocities solved, cached and interpolated to the wave frequency) to bhydro rao's
// per-component means:
// - "incident": a fixed body that is symmetric fore and aft has no mean surge force from the
//   incident wave alone (the Froude-Krylov drift is zero): below 1 % of rho g A^2 R.
// - "total": the quadratic_velocity component's mean equals the frequency-domain mean of the
//   terms it adds on the same panels and waterline: -rho v_I . v_D - 1/2 rho |v_D|^2,
//   (rho / 4) sum (2 Re(v_I . conj v_D) + |v_D|^2) n A, and the diffracted elevation's waterline
//   term -1/2 rho g oint (Re(zeta_D conj zeta_I) + |zeta_D|^2 / 2) n dl, within 8 % (measured:
//   2.5 %, 0.477 against -0.318 + 0.783 = 0.466; the automatic database is solved on its own
//   grid, 48 frequencies and 24 headings on the hull at equilibrium, and interpolated).
// - For the fixed body these two are all the near-field drift has beyond the incident wave's own
//   terms (the waterline integral of |zeta_I|^2 = 1 vanishes on a closed waterline), so the
//   frequency-domain sum is the near field to round-off and the time-domain drift with "total"
//   is the near-field drift within 6 % (measured 2.5 %; far field 0.462). Before the waterline
//   term it was -0.33 against +0.47 (docs/theory.md, "Quadratic velocity").
TEST_F(QuadraticVelocitySceneTest, FixedBodyAddsTheFrequencyDomainQuadraticVelocityMean) {
  RaoSettings s;
  s.omega = {kOmega};
  s.steepness = 0.01;
  s.periods = 6;
  s.ramp_periods = 5;
  s.settle_periods = 10;
  // "total" first: its automatic database is solved once with the panel velocities and cached
  // with them, and "incident" (the same hull, mass and settings: the same cache key) reads it
  // back. The other order solves the 48 x 24 database twice, the second time for the velocities
  // the first run did not store (a third of this test's time under the sanitizers).
  const RaoResult total = runRaoAnalysis(parseScene(fixedHemisphere("total"), "total"), s);
  const RaoResult incident = runRaoAnalysis(parseScene(fixedHemisphere("incident"), "incident"), s);
  ASSERT_TRUE(total.bodies[0].forces.count("quadratic_velocity"));
  EXPECT_FALSE(incident.bodies[0].forces.count("quadratic_velocity"));
  // The velocity table was cached beside the database.
  std::size_t tables = 0;
  for (const auto& e : std::filesystem::directory_iterator(cache_))
    tables += e.path().string().find(".velocities.bin") != std::string::npos;
  EXPECT_EQ(tables, 1u);

  // Frequency domain: the fixed body (no mass: no motions) on the hull at rest.
  bem::BemOptions o;
  o.omega = {kOmega};
  o.heading = {0.0};
  o.lid = true;
  o.compute_limits = false;
  const TriangleMesh hull = makeSphere(1.0, 12, 24);
  PanelVelocityTable table;
  const HydroDatabase fd = bem::solveHydroDatabase(hull, o, &table);
  const bem::BemSolver solver(bem::PanelMesh::fromTriangles(immersedMesh(hull)), o);
  const Eigen::MatrixXcd vI = bem::incidentVelocity(solver, kOmega, 0.0);
  const Eigen::MatrixXcd& vD = table.diffraction[0][0];
  double velocity_term = 0.0;
  for (std::size_t i = 0; i < table.area.size(); ++i) {
    const Eigen::Index r = Eigen::Index(i);
    const double q = 2.0 * (vI.row(r) * vD.row(r).adjoint())(0).real() + vD.row(r).squaredNorm();
    velocity_term += 0.25 * kDefaultDensity * q * table.area[i] * table.normal[i].x();
  }
  // The waterline term of the diffracted elevation (quadratic_velocity_model.h), its mean on the
  // fixed body: -1/2 rho g oint (Re(zeta_D conj(zeta_I)) + |zeta_D|^2 / 2) n dl.
  ASSERT_TRUE(table.hasWaterline());
  double waterline_term = 0.0;
  const double K = kOmega * kOmega / kDefaultGravity;
  for (const WaterlineEdge& e : table.waterline) {
    const Vec3 pts[3] = {e.a, 0.5 * (e.a + e.b), e.b};
    const double wts[3] = {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3cd d = (pts[k] - table.centroid[e.panel]).cast<Complex>();
      const Complex zD = Complex(0.0, kOmega / kDefaultGravity) *
                         (table.diffraction_potential[0][0][Eigen::Index(e.panel)] + (vD.row(Eigen::Index(e.panel)) * d)(0));
      const Complex zI = std::exp(Complex(0.0, K * pts[k].x()));
      waterline_term += -0.5 * kDefaultDensity * kDefaultGravity *
                        ((zD * std::conj(zI)).real() + 0.5 * std::norm(zD)) * wts[k] * (e.b - e.a).norm() * e.normal.x();
    }
  }
  const double scale = kDefaultDensity * kDefaultGravity * kRadius;
  velocity_term /= scale;
  waterline_term /= scale;
  const double near = fd.drift_near_field[0][0][0] / scale, far = fd.drift_far_field[0][0][0] / scale;
  const double td_incident = meanSurgeForce(incident), td_total = meanSurgeForce(total);
  const auto& qv = total.bodies[0].forces.at("quadratic_velocity");
  const double td_velocity = qv.mean[0][0] / (scale * total.wave_amplitude[0] * total.wave_amplitude[0]);
  std::cout << "fixed hemisphere kR = 1, drift / (rho g A^2 R): time domain incident " << td_incident << ", total "
            << td_total << " (quadratic_velocity " << td_velocity << ", frequency domain: velocity terms "
            << velocity_term << " + waterline " << waterline_term << " = " << velocity_term + waterline_term
            << "); near field " << near << ", far field " << far << "\n";
  EXPECT_LT(std::abs(td_incident), 0.01);
  EXPECT_NEAR(td_velocity, velocity_term + waterline_term, 0.08 * std::abs(velocity_term + waterline_term));
  EXPECT_LT(velocity_term, -0.1);   // not a trivial zero
  EXPECT_GT(waterline_term, 0.1);   // nor this
  EXPECT_NEAR(td_total - td_incident, td_velocity, 1e-3);  // nothing else changed
  // With the waterline term the fixed body's time-domain drift is the near field's.
  EXPECT_NEAR(velocity_term + waterline_term, near, 1e-6 * std::abs(near));
  EXPECT_NEAR(td_total, near, 0.06 * std::abs(near));
}

TEST_F(QuadraticVelocitySceneTest, BadInputIsAnErrorNamingTheField) {
  const auto message = [](const std::string& text) {
    try {
      Simulation sim(parseScene(text, "bad.json"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string body = R"({"bodies": [{"name": "ball", "mesh": {"generator": "sphere", "radius": 1,
      "n_lat": 8, "n_lon": 16}, "mass": 2146.76)";
  // An unknown value.
  const std::string unknown = message(body + R"(, "database": "auto", "forces": {"quadratic_velocity": "diffraction"}}]})");
  EXPECT_NE(unknown.find("bodies[0].forces.quadratic_velocity"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("\"incident\", \"total\" or \"complete\""), std::string::npos) << unknown;
  // No database at all.
  const std::string none = message(body + R"(, "forces": {"quadratic_velocity": "total"}}]})");
  EXPECT_NE(none.find("bodies[0].forces.quadratic_velocity"), std::string::npos) << none;
  EXPECT_NE(none.find("\"auto\""), std::string::npos) << none;
  // "total" without the Froude-Krylov quadratic pressure it completes.
  const std::string no_fk = message(
      body + R"(, "database": "auto", "forces": {"froude_krylov": false, "quadratic_velocity": "total"}}]})");
  EXPECT_NE(no_fk.find("bodies[0].forces.quadratic_velocity"), std::string::npos) << no_fk;
  // A database file holds no panel velocities: the error names the body and the key.
  bem::BemOptions o;
  o.omega = {2.0, 3.0, 4.0};
  o.heading = {0.0};
  o.compute_limits = false;
  const std::string path = test::scratchDir("quadratic_velocity_file") + "/ball.json";
  saveDatabase(bem::solveHydroDatabase(makeSphere(1.0, 8, 16), o), path);
  const std::string file =
      message(body + R"(, "database": ")" + path + R"(", "forces": {"quadratic_velocity": "total"}}]})");
  EXPECT_NE(file.find("body 'ball'"), std::string::npos) << file;
  EXPECT_NE(file.find("forces.quadratic_velocity"), std::string::npos) << file;
  EXPECT_NE(file.find("does not hold"), std::string::npos) << file;
  // "incident" with the same file is today's behaviour and builds.
  EXPECT_EQ(message(body + R"(, "database": ")" + path + R"(", "forces": {"quadratic_velocity": "incident"}}]})"),
            "no error");
}

}  // namespace
}  // namespace bhydro
