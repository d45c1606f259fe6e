// Issue 12's first check: freely floating bodies in regular head waves (H / lambda = 1/100), the
// time-domain mean surge force with forces.quadratic_velocity "complete" (the scene key through
// Simulation: simulation.cpp builds MovingBodyTermsModel beside QuadraticVelocityModel) against
// the frequency-domain far-field drift at the same motions, i.e. the panel solver's far field
// (Maruo) evaluated at the first harmonics the time domain settled to, and the near field at the
// same motions (the pressure integration the time domain performs term by term). The long kR
// sweeps are the validation's Fig. 6 (fig03_05_cylinder1_rao, fig10_15_cylinder2).
//
// The time-domain drift is meanWaveForce (rao_analysis.h): every potential-flow component,
// the implicit added mass included (its rotation with the body is Pinkster's alpha x F1 of the
// -A(inf) x'' force: without it the hemisphere at its heave resonance gave 0.19 instead of 0.63),
// corrected by A(0) times the mean acceleration of the slow surge transient, which 8 periods
// after 40 do not average out on a 0.1 kN/m spring (natural period 44 s; docs/theory.md,
// "Measuring the drift of a moored body").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/bem_near_field_drift.h"
#include "bhydro/bem_panel_velocities.h"
#include "bhydro/bem_solver.h"
#include "bhydro/database_io.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/rao_analysis.h"
#include "bhydro/scene.h"
#include "bhydro/wetted_surface.h"
#include "floating_cylinder_damping.h"
#include "test_support.h"

namespace bhydro {
namespace {

struct FloatingCase {
  std::string name;
  std::string generator;  // the scene's mesh generator object
  TriangleMesh mesh;
  Vec3 cg;
  double radius, gyration, spring;
  std::vector<double> kr;
  // s, the scene's time step at each kR (the RAO analysis takes T / n <= dt, n >= 64); 0.01 s
  // where not given.
  std::vector<double> dt = {};
};

struct Drift {
  double kr, time_domain, far, near;  // per rho g A^2 R; far and near at the time domain's motions
  double far_at_rao;                  // the database's far field, at the frequency-domain RAOs
  bool near_pitch_resonance = false;  // within +-15 % in frequency of the peak of the pitch RAO
};

double kOfOmega(double w) { return w * w / kDefaultGravity; }

// The scene's "cylinder" generator object of a spec (the same mesh as makeVerticalCylinder).
std::string cylinderGenerator(const CylinderSpec& c) {
  std::ostringstream s;
  s << R"({"generator": "cylinder", "radius": )" << c.radius << R"(, "draft": )" << c.draft << R"(, "freeboard": )"
    << c.freeboard << R"(, "circumferential": )" << c.circumferential << R"(, "side_submerged": )" << c.side_submerged
    << R"(, "side_above": )" << c.side_above << R"(, "bottom_rings": )" << c.bottom_rings << R"(, "deck_rings": )"
    << c.deck_rings << R"(, "grading": )" << c.grading << "}";
  return s.str();
}

// The drift of each kR with "complete" and the frequency-domain far and near fields at the same
// motions, per rho g A^2 R.
std::vector<Drift> completeDrift(const FloatingCase& k) {
  const double radius = k.radius, spring = k.spring;
  std::vector<double> omega;
  for (double kr : k.kr) omega.push_back(std::sqrt(kDefaultGravity * kr / radius));
  const Hydrostatics h = computeHydrostatics(k.mesh, k.cg);
  const double mass = kDefaultDensity * h.volume;
  const double i55 = mass * k.gyration * k.gyration;
  // The panel solution with the body's mass, spring and linear damping (so that its RAOs are the
  // motions the time domain has): frequencies for the radiation kernel up to kR = 2.2 (below the
  // first irregular frequency), the cases' own among them. 15 kernel frequencies (30 before):
  // cylinder 1's time-domain drift moved by 0.2 % at kR 0.2 and 0.03 % at kR 1.25, and by 0.0 %
  // with 60; the database's own drift is not needed (drift = false; the far field at the RAOs
  // below comes from the solve at the time domain's motions).
  bem::BemOptions o;
  o.reference_point = k.cg;
  o.drift = false;
  const double w_top = std::sqrt(kDefaultGravity * 2.2 / radius);
  const int kernel_frequencies = 15;
  for (int i = 1; i <= kernel_frequencies; ++i) o.omega.push_back(w_top * i / kernel_frequencies);
  for (double w : omega) o.omega.push_back(w);
  std::sort(o.omega.begin(), o.omega.end());
  o.heading = {0.0};
  o.lid = true;
  o.mass.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  o.mass.bottomRightCorner<3, 3>() = Vec3(i55, i55, 0.5 * mass * radius * radius).asDiagonal();
  o.extra_stiffness(0, 0) = spring;
  // Linear damping as the validation's (floating_cylinder_damping.h).
  const Vec6 damping = test::floatingBodyDamping(spring, mass, i55, h.stiffness(2, 2), h.stiffness(4, 4));
  o.extra_damping = Mat6(damping.asDiagonal());
  PanelVelocityTable table;
  const HydroDatabase db = bem::solveHydroDatabase(k.mesh, o, &table);
  const std::string path = test::scratchDir("moving_body_terms_scene") + "/" + k.name + ".json";
  saveDatabase(db, path);
  std::ostringstream s;
  s << R"({"bodies": [{"name": "body", "mesh": )" << k.generator << R"(, "mass": )" << mass
    << R"(, "cg": [0, 0, )" << k.cg.z() << R"(], "inertia": [)" << i55 << ", " << i55 << ", "
    << 0.5 * mass * radius * radius << R"(], "database": ")" << path
    << R"(", "forces": {"radiation": "convolution", "diffraction": true, "quadratic_velocity": "complete", )"
    << R"("drag": {"linear": [)" << damping[0] << ", 0, " << damping[2] << ", 0, " << damping[4] << R"(, 0]}},)"
    << R"( "springs": [{"dof": "surge", "stiffness": )" << spring << R"(}], "dofs": ["surge", "heave", "pitch"]}],)"
    << R"( "dt": 0.01})";
  SceneDef scene = parseScene(s.str(), k.name);
  scene.bodies[0].panel_velocities = std::make_shared<const PanelVelocityTable>(std::move(table));
  RaoSettings settings;
  settings.steepness = 0.01;
  settings.periods = 8;
  settings.ramp_periods = 10;
  settings.settle_periods = 30;
  std::vector<RaoResult> runs;  // one a kR, at its own time step
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (i < k.dt.size()) scene.dt = k.dt[i];
    settings.omega = {omega[i]};
    runs.push_back(runRaoAnalysis(scene, settings));
    EXPECT_TRUE(runs.back().bodies[0].forces.count("moving_body_terms"));
  }
  EXPECT_TRUE(db.has_added_mass_zero);
  // The frequency domain at the time domain's motions, on the panels of the same solution.
  bem::BemOptions fo = o;
  fo.omega = {omega.front()};
  const bem::BemSolver solver(bem::PanelMesh::fromTriangles(immersedMesh(k.mesh)), fo);
  const bem::NearFieldDrift nf(solver);
  const double rho_g_r = kDefaultDensity * kDefaultGravity * radius;
  std::vector<Drift> out;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const RaoResult& r = runs[i];
    const double A = r.wave_amplitude[0], w = omega[i];
    const auto& m = r.bodies[0].motion;
    CVec6 xi = CVec6::Zero();  // per unit wave amplitude, exp(-i w t), about the CG
    for (int d = 0; d < 6; ++d) xi[d] = std::polar(m.first_amplitude[0][d], m.first_phase_deg[0][d] * kPi / 180.0) / A;
    const bem::FrequencyResult fr = solver.solveFrequency(w, {0.0});
    const bem::PanelVelocities v = bem::panelVelocities(solver, nf.gradient(), fr);
    // F1, the first-order fluid force at these motions (for the near field's rotation term):
    // Froude-Krylov, diffraction, radiation (w^2 A + i w B) xi and hydrostatic restoring.
    const CVec6 f1 = fr.froude_krylov[0] + fr.diffraction[0] +
                     ((w * w * fr.added_mass).cast<Complex>() + Complex(0.0, w) * fr.damping.cast<Complex>()) * xi -
                     h.stiffness.cast<Complex>() * xi;
    Drift d;
    d.kr = k.kr[i];
    d.time_domain = meanWaveForce(r.bodies[0], 0, db.added_mass_zero)[0] / (rho_g_r * A * A);
    d.far = solver.farFieldDrift(fr, 0, 0.0, xi).x() / rho_g_r;
    d.near = nf.drift(fr, v, 0, xi, f1).total()[0] / rho_g_r;
    const std::size_t j = std::size_t(std::find(db.omega.begin(), db.omega.end(), w) - db.omega.begin());
    d.far_at_rao = solver.farFieldDrift(fr, 0, 0.0, db.rao[0][j]).x() / rho_g_r;
    // The issue's check holds outside +-15 % of the pitch resonance (the peak of |RAO_5| on the
    // database's frequencies: within a kernel step of it, e.g. kR 0.48 for cylinder 1's 0.41;
    // these cases lie far outside).
    std::size_t peak = 0;
    for (std::size_t q = 0; q < db.omega.size(); ++q)
      if (std::abs(db.rao[0][q][4]) > std::abs(db.rao[0][peak][4])) peak = q;
    d.near_pitch_resonance = std::abs(w - db.omega[peak]) < 0.15 * db.omega[peak];
    std::cout << k.name << ", kR = " << d.kr << ", drift / (rho g A^2 R): time domain \"complete\" " << d.time_domain
              << "; at the same motions: far field " << d.far << ", near field " << d.near
              << " (far field at the RAOs " << d.far_at_rao << "); pitch resonance at kR "
              << kOfOmega(db.omega[peak]) * radius << "\n";
    out.push_back(d);
  }
  return out;
}

// A floating hemisphere (sphere of radius 1 cut at its equator, CG 0.2 m below the waterline,
// surge spring 0.1 kN/m), a smooth body whose near and far fields converge together: kR = 1 is
// its heave resonance (w^2 ~ rho g pi R^2 / (m + A33)), where the motions are large and the drift
// is mostly the rotation terms; its pitch resonance is close by, where the check does not apply,
// but it holds there too. Measured: kR 1: 0.627 against 0.588 far and 0.670 near at the same
// motions (6.7 % and 6.3 %); kR 1.6: 0.673 against 0.628 far (7.1 %) and 0.671 near (0.3 %).
// (With dt 0.02 s these move by -2.0 and +1.3 %, kR 1.6 to 8.1 % of the far field: the hemisphere
// keeps 0.01 s.)
TEST(MovingBodyTermsSceneTest, FloatingHemisphereDriftIsTheFarFieldAtTheSameMotions) {
  for (const Drift& d : completeDrift({"hemisphere", R"({"generator": "sphere", "radius": 1, "n_lat": 12, "n_lon": 24})",
                                       makeSphere(1.0, 12, 24), Vec3(0, 0, -0.2), 1.0, 0.5, 100.0, {1.0, 1.6}})) {
    EXPECT_NEAR(d.time_domain, d.far, 0.10 * std::abs(d.far)) << "kR " << d.kr;
    EXPECT_NEAR(d.time_domain, d.near, 0.10 * std::abs(d.near)) << "kR " << d.kr;
  }
}

// Seed cylinder 2 (R = 4, T = 7.9, KG 3.6, gyration 4; the seed's 24 around, 10 side rows and 5
// keel rings, graded towards the bilge: 720 triangles), on a soft surge spring of the same
// natural frequency as cylinder 1's (0.14 rad/s: 12 kN/m for its 400 t; the paper leaves it free
// in surge, a drift the test would have to follow). With the edge points (bem_edge_velocity.h) on
// the graded mesh, measured: kR 0.6: 0.1291 against 0.1264 far (2.1 %) and 0.1318 near (2.0 %);
// kR 1: 0.2404 against 0.2318 (3.7 %) and 0.2369 (1.4 %). Issue 12's 10 % against the far field
// holds at both (on the seed's uniform mesh with the centroid rule kR 0.6 was 13 %). Time step
// 0.025 s (T / 207 and T / 160; 0.01 s before, half this test's CPU): the time-domain drift moved
// by -1.9 and -1.0 % (0.1317, 0.2427 at 0.01 s), the far field at its motions by +1.2 and -0.1 %.
TEST(MovingBodyTermsSceneTest, FloatingSeedCylinder2DriftIsTheFarFieldAtTheSameMotions) {
  CylinderSpec graded;
  graded.radius = 4.0;
  graded.draft = 7.9;
  graded.freeboard = 2.0;
  graded.circumferential = 24;
  graded.side_submerged = 10;
  graded.bottom_rings = 5;
  graded.side_above = 2;
  graded.deck_rings = 3;
  graded.grading = 1.0;
  for (const Drift& d : completeDrift({"cylinder2", cylinderGenerator(graded), makeVerticalCylinder(graded),
                                       Vec3(0, 0, -7.9 + 3.6), 4.0, 4.0, 12000.0, {0.6, 1.0}, {0.025, 0.025}})) {
    EXPECT_FALSE(d.near_pitch_resonance) << "kR " << d.kr;
    EXPECT_NEAR(d.time_domain, d.far, 0.10 * std::abs(d.far)) << "kR " << d.kr;
    EXPECT_NEAR(d.time_domain, d.near, 0.05 * std::abs(d.near)) << "kR " << d.kr;
  }
}

// Seed cylinder 1 (R = T = 1, surge spring 0.1 kN/m), where "total" gave twice the
// frequency-domain drift at kR = 1.25, on the seed's 32 panels around with 10 side rows and 10
// keel rings graded towards the bilge (`grading` 1: 1248 immersed triangles), whose singular
// velocity the near field and the time domain integrate with the edge points
// (bem_edge_velocity.h; docs/theory-bem.md, sec. 8.2, "Sharp edges"): its near field is within
// 2.1 % of the far field at kR 1.25 (the seed's 5 rows graded, 608 triangles: 6.7 %, which left
// the time domain 12.3 % off the far field there). Measured: kR 0.2: 0.01009 against 0.01070 far
// (5.7 %) and 0.01057 near (4.5 %); kR 1.25 (dt 0.028 s = T / 65: the drift moved by -0.12 %
// from 0.01 s, for a fifth of the time domain's steps): 0.3865 against 0.3536 far (9.3 %) and
// 0.3618 near (6.8 %). Issue 12's 10 % against the far field holds at both. The time domain
// against the near field of the same mesh: at kR 0.2 the short window's residue of the slow
// surge transient (A = 0.16 m on a 1 m draft); at kR 1.25 the time domain stays at 0.387 from 5 to
// 10 rows (0.392 on 5) while the near field moves 2.9 % towards the far field, and it moves by
// less than 0.4 % with dt halved (0.005 s), the settling run 80 periods instead of 30 or 60
// kernel frequencies instead of 15: a part of the time domain's own mean, 6 % of the drift at
// kR 1 and 1.25, that is not the mesh's and not yet explained (docs/theory.md, "Second-order
// terms of a moving body"), held at 8 %.
TEST(MovingBodyTermsSceneTest, FloatingSeedCylinder1DriftIsTheFarFieldAtTheSameMotions) {
  CylinderSpec graded;
  graded.side_submerged = graded.bottom_rings = 10;
  graded.grading = 1.0;
  graded.side_above = 2;
  graded.deck_rings = 3;
  for (const Drift& d : completeDrift({"cylinder1", cylinderGenerator(graded), makeVerticalCylinder(graded),
                                       Vec3(0, 0, -1.0 + 0.485), 1.0, 0.742, 100.0, {0.2, 1.25}, {0.01, 0.028}})) {
    EXPECT_FALSE(d.near_pitch_resonance) << "kR " << d.kr;
    EXPECT_NEAR(d.time_domain, d.near, (d.kr < 0.5 ? 0.10 : 0.08) * std::abs(d.near)) << "kR " << d.kr;
    EXPECT_NEAR(d.time_domain, d.far, 0.10 * std::abs(d.far)) << "kR " << d.kr;
  }
}

}  // namespace
}  // namespace bhydro
