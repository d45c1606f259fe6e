// Validation cases of the seed paper's Figures 3-15 (Papanikolaou & Spanos 2003): the two vertical
// cylinders in regular waves, time domain (bhydro rao: nonlinear Froude-Krylov, Cummins radiation,
// diffraction) against bullet-hydro's own frequency-domain panel solver.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include "bhydro/bem_middle_field_drift.h"
#include "bhydro/bem_near_field_drift.h"
#include "bhydro/bem_panel_velocities.h"
#include "bhydro/bem_solver.h"
#include "bhydro/database_io.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/rao_analysis.h"
#include "bhydro/spectral_analysis.h"
#include "bhydro/wetted_surface.h"
#include "reference/disturbance_drift_terms.h"
#include "validation_case.h"

namespace bhydro::validation {
namespace {

// The paper's two cylinders: R, T, KG, radius of gyration, surge spring (N/m).
struct SeedCylinder {
  int id;
  double radius, draft, kg, gyration, surge_spring;
  const char* database_stem = nullptr;  // file of its panel solution; default seed_cylinder_<id>
  // The seed paper's uniform mesh (makeSeedCylinder1/2), or this one (the scene's `cylinder`
  // generator): graded towards the bilge for the drift (docs/theory-bem.md, sec. 8.2).
  std::optional<CylinderSpec> graded = std::nullopt;
  double time_step = 0.01;  // s, the scene's dt (the RAO analysis takes T / n <= dt, n >= 64)
  TriangleMesh mesh() const {
    if (graded) return makeVerticalCylinder(*graded);
    return id == 1 ? makeSeedCylinder1() : makeSeedCylinder2();
  }
  // The scene's mesh object of the same mesh.
  std::string meshJson() const {
    if (!graded) return R"({"generator": "seed_cylinder_)" + std::to_string(id) + R"("})";
    const CylinderSpec& g = *graded;
    std::ostringstream s;
    s << R"({"generator": "cylinder")";
    for (const auto& [key, value] :
         std::vector<std::pair<const char*, double>>{{"radius", g.radius},
                                                     {"draft", g.draft},
                                                     {"freeboard", g.freeboard},
                                                     {"circumferential", g.circumferential},
                                                     {"side_submerged", g.side_submerged},
                                                     {"side_above", g.side_above},
                                                     {"bottom_rings", g.bottom_rings},
                                                     {"deck_rings", g.deck_rings},
                                                     {"grading", g.grading}})
      s << R"(, ")" << key << R"(": )" << value;
    return s.str() + "}";
  }
  Vec3 cg() const { return Vec3(0, 0, -draft + kg); }
};
const SeedCylinder kCylinder1{1, 1.0, 1.0, 0.485, 0.742, 100.0};
const SeedCylinder kCylinder2{2, 4.0, 7.9, 3.60, 4.0, 0.0};
// Cylinder 2 on a soft surge spring of cylinder 1's natural frequency (0.14 rad/s: 12 kN/m for
// its 400 t and A11), for its drift (fig06_drift_both_cylinders): free in surge it drifts, and
// the trend of its surge leaks into the first harmonics the far field is evaluated at.
const SeedCylinder kCylinder2Moored{2, 4.0, 7.9, 3.60, 4.0, 12000.0, "seed_cylinder_2_moored"};

// The seed's panels around, rows and rings graded towards the bilge (CylinderSpec::grading 1),
// for Fig. 6: the bilge's singular velocity needs them for the near field and the time domain
// (docs/theory-bem.md, sec. 8.2: cylinder 1's near field within 3 % of the far field for
// kR 0.2-1.25 on 16 graded rows, 68 % off at kR 0.6 on the seed's uniform mesh).
CylinderSpec gradedCylinder(double radius, double draft, double freeboard, int around, int side_rows, int keel_rings) {
  // radius, draft, freeboard, around, rows below and above the waterline, keel and deck rings, grading
  return CylinderSpec{radius, draft, freeboard, around, side_rows, 2, keel_rings, 3, 1.0};
}
const SeedCylinder kCylinder1Graded{1, 1.0, 1.0, 0.485, 0.742, 100.0, "seed_cylinder_1_graded",
                                    gradedCylinder(1.0, 1.0, 0.5, 32, 16, 16)};
// dt 0.025 s (T / 290 at kR 0.3, T / 160 at kR 1): MovingBodyTermsSceneTest's cylinder 2 drift
// moved by -1.9 and -1.0 % from 0.01 s at kR 0.6 and 1, for 40 % of the time domain's CPU.
const SeedCylinder kCylinder2MooredGraded{2, 4.0, 7.9, 3.60, 4.0, 12000.0, "seed_cylinder_2_moored_graded",
                                          gradedCylinder(4.0, 7.9, 2.0, 32, 16, 10), 0.025};

struct Prepared {
  std::string database_path;
  HydroDatabase db;
  double mass = 0.0;
  Mat3 inertia = Mat3::Zero();
  Vec6 extra_damping = Vec6::Zero();  // linear, per DOF, in both the time and frequency domains
  // The panel velocities of the same solution (with_velocities), for "quadratic_velocity":
  // "total": a database file does not hold them, so the scenes get them in memory.
  std::shared_ptr<const PanelVelocityTable> velocities;
};

// Linear viscous damping shared by both domains, standing for the viscous effects the paper also
// kept in its simulations: pitch and roll at 3 % of critical (the radiation damping of a
// cylinder in pitch is only ~0.6 % of critical, so without it the start-up transient lasts
// minutes and a slow whirl of the axisymmetric body sets in), and in surge a tenth of critical
// for the soft spring, which also keeps the slow surge from the negative wave-drift damping near
// the pitch resonance.
// Cylinder 2 is free in surge: there the damping stands for the "induced resistance" of the
// paper, 5 % of (m + A11) per second, so that the steady drift speed (and its Doppler shift of the
// encounter frequency, k U < 0.3 % of w) stays negligible. Heave gets 2 % of critical.
Vec6 viscousDamping(const SeedCylinder& c, double mass, double i55, double c33, double c55, double a11, double a33,
                    double a55) {
  Vec6 d = Vec6::Zero();
  d[0] = c.surge_spring > 0 ? 0.2 * std::sqrt(c.surge_spring * (mass + a11)) : 0.05 * (mass + a11);
  d[2] = 2.0 * 0.02 * std::sqrt(c33 * (mass + a33));
  d[3] = d[4] = 2.0 * 0.03 * std::sqrt(c55 * (i55 + a55));
  return d;
}

// Panel solution of a cylinder on a grid that contains the case frequencies and reaches high
// enough for the retardation kernel; written to the output directory for the scenes.
// dense_frequencies: over the band of the cases (0: 24 in quick runs, 48 in full ones).
Prepared prepare(const SeedCylinder& c, const std::vector<double>& case_omega, const Options& o,
                 bool with_velocities = false, int dense_frequencies = 0) {
  Prepared p;
  const TriangleMesh mesh = c.mesh();
  const Hydrostatics h = computeHydrostatics(mesh, c.cg());
  p.mass = kDefaultDensity * h.volume;  // floats at its design draft
  p.inertia = Vec3(p.mass * c.gyration * c.gyration, p.mass * c.gyration * c.gyration, p.mass * 0.5 * c.radius * c.radius)
                  .asDiagonal();
  bem::BemOptions b;
  b.reference_point = c.cg();
  // Dense over the band of the cases and their resonances (the retardation kernel takes B(w) as
  // piecewise linear between the solved frequencies), coarse beyond, up to kR = 2.2: below the
  // first irregular frequency of a truncated cylinder (k R = j01 coth(j01 T / R) ~ 2.4), whose
  // spurious peaks in B would otherwise ring in the kernel K(t) for ever; the kernel continues
  // B beyond with its fitted c / w^n tail.
  const double w_top = std::sqrt(kDefaultGravity * 2.2 / c.radius);
  const double w_band = 1.6 * *std::max_element(case_omega.begin(), case_omega.end());
  const int n_dense = dense_frequencies > 0 ? dense_frequencies : o.quick ? 24 : 48, n_tail = 6;
  for (int i = 1; i <= n_dense; ++i) b.omega.push_back(w_band * i / n_dense);
  for (int i = 1; i <= n_tail; ++i) b.omega.push_back(w_band + (w_top - w_band) * i / n_tail);
  for (double w : case_omega) b.omega.push_back(w);
  std::sort(b.omega.begin(), b.omega.end());
  std::vector<double> unique;
  for (double w : b.omega)
    if (unique.empty() || w > unique.back() * (1 + 1e-9)) unique.push_back(w);
  b.omega = unique;
  b.heading = {0.0};
  b.lid = true;
  b.mass.topLeftCorner<3, 3>() = p.mass * Mat3::Identity();
  b.mass.bottomRightCorner<3, 3>() = p.inertia;
  b.extra_stiffness(0, 0) = c.surge_spring;
  b.source = "seed cylinder " + std::to_string(c.id);
  {
    // The damping needs A11 and A55: one low-frequency solve first.
    bem::BemOptions first = b;
    first.omega = {b.omega.front()};
    first.compute_limits = false;
    first.mass.setZero();
    const HydroDatabase d0 = bem::solveHydroDatabase(mesh, first);
    p.extra_damping = viscousDamping(c, p.mass, p.inertia(1, 1), h.stiffness(2, 2), h.stiffness(4, 4),
                                     d0.added_mass[0](0, 0), d0.added_mass[0](2, 2), d0.added_mass[0](4, 4));
    b.extra_damping = Mat6(p.extra_damping.asDiagonal());
  }
  if (with_velocities) {
    PanelVelocityTable table;  // centroids relative to the reference point, the CG
    p.db = bem::solveHydroDatabase(mesh, b, &table);
    p.velocities = std::make_shared<const PanelVelocityTable>(std::move(table));
  } else {
    p.db = bem::solveHydroDatabase(mesh, b);
  }
  p.database_path = o.out_dir + "/" +
                    (c.database_stem ? std::string(c.database_stem) : "seed_cylinder_" + std::to_string(c.id)) + ".json";
  saveDatabase(p.db, p.database_path);
  return p;
}

// quadratic_velocity: "incident" (the seed paper's time domain) or "total" (the diffraction and
// radiation velocities added to the quadratic pressure; needs p.velocities).
SceneDef cylinderScene(const SeedCylinder& c, const Prepared& p, const std::string& quadratic_velocity = "incident") {
  std::ostringstream s;
  s << R"({"bodies": [{"name": "cylinder", "mesh": )" << c.meshJson() << R"(, "mass": )" << p.mass
    << R"(, "cg": [0, 0, )" << c.cg().z() << R"(], "inertia": [)" << p.inertia(0, 0) << ", " << p.inertia(1, 1) << ", "
    << p.inertia(2, 2) << R"(], "database": ")" << p.database_path
    << R"(", "forces": {"radiation": "convolution", "diffraction": true, "quadratic_velocity": ")" << quadratic_velocity
    << R"(", "drag": {"linear": [)";
  for (int i = 0; i < 6; ++i) s << (i ? ", " : "") << p.extra_damping[i];
  s << "]}}";
  if (c.surge_spring > 0) s << R"(, "springs": [{"dof": "surge", "stiffness": )" << c.surge_spring << "}]";
  // As in the paper: the coupled motion in surge, heave and pitch (head seas). Left free, the
  // axisymmetric body slowly trades pitch for roll through the nonlinear restoring (a whirl).
  s << R"(, "dofs": ["surge", "heave", "pitch"]}], "dt": )" << c.time_step << "}";
  SceneDef scene = parseScene(s.str(), "seed cylinder " + std::to_string(c.id));
  scene.bodies[0].panel_velocities = p.velocities;
  return scene;
}

std::size_t indexOf(const std::vector<double>& v, double x) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i] - x) < std::abs(v[best] - x)) best = i;
  return best;
}

double kOf(double w) { return w * w / kDefaultGravity; }

// Frequency-domain RAO (per A for translations, per k A for rotations) of dof at omega.
double bemRao(const HydroDatabase& db, double w, int dof) {
  const std::size_t i = indexOf(db.omega, w);
  const double a = std::abs(db.rao[0][i][dof]);
  return dof < 3 ? a : a / kOf(w);
}

// Frequencies of the heave and pitch resonances: where the frequency-domain |RAO| peaks.
std::vector<double> resonances(const HydroDatabase& db) {
  std::vector<double> out;
  for (int dof : {2, 4}) {
    std::size_t peak = 0;
    for (std::size_t j = 0; j < db.omega.size(); ++j)
      if (std::abs(db.rao[0][j][dof]) > std::abs(db.rao[0][peak][dof])) peak = j;
    out.push_back(db.omega[peak]);
  }
  return out;
}

// Within 15 % in frequency of a resonance: the motions there are large and the first-order
// comparison is held to the looser tolerance (seed paper: "discrepancies ... at the pitch
// resonance"). In a coupled system this holds for every degree of freedom.
bool nearResonance(const std::vector<double>& peaks, double w) {
  for (double p : peaks)
    if (std::abs(w - p) < 0.15 * p) return true;
  return false;
}

// The frequency-domain mean surge force of exactly the terms QuadraticVelocityModel adds for the
// freely floating body at the database's RAOs (docs/theory.md, "Quadratic velocity"): the near-
// field velocity and waterline terms (bem_near_field_drift.h) minus the same terms of the incident
// wave alone (zeta_I - x3 in the waterline, v_I in the velocity term), which the Froude-Krylov
// clipping already has. Per unit wave amplitude squared, head seas.
// And (moving_body) the frequency-domain mean of what MovingBodyTermsModel ("complete") adds at
// the same motions (docs/theory.md, "Second-order terms of a moving body"): the disturbance's
// motion term, less the diffraction model's phase shift -1/2 Re{i k F_D conj(xi_1)}, the rotation
// 1/2 Re{alpha_t x conj(F_D + F_R - F_Ainf)}, F_R = (w^2 A + i w B) xi, F_Ainf = w^2 A(inf) xi,
// alpha_t = (xi_4, xi_5, 0), and the added-mass frame A(inf) 1/2 Re[omega x conj(v); 0].
struct DisturbanceMeans {
  double total = 0.0;        // "total": velocity and waterline terms
  double moving_body = 0.0;  // "complete" adds this
};
DisturbanceMeans disturbanceTermsNearField(const SeedCylinder& c, const Prepared& p, double omega) {
  bem::BemOptions o;
  o.reference_point = c.cg();
  const bem::BemSolver solver(bem::PanelMesh::fromTriangles(immersedMesh(c.mesh())), o);
  const bem::NearFieldDrift nf(solver);
  const bem::FrequencyResult r = solver.solveFrequency(omega, {0.0});
  const bem::PanelVelocities v = bem::panelVelocities(solver, nf.gradient(), r);
  const CVec6 xi = p.db.rao[0][indexOf(p.db.omega, omega)];
  const bem::NearFieldDriftTerms d = reference::disturbanceDriftTerms(nf, r, v, 0, xi);
  DisturbanceMeans out;
  out.total = d.velocity[0] + d.waterline[0];
  const CVec6& fD = r.diffraction[0];
  const double w = omega;
  const CVec6 f1 = fD + ((w * w * (r.added_mass - p.db.added_mass_inf)).cast<Complex>() +
                         Complex(0.0, w) * r.damping.cast<Complex>()) * xi;
  // Re(a x conj(b)) / 2, surge component: (a_y conj(b_z) - a_z conj(b_y)) / 2 with a_z = 0.
  const double rotation = 0.5 * (xi[4] * std::conj(f1[2])).real();
  const double phase_shift = -0.5 * (Complex(0.0, r.wavenumber) * fD[0] * std::conj(xi[0])).real();
  // omega x v, surge: omega_y v_z - omega_z v_y, omega = -i w alpha, v = -i w xi.
  Vec6 wxv = Vec6::Zero();
  wxv[0] = 0.5 * w * w * (xi[4] * std::conj(xi[2])).real();
  wxv[2] = -0.5 * w * w * (xi[4] * std::conj(xi[0])).real();
  const double added_mass_frame = (p.db.added_mass_inf * wxv)[0];
  out.moving_body = d.motion[0] + phase_shift + rotation + added_mass_frame;
  return out;
}

// The panel solver's RAO of `dof` against kR, up to kr_max.
Curve frequencyDomainCurve(const HydroDatabase& db, int dof, double radius, double kr_max, const std::string& label) {
  Curve c{label, {}, {}, "-"};
  for (double w : db.omega) {
    const double kr = kOf(w) * radius;
    if (kr > kr_max) break;
    c.x.push_back(kr);
    c.y.push_back(bemRao(db, w, dof));
  }
  return c;
}

RaoSettings raoSettings(const std::vector<double>& omega, double steepness, const Options& o,
                        bool drifting = false) {
  RaoSettings s;
  s.encounter_frequency = drifting;
  s.omega = omega;
  s.steepness = steepness;
  s.periods = o.quick ? 8 : 12;
  s.ramp_periods = 10;
  s.settle_periods = o.quick ? 30 : 50;
  return s;
}

// Figures 3-5 and 6: cylinder 1, first-order surge, heave, pitch and the mean horizontal force.
Figure cylinder1Responses(const Options& o) {
  Figure f;
  f.id = "fig03_05_cylinder1_rao";
  f.title = "Figs. 3-6: cylinder 1 (T/R = 1), first-order responses and drift force against kR";
  // Quick: one case near the heave resonance (0.8) and none next to the pitch resonance, whose
  // large-motion nonlinearity has its own figure (fig05b), run in quick mode too.
  const std::vector<double> krs = o.quick ? std::vector<double>{0.2, 0.6, 0.8, 1.25}
                                          : std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.25};
  std::vector<double> omega;
  for (double kr : krs) omega.push_back(std::sqrt(kDefaultGravity * kr / kCylinder1.radius));
  const Prepared p = prepare(kCylinder1, omega, o, /*with_velocities=*/true);
  const RaoResult td = runRaoAnalysis(cylinderScene(kCylinder1, p), raoSettings(omega, 0.01, o));
  // Fig. 6 again with the diffraction and radiation velocities in the quadratic pressure.
  const RaoResult td_total = runRaoAnalysis(cylinderScene(kCylinder1, p, "total"), raoSettings(omega, 0.01, o));
  // And with the moving body's motion and rotation terms of the disturbance ("complete").
  const RaoResult td_complete = runRaoAnalysis(cylinderScene(kCylinder1, p, "complete"), raoSettings(omega, 0.01, o));
  const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  const char* units[] = {"x / A", "", "z / A", "", "theta / (k A)", ""};
  double worst_off = 0.0, worst_at = 0.0;
  const std::vector<double> peaks = resonances(p.db);
  for (int dof : {0, 2, 4}) {
    const Curve fd = frequencyDomainCurve(p.db, dof, kCylinder1.radius, 1.4, "frequency domain (bhydro bem)");
    Curve tdc{"time domain (bhydro rao)", {}, {}, "o"};
    for (std::size_t i = 0; i < omega.size(); ++i) {
      tdc.x.push_back(krs[i]);
      tdc.y.push_back(td.bodies[0].rao[i][dof]);
      const double ref = bemRao(p.db, omega[i], dof);
      const double err = std::abs(td.bodies[0].rao[i][dof] - ref) / std::max(ref, 1e-9);
      double& worst = nearResonance(peaks, omega[i]) ? worst_at : worst_off;
      worst = std::max(worst, err);
    }
    f.panels.push_back({std::string("Fig. ") + (dof == 0 ? "3" : dof == 2 ? "4" : "5") + ": " + names[dof], "kR",
                        units[dof], {fd, tdc}});
  }
  // Fig. 6: mean horizontal force (the zero-frequency component) per rho g A^2 R.
  const double drift_scale = kDefaultDensity * kDefaultGravity * kCylinder1.radius;
  const auto meanWaveForce = [&](const RaoResult& r, std::size_t i) {
    // The wave forces only (the spring and the damping balance them in the mean), the implicit
    // added mass among them, less the slow surge transient's inertia (rao_analysis.h).
    return bhydro::meanWaveForce(r.bodies[0], i, p.db.added_mass_zero)[0] /
           (drift_scale * r.wave_amplitude[i] * r.wave_amplitude[i]);
  };
  Curve drift{"time domain: mean horizontal wave force (incident velocity)", {}, {}, "o-"};
  Curve drift_total{"time domain, disturbance velocities and waterline elevation added", {}, {}, "s-"};
  Curve drift_complete{"time domain, complete (motion and rotation terms of the disturbance too)", {}, {}, "D-"};
  std::vector<double> near_at_case;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    drift.x.push_back(krs[i]);
    drift.y.push_back(meanWaveForce(td, i));
    drift_total.x.push_back(krs[i]);
    drift_total.y.push_back(meanWaveForce(td_total, i));
    drift_complete.x.push_back(krs[i]);
    drift_complete.y.push_back(meanWaveForce(td_complete, i));
    const std::size_t j = indexOf(p.db.omega, omega[i]);
    near_at_case.push_back(p.db.drift_near_field.empty() ? 0.0 : p.db.drift_near_field[0][j][0] / drift_scale);
  }
  // The added terms alone: the quadratic_velocity component's mean against the frequency-domain
  // mean of the same terms (velocity cross and quadratic terms, disturbance waterline terms).
  std::vector<double> td_added, fd_added, td_moving, fd_moving;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const auto& qv = td_total.bodies[0].forces.at("quadratic_velocity");
    td_added.push_back(qv.mean[i][0] / (drift_scale * td_total.wave_amplitude[i] * td_total.wave_amplitude[i]));
    const DisturbanceMeans fd = disturbanceTermsNearField(kCylinder1, p, omega[i]);
    fd_added.push_back(fd.total / drift_scale);
    const auto& mb = td_complete.bodies[0].forces.at("moving_body_terms");
    td_moving.push_back(mb.mean[i][0] / (drift_scale * td_complete.wave_amplitude[i] * td_complete.wave_amplitude[i]));
    fd_moving.push_back(fd.moving_body / drift_scale);
  }
  {
    std::ostringstream c;
    c << std::fixed << std::setprecision(4);
    for (std::size_t i = 0; i < omega.size(); ++i) {
      const std::size_t j = indexOf(p.db.omega, omega[i]);
      c << "kR " << krs[i] << ": time domain " << drift.y[i] << " (incident), " << drift_total.y[i]
        << " (total), " << drift_complete.y[i] << " (complete); frequency domain near field " << near_at_case[i] << ", far field "
        << p.db.drift_far_field[0][j][0] / drift_scale << "; added terms: time domain " << td_added[i]
        << ", frequency domain " << fd_added[i] << "; moving-body terms: time domain " << td_moving[i]
        << ", frequency domain " << fd_moving[i] << "\n";
    }
    std::fprintf(stderr, "Fig. 6 drift per rho g A^2 R:\n%s", c.str().c_str());
  }
  Panel p6{"Fig. 6: horizontal drift force", "kR", "F / (rho g A^2 R)", {drift, drift_total, drift_complete}};
  if (!p.db.drift_far_field.empty()) {
    Curve ff{"frequency domain, far field", {}, {}, "-"}, nf{"frequency domain, near field", {}, {}, "--"};
    for (std::size_t i = 0; i < p.db.omega.size(); ++i) {
      const double kr = kOf(p.db.omega[i]) * kCylinder1.radius;
      if (kr > 1.4) break;
      ff.x.push_back(kr);
      ff.y.push_back(p.db.drift_far_field[0][i][0] / (kDefaultDensity * kDefaultGravity * kCylinder1.radius));
      if (!p.db.drift_near_field.empty()) {
        nf.x.push_back(kr);
        nf.y.push_back(p.db.drift_near_field[0][i][0] / (kDefaultDensity * kDefaultGravity * kCylinder1.radius));
      }
    }
    p6.curves.push_back(ff);
    if (!nf.x.empty()) p6.curves.push_back(nf);
    // Middle field (control surface, docs/theory-bem.md, sec. 8.3) at the database's motions; no
    // lid needed below kR 1.4 (the first irregular frequency is near kR = 2.45).
    if (!p.db.rao.empty()) {
      bem::BemOptions mo;
      mo.reference_point = kCylinder1.cg();
      const bem::BemSolver solver(bem::PanelMesh::fromTriangles(immersedMesh(kCylinder1.mesh())), mo);
      const bem::MiddleFieldDrift middle(solver);
      Curve mf{"frequency domain, middle field", {}, {}, ":"};
      for (std::size_t i = 0; i < ff.x.size(); ++i) {
        const bem::FrequencyResult r = solver.solveFrequency(p.db.omega[i], {0.0});
        mf.x.push_back(ff.x[i]);
        mf.y.push_back(middle.drift(r, {p.db.rao[0][i]})[0].x() / (kDefaultDensity * kDefaultGravity * kCylinder1.radius));
      }
      p6.curves.push_back(mf);
    }
  }
  f.panels.push_back(p6);
  f.checks.push_back({"first-order surge, heave, pitch: worst relative difference away from resonances", worst_off, 0.03});
  f.checks.push_back({"... within 15 % of the heave and pitch resonances", worst_at, 0.10});
  // Fig. 6 with the disturbance terms (quadratic_velocity "total": the diffraction and radiation
  // velocities in the quadratic pressure and the disturbance elevation at the waterline): what
  // the model adds must be the frequency-domain mean of the same terms at the same motions
  // (disturbanceTermsNearField), away from the lowest kR, where the added mean is a few 1e-4
  // rho g A^2 R and the large wave (A = 0.16 m at kR = 0.2) is outside small-amplitude theory.
  // (Until the waterline term came in, this figure checked the time domain with the velocity
  // terms only against the near field at kR = 0.2, 5 %; that agreement does not survive the
  // waterline term: see the commentary.)
  double worst_added = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i)
    if (krs[i] >= 0.6) worst_added = std::max(worst_added, std::abs(td_added[i] - fd_added[i]) / std::abs(fd_added[i]));
  f.checks.push_back({"Fig. 6, kR >= 0.6: mean of the added disturbance terms, time vs frequency domain (worst relative)",
                      worst_added, 0.10});
  double worst_moving = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i)
    if (krs[i] >= 0.6) worst_moving = std::max(worst_moving, std::abs(td_moving[i] - fd_moving[i]) / std::abs(fd_moving[i]));
  // Quick run: 2 % at kR = 1.25, 0.3 % at 0.8, 20 % at 0.6 next to the pitch resonance, where the
  // time-domain motions depart from the RAOs the frequency-domain terms are taken at.
  f.checks.push_back({"Fig. 6, kR >= 0.6: mean of the moving-body terms (\"complete\"), time vs frequency domain (worst "
                      "relative; 20 % at kR = 0.6, next to the pitch resonance)",
                      worst_moving, 0.25});
  // With "complete" the time-domain drift is the near field (the same second-order pressure on
  // the same panels) for kR 0.2 to 1.25 outside +-15 % of the pitch resonance; against the far
  // field, at the time domain's own motions, the next figure (fig06_drift_both_cylinders).
  // Quick run: 7 % at kR = 0.2, 6 % at 0.6, 3 % at 0.8, 1 % at 1.25; the far field is 0.2 % to
  // 92 % away (0.6), the near field's own distance from it on this 320-panel mesh.
  double worst_complete = 0.0, worst_complete_far = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (krs[i] < 0.2 - 1e-9 || std::abs(omega[i] - peaks[1]) < 0.15 * peaks[1]) continue;
    const double far = p.db.drift_far_field[0][indexOf(p.db.omega, omega[i])][0] / drift_scale;
    worst_complete = std::max(worst_complete, std::abs(drift_complete.y[i] - near_at_case[i]) / std::abs(near_at_case[i]));
    worst_complete_far = std::max(worst_complete_far, std::abs(drift_complete.y[i] - far) / std::abs(far));
  }
  f.checks.push_back({"Fig. 6, \"complete\", kR 0.2-1.25 outside +-15 % of the pitch resonance: time domain vs near "
                      "field (worst relative; against the far field see fig06_drift_both_cylinders)",
                      worst_complete, 0.10});

  f.commentary =
      "Cylinder 1 (R = 1 m, T = 1 m, KG = 0.485 m, k_yy = 0.742 m, surge spring 0.1 kN/m, deep water, "
      "H/lambda = 1/100). The time-domain responses are the first harmonics of `bhydro rao` runs with nonlinear "
      "hydrostatics and Froude-Krylov forces on the instantaneous wetted surface, Cummins radiation (direct convolution, "
      "A(inf) implicit) and diffraction forces from the panel solver; the frequency-domain curves are the panel solver's "
      "linear RAOs on the same mesh. As in the paper, the first-order results of both methods coincide; the remaining "
      "differences are the nonlinear Froude-Krylov and hydrostatic effects at H/lambda = 1/100, largest near the pitch "
      "and heave resonances where the motions are large. The paper's own time domain added a small roll viscous damping; "
      "here both domains carry the same small linear damping (pitch and roll 3 % of critical, heave 2 %, surge a fifth "
      "of critical for the spring), without which the start-up transient of the very lightly damped pitch (0.6 % of "
      "critical from radiation) lasts minutes and a slow whirl of the axisymmetric body sets in; the panel solver "
      "runs to kR = 2.2 with the irregular frequencies removed, the kernel continuing B(w) by its fitted tail. Fig. 6 shows the time-domain mean horizontal force; the "
      "seed paper finds it overestimated at low kR because the quadratic pressure lacks the diffraction velocities.";
  {
    const std::size_t low = indexOf(krs, 0.2), high = krs.size() - 1;
    const std::size_t jl = indexOf(p.db.omega, omega[low]), jh = indexOf(p.db.omega, omega[high]);
    std::ostringstream c;
    c << std::setprecision(3) << " The second time-domain curve adds the disturbance terms (scene key quadratic_velocity "
         "\"total\"): the diffraction and radiation velocities in the quadratic pressure and the diffracted and "
         "radiated wave's own elevation at the waterline, -1/2 rho g oint [2 zeta_d (zeta_I - x3) + zeta_d^2] n dl "
         "(the time domain clips the hull at the incident-wave surface only). What they add is the frequency-domain "
         "mean of the same terms at the same motions (kR = " << krs[high] << ": " << td_added[high] << " against "
      << fd_added[high] << "; the check below), and on a fixed body the time-domain drift is then the near field "
         "(test QuadraticVelocitySceneTest: hemisphere at kR = 1, 0.477 against 0.466). On this freely floating "
         "cylinder, however, the drift with them is " << drift.y[low] << " without and " << drift_total.y[low]
      << " with them at kR = 0.2, against " << near_at_case[low] << " (near field) and "
      << p.db.drift_far_field[0][jl][0] / drift_scale << " (far field), and at kR = " << krs[high] << " "
      << drift.y[high] << " without, " << drift_total.y[high] << " with, " << near_at_case[high] << " near field, "
      << p.db.drift_far_field[0][jh][0] / drift_scale
      << " far field: the time domain with the incident wave only was close to the frequency domain by a "
         "cancellation. The velocity terms of the diffracted wave lower the drift and its waterline terms raise it "
         "more; what a moving body adds is the rest of the disturbance's second-order pressure: the first-order "
         "disturbance pressure at the displaced hull, rho X . grad(dphi_d/dt), and the rotation of the diffraction and "
         "radiation forces with the body (the third curve, quadratic_velocity \"complete\"; docs/theory.md, "
         "\"Second-order terms of a moving body\"). What those add is the frequency-domain mean of the same terms at "
         "the same motions (kR = " << krs[high] << ": " << td_moving[high] << " against " << fd_moving[high]
      << "), and the drift becomes " << drift_complete.y[high] << " at kR = " << krs[high] << " and "
      << drift_complete.y[low] << " at kR = " << krs[low] << " (worst relative difference from the near field "
         "outside the pitch resonance: " << worst_complete << ", the check below; from the far field "
      << worst_complete_far << ", as far as the near field itself is from it on this mesh). So the seed paper's explanation of its overestimated low-kR drift (the "
         "missing diffraction velocities) holds for the velocity terms alone, not once the waterline term of the same "
         "potentials is in; with every disturbance term the time domain follows the near field. "
         "Near the pitch resonance (kR 0.3 to 0.7) the frequency-domain near and far fields themselves disagree: for "
         "a freely floating body the near field is a small difference of large terms (waterline, motion and rotation "
         "terms) that converges slowly with the mesh (docs/theory-bem.md, sec. 8: 18 % from the far field at kR = 1 "
         "even with 1872 panels on this cylinder, against the 320 of the paper's mesh used here); the far field, "
         "from the Kochin function, is the reliable reference there.";
    f.commentary += c.str();
  }
  if (worst_at > 0.10)
    f.commentary +=
        " Not met at the pitch resonance itself (kR = 0.4 in the full run): there the frequency-domain pitch is about "
        "10 k A, 18 degrees at H/lambda = 1/100, far outside small-motion theory, and the nonlinear time domain settles "
        "lower; the paper reports its largest discrepancies at the pitch resonance too. The next figure shows that this "
        "departure is the nonlinearity of the large motion: it shrinks like A^2 as the steepness is lowered.";
  return f;
}

// Figures 8-9: the surge time series of cylinder 1 at kR = 1 and its spectrum.
Figure cylinder1SurgeSeries(const Options& o) {
  Figure f;
  f.id = "fig08_09_surge_series";
  f.title = "Figs. 8-9: cylinder 1 surge at kR = 1.00, time series and spectrum";
  const double w = std::sqrt(kDefaultGravity * 1.0);
  const Prepared p = prepare(kCylinder1, {w}, o);
  SceneDef scene = cylinderScene(kCylinder1, p);
  scene.waves.type = "regular";
  scene.waves.omega = w;
  scene.waves.amplitude = 0.5 * 0.01 * 2 * kPi / kOf(w);
  scene.waves.ramp_s = 10.0;
  scene.dt = 2 * kPi / w / 64;
  Simulation sim(scene);
  const double duration = o.quick ? 150.0 : 300.0;
  Curve x{"surge", {}, {}, "-"};
  std::vector<double> tail;
  const long steps = std::lround(duration / scene.dt);
  for (long i = 0; i < steps; ++i) {
    sim.step();
    const double s = sim.hydro().bodies()[0]->state().pose.position.x();
    if (i % 8 == 0) {
      x.x.push_back(sim.time());
      x.y.push_back(s);
    }
    if (sim.time() > 100.0) tail.push_back(s);
  }
  std::vector<double> om, amp;
  amplitudeSpectrum(tail, scene.dt, om, amp);
  Curve spec{"amplitude spectrum (t > 100 s)", {}, {}, "-"};
  for (std::size_t i = 0; i < om.size() && om[i] < 5.0; ++i) {
    spec.x.push_back(om[i]);
    spec.y.push_back(amp[i]);
  }
  f.panels.push_back({"Fig. 8: surge time series", "time (s)", "x (m)", {x}});
  f.panels.push_back({"Fig. 9: spectrum of the surge motion", "omega (rad/s)", "amplitude (m)", {spec}});
  double mean = 0.0;
  for (double v : tail) mean += v;
  mean /= tail.size();
  std::size_t peak = 1;
  for (std::size_t i = 1; i < spec.x.size(); ++i)
    if (spec.y[i] > spec.y[peak] && spec.x[i] > 1.0) peak = i;
  f.checks.push_back({"spectral peak at the wave frequency 3.13 rad/s (relative error)", std::abs(spec.x[peak] - w) / w, 0.02});
  f.checks.push_back({"mean surge offset is down-wave and positive (check: -mean, must be <= 0)", -mean, 0.0});
  std::ostringstream c;
  c << "The paper reports a transient that goes over into a harmonic oscillation about a mean offset of 0.03 m, the "
       "balance of the drift force and the soft surge spring, with a spectral peak at the wave frequency "
       "3.13 rad/s and a little transient energy left near the surge natural frequency 0.15 rad/s. Here the mean "
       "offset after 100 s is "
    << mean << " m.";
  f.commentary = c.str();
  return f;
}

// Figures 10-15: cylinder 2, first- and second-harmonic surge, heave and pitch; asymptotes;
// dependence on the wave height at kR = 0.5.
Figure cylinder2Responses(const Options& o) {
  Figure f;
  f.id = "fig10_15_cylinder2";
  f.title = "Figs. 10-15: cylinder 2 (T/R = 1.975), w and 2w responses, asymptotes, wave-height dependence";
  const std::vector<double> krs = o.quick ? std::vector<double>{0.05, 0.3, 0.5, 0.8}
                                          : std::vector<double>{0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0};
  std::vector<double> omega;
  for (double kr : krs) omega.push_back(std::sqrt(kDefaultGravity * kr / kCylinder2.radius));
  const Prepared p = prepare(kCylinder2, omega, o);
  const RaoResult td = runRaoAnalysis(cylinderScene(kCylinder2, p), raoSettings(omega, 0.01, o, true));
  const std::vector<double> peaks = resonances(p.db);
  double worst = 0.0, worst_at = 0.0;
  std::string resonance_note;
  for (int dof : {0, 2, 4}) {
    const Curve fd = frequencyDomainCurve(p.db, dof, kCylinder2.radius, 1.1, "w, frequency domain");
    Curve t1{"w, time domain", {}, {}, "o"}, t2{"2w, time domain", {}, {}, "s"};
    for (std::size_t i = 0; i < omega.size(); ++i) {
      const double A = td.wave_amplitude[i], k = td.wavenumber[i];
      t1.x.push_back(krs[i]);
      t1.y.push_back(td.bodies[0].rao[i][dof]);
      t2.x.push_back(krs[i]);
      // Second harmonic per k A^2 (translations) or per k^2 A^2 (rotations), the paper's scaling.
      t2.y.push_back(td.bodies[0].motion.second_amplitude[i][dof] / (dof < 3 ? k * A * A : k * k * A * A));
      const double ref = bemRao(p.db, omega[i], dof);
      const double err = std::abs(td.bodies[0].rao[i][dof] - ref) / std::max(ref, 1e-9);
      if (nearResonance(peaks, omega[i])) worst_at = std::max(worst_at, err);
      else worst = std::max(worst, err);
    }
    const char* fig = dof == 0 ? "Fig. 10: surge" : dof == 2 ? "Fig. 11: heave" : "Fig. 12: pitch";
    f.panels.push_back({fig, "kR", dof == 4 ? "theta / (k A), 2w: / (k A)^2" : "x / A, 2w: / (k A^2)", {fd, t1, t2}});
  }
  // Figs. 13-14: low-frequency asymptotes, surge -> 1 and pitch -> the frequency domain.
  const double surge_low = td.bodies[0].rao[0][0], surge_fd = bemRao(p.db, omega[0], 0);
  f.checks.push_back({"Fig. 13: surge at the lowest kR, time vs frequency domain (relative)",
                      std::abs(surge_low - surge_fd) / surge_fd, 0.03});

  // Fig. 14: the paper's asymptote of pitch comes from a reduced wave amplitude ("when the wave
  // amplitude used in the simulation method is reduced then the (w) motion converges to that
  // predicted by NEWDRIFT"): the lowest kR again at H / lambda = 1/2000.
  const RaoResult small = runRaoAnalysis(cylinderScene(kCylinder2, p), raoSettings({omega[0]}, 1.0 / 2000.0, o, true));
  const double pitch_ref = bemRao(p.db, omega[0], 4);
  f.checks.push_back({"Fig. 14: pitch at the lowest kR, reduced amplitude, equals the frequency domain (relative)",
                      std::abs(small.bodies[0].rao[0][4] - pitch_ref) / pitch_ref, 0.05});
  f.checks.push_back({"first order away from the heave and pitch resonances: worst relative difference", worst, 0.03});
  {
    std::ostringstream c;
    c << " Within 15 % of the heave and pitch resonances the worst first-order difference is " << 100.0 * worst_at
      << " % (not held to a tolerance: the paper, too, finds its largest discrepancies there). At the lowest kR the "
         "surge RAO is below 1 in both domains because of the surge damping standing for the induced resistance.";
    resonance_note = c.str();
  }
  // Fig. 15: kR = 0.5 for lambda / H from 20 to 200.
  const double w05 = std::sqrt(kDefaultGravity * 0.5 / kCylinder2.radius);
  const std::vector<double> ratios =
      o.quick ? std::vector<double>{30, 60, 120, 240} : std::vector<double>{20, 30, 45, 60, 90, 120, 240};
  Curve h1[3], h2[3];
  const int dofs[3] = {0, 2, 4};
  const char* nm[3] = {"surge", "heave", "pitch"};
  for (int d = 0; d < 3; ++d) {
    h1[d] = {std::string(nm[d]) + " w", {}, {}, "o-"};
    h2[d] = {std::string(nm[d]) + " 2w", {}, {}, "s--"};
  }
  std::vector<double> first60(3, 0.0), first120(3, 0.0), first_big(3, 0.0);
  for (double ratio : ratios) {
    const RaoResult r = runRaoAnalysis(cylinderScene(kCylinder2, p), raoSettings({w05}, 1.0 / ratio, o, true));
    for (int d = 0; d < 3; ++d) {
      const double A = r.wave_amplitude[0], k = r.wavenumber[0];
      h1[d].x.push_back(ratio);
      h1[d].y.push_back(r.bodies[0].rao[0][dofs[d]]);
      h2[d].x.push_back(ratio);
      h2[d].y.push_back(r.bodies[0].motion.second_amplitude[0][dofs[d]] / (dofs[d] < 3 ? k * A * A : k * k * A * A));
      if (ratio == 60) first60[d] = r.bodies[0].rao[0][dofs[d]];
      if (ratio == 120) first120[d] = r.bodies[0].rao[0][dofs[d]];
      if (ratio == ratios.back()) first_big[d] = r.bodies[0].rao[0][dofs[d]];
    }
  }
  f.panels.push_back({"Fig. 15: responses against lambda / H at kR = 0.5", "lambda / H", "RAO",
                      {h1[0], h1[1], h1[2], h2[0], h2[1], h2[2]}});
  double dep = 0.0, dep60 = 0.0;
  for (int d = 0; d < 3; ++d) {
    dep = std::max(dep, std::abs(first120[d] - first_big[d]) / first_big[d]);
    dep60 = std::max(dep60, std::abs(first60[d] - first_big[d]) / first_big[d]);
  }
  f.checks.push_back({"Fig. 15: first-order responses beyond lambda/H = 60 (120 vs 240), relative", dep, 0.01});
  f.commentary =
      "Cylinder 2 (R = 4 m, T = 7.9 m, KG = 3.60 m, radius of gyration 4.0 m, free in surge, H/lambda = 1/100). "
      "First-order time-domain responses follow the frequency domain above the pitch resonance; at low kR the absolute "
      "wave amplitude of constant-steepness waves is large (A = 0.63 m at kR = 0.1), and, as the paper notes, the "
      "nonlinear time-domain model departs from the linear result there. The second-harmonic responses come from the "
      "nonlinear Froude-Krylov and hydrostatic forces only (no second-order diffraction), as in the paper, so they "
      "are expected to fall below a complete second-order theory near the heave resonance. Fig. 15: the first-order "
      "responses become independent of the wave height beyond lambda/H of about 60, as the paper finds; at lambda/H = 60 "
      "itself they still differ by ";
  {
    std::ostringstream c;
    c << 100.0 * dep60 << " % from lambda/H = 240 (heave, close to its resonance, is the most sensitive). The damping "
                          "used in both domains is listed with Figs. 3-6.";
    f.commentary += c.str() + resonance_note;
  }
  return f;
}

// Fig. 6 for one seed cylinder (issue 12, validation 4 and check 1): the time-domain mean surge
// force with quadratic_velocity "complete" (meanWaveForce: every potential-flow component, the
// implicit added mass included, less the slow transient's inertia) against the frequency-domain
// far, near and middle fields at the database's RAOs (curves), and the far and near fields at the
// time domain's own first harmonics ("at the same motions", the check). Per rho g A^2 R.
struct DriftSweep {
  Panel panel;
  std::vector<double> kr, td, far_same, near_same;
  std::vector<bool> near_pitch_resonance;
};
DriftSweep seedCylinderDrift(const SeedCylinder& c, const std::vector<double>& krs, const Options& o) {
  std::vector<double> omega;
  for (double kr : krs) omega.push_back(std::sqrt(kDefaultGravity * kr / c.radius));
  // 24 frequencies over the band also in the full run, for the graded meshes' 1600-2000 panels
  // (the kernel needs fewer: MovingBodyTermsSceneTest's drift moves by 0.2 % from 30 to 15).
  const Prepared p = prepare(c, omega, o, /*with_velocities=*/true, /*dense_frequencies=*/24);
  const RaoResult td = runRaoAnalysis(cylinderScene(c, p, "complete"), raoSettings(omega, 0.01, o));
  const double scale = kDefaultDensity * kDefaultGravity * c.radius;
  bem::BemOptions so;
  so.reference_point = c.cg();
  const bem::BemSolver solver(bem::PanelMesh::fromTriangles(immersedMesh(c.mesh())), so);
  const bem::NearFieldDrift nf(solver);
  // The middle field at the cases only (on 2000 panels each frequency's costs twice its panel
  // solution), at the RAOs.
  const bem::MiddleFieldDrift middle(solver);
  const Hydrostatics h = computeHydrostatics(c.mesh(), c.cg());
  const double pitch_peak = resonances(p.db)[1];
  DriftSweep out;
  Curve tdc{"time domain, \"complete\"", {}, {}, "D"}, far_same{"far field at the time domain's motions", {}, {}, "x"};
  Curve mf{"frequency domain, middle field", {}, {}, "o"};
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double A = td.wave_amplitude[i], w = omega[i];
    CVec6 xi = CVec6::Zero();
    const auto& m = td.bodies[0].motion;
    for (int d = 0; d < 6; ++d) xi[d] = std::polar(m.first_amplitude[i][d], m.first_phase_deg[i][d] * kPi / 180.0) / A;
    const bem::FrequencyResult r = solver.solveFrequency(w, {0.0});
    const bem::PanelVelocities v = bem::panelVelocities(solver, nf.gradient(), r);
    // F1 at these motions: Froude-Krylov, diffraction, radiation and hydrostatic restoring.
    const CVec6 f1 = r.froude_krylov[0] + r.diffraction[0] +
                     ((w * w * r.added_mass).cast<Complex>() + Complex(0.0, w) * r.damping.cast<Complex>()) * xi -
                     h.stiffness.cast<Complex>() * xi;
    out.kr.push_back(krs[i]);
    out.td.push_back(bhydro::meanWaveForce(td.bodies[0], i, p.db.added_mass_zero)[0] / (scale * A * A));
    out.far_same.push_back(solver.farFieldDrift(r, 0, 0.0, xi).x() / scale);
    out.near_same.push_back(nf.drift(r, v, 0, xi, f1).total()[0] / scale);
    out.near_pitch_resonance.push_back(std::abs(w - pitch_peak) < 0.15 * pitch_peak);
    tdc.x.push_back(krs[i]);
    tdc.y.push_back(out.td.back());
    far_same.x.push_back(krs[i]);
    far_same.y.push_back(out.far_same.back());
    mf.x.push_back(krs[i]);
    mf.y.push_back(middle.drift(middle.field(r), {p.db.rao[0][indexOf(p.db.omega, w)]})[0].x() / scale);
  }
  Curve ff{"frequency domain, far field", {}, {}, "-"}, nfc{"frequency domain, near field", {}, {}, "--"};
  const double kr_top = 1.4;
  for (std::size_t j = 0; j < p.db.omega.size(); ++j) {
    const double kr = kOf(p.db.omega[j]) * c.radius;
    if (kr > kr_top) break;
    ff.x.push_back(kr);
    ff.y.push_back(p.db.drift_far_field[0][j][0] / scale);
    nfc.x.push_back(kr);
    nfc.y.push_back(p.db.drift_near_field[0][j][0] / scale);
  }
  out.panel = {"Fig. 6, cylinder " + std::to_string(c.id) + ": mean surge force", "kR", "F / (rho g A^2 R)",
               {ff, nfc, mf, tdc, far_same}};
  return out;
}

Figure seedCylindersDrift(const Options& o) {
  Figure f;
  f.id = "fig06_drift_both_cylinders";
  f.title = "Fig. 6 for both seed cylinders: time-domain drift with the complete terms, far, near and middle fields";
  // The full run's kR without the pitch resonances (cylinder 1's at kR 0.4, cylinder 2's at 0.2,
  // where the check does not apply) and with fewer points between kR 0.6 and 1.25 than before
  // the graded meshes (0.3 and 0.8 on cylinder 1, 0.2, 0.8 and 1.25 on cylinder 2), whose time
  // domain and panel solutions cost about 4 times the seed meshes'.
  const std::vector<double> kr1 = o.quick ? std::vector<double>{0.2, 0.8, 1.25}
                                          : std::vector<double>{0.2, 0.6, 1.0, 1.25};
  const std::vector<double> kr2 = o.quick ? std::vector<double>{0.6, 1.0}
                                          : std::vector<double>{0.3, 0.5, 0.6, 1.0};
  std::ostringstream table;
  table << std::setprecision(3)
        << "\n\n| cylinder | kR | time domain \"complete\" | far field, same motions | near field, same motions |"
           " TD vs far | TD vs near |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  // The quick run (ValidateTest, CI) keeps the seed's uniform meshes: the graded ones cost about
  // four times as much, and their checks are the full run's.
  const std::vector<const SeedCylinder*> cylinders =
      o.quick ? std::vector<const SeedCylinder*>{&kCylinder1, &kCylinder2Moored}
              : std::vector<const SeedCylinder*>{&kCylinder1Graded, &kCylinder2MooredGraded};
  for (const SeedCylinder* c : cylinders) {
    const DriftSweep d = seedCylinderDrift(*c, c->id == 1 ? kr1 : kr2, o);
    f.panels.push_back(d.panel);
    double worst_far = 0.0, worst_near = 0.0;
    for (std::size_t i = 0; i < d.kr.size(); ++i) {
      const double e_far = std::abs(d.td[i] - d.far_same[i]) / std::abs(d.far_same[i]);
      const double e_near = std::abs(d.td[i] - d.near_same[i]) / std::abs(d.near_same[i]);
      table << "| " << c->id << " | " << d.kr[i] << (d.near_pitch_resonance[i] ? " (pitch resonance)" : "") << " | "
            << d.td[i] << " | " << d.far_same[i] << " | " << d.near_same[i] << " | " << 100 * e_far << " % | "
            << 100 * e_near << " % |\n";
      if (d.near_pitch_resonance[i]) continue;
      worst_far = std::max(worst_far, e_far);
      worst_near = std::max(worst_near, e_near);
    }
    const std::string name = "cylinder " + std::to_string(c->id);
    // Issue 12's 10 % against the far field on the graded meshes, where the near field is within
    // 1-6 % of the far field (docs/theory-bem.md, sec. 8.2: cylinder 1's 16 rows, cylinder 2's
    // 32 x 16 x 10); the time domain against the near field of the same mesh at 10 %. On the
    // seed's uniform meshes (the quick run) the near field itself is off the far field at the
    // sharp bilge: cylinder 1 by 10-70 % (held at 100 % so that a regression shows), cylinder 2
    // by 14 % at kR 0.6 (held at 15 %).
    // On the graded meshes cylinder 1 is at 13 % at kR 0.6, where the drift rises steeply
    // above the pitch resonance (0.51 to 0.96 rho g A^2 R from kR 0.6 to 0.67) and the time
    // domain falls below both fields (0.46 against 0.53 far and 0.55 near): held at 15 % (100 %
    // before), not met; cylinder 2 meets the 10 % (9.5 % at kR 0.3, 20.6 % on its seed mesh).
    const bool graded = c->graded.has_value();
    const bool issue_met = graded && c->id == 2;
    f.checks.push_back({name + ", kR 0.2-1.25 outside +-15 % of the pitch resonance: time domain vs near field at the "
                               "same motions (worst relative)",
                        worst_near, 0.10});
    f.checks.push_back({name + ", same: time domain vs far field at the same motions (worst relative; issue 12's 10 %" +
                            (issue_met ? std::string(")") : ", not met)"),
                        worst_far, issue_met ? 0.10 : graded ? 0.15 : c->id == 1 ? 1.0 : 0.15});
  }
  f.commentary =
      "Fig. 6 of the seed paper for both cylinders, in regular head waves of H/lambda = 1/100 (cylinder 1 on its 0.1 "
      "kN/m surge spring, cylinder 2 on a 12 kN/m spring of the same natural frequency, 0.14 rad/s, and a fifth of "
      "critical damping: free in surge, as in Figs. 10-15, it drifts, and the trend of its surge leaks into the first "
      "harmonics the far field is taken at). The time domain runs with quadratic_velocity \"complete\" (the disturbance's velocity, waterline, "
      "motion and rotation terms; docs/theory.md, \"Second-order terms of a moving body\"); its drift is the mean of "
      "every potential-flow force component, the implicit added mass among them, less the inertia of the slow surge "
      "transient (A(0) times its mean acceleration over the window; docs/theory.md, \"Measuring the drift of a moored "
      "body\"). The frequency-domain curves are the far (momentum), near (pressure) and middle (control surface) "
      "fields at the panel solver's RAOs; the crosses are the far field at the time domain's own first harmonics, the "
      "comparison issue 12 asks (\"at the same motions\"). Both cylinders are meshed graded towards the bilge "
      "(the scene's cylinder generator, grading 1): cylinder 1 with the seed's 32 panels around and 16 side rows "
      "and 16 keel rings (2016 immersed triangles), cylinder 2 with 32 around, 16 rows and 10 rings (1632), on "
      "which the near field converges on the far field (docs/theory-bem.md, sec. 8.2: the bilge's singular velocity, "
      "integrated at the edge points); on the seed's uniform meshes (320 and 360 panels) cylinder 1's near field was "
      "up to 68 % off the far field at kR 0.6 and the time domain with it. The time domain follows the near field at "
      "the same motions (the same second-order pressure at the same points). The full run has fewer kR points than "
      "on the seed meshes (the graded meshes' panel solutions and time domain cost about four times as much) and 24 "
      "frequencies over the band; the middle field (circles) at the cases' kR only, and cylinder 2's time step "
      "0.025 s." + std::string(o.quick ? " (The quick run keeps the seed's uniform meshes.)" : "") + table.str();
  return f;
}

// Cylinder 1 at its pitch resonance (kR = 0.4, where the frequency-domain pitch RAO peaks) for
// decreasing wave steepness: the first-order time-domain pitch must tend to the linear RAO as
// the motion becomes small, and its departure at H/lambda = 1/100 (pitch about 18 degrees) must
// shrink like the square of the amplitude, as a cubic restoring nonlinearity (wall-sided
// stiffening, GZ = (GM + BM tan^2(theta) / 2) sin(theta)) detunes a resonance.
Figure cylinder1PitchResonance(const Options& o) {
  Figure f;
  f.id = "fig05b_pitch_resonance_steepness";
  f.title = "Cylinder 1 at its pitch resonance (kR = 0.4) against wave steepness";
  const double kr = 0.4, w = std::sqrt(kDefaultGravity * kr / kCylinder1.radius);
  const Prepared p = prepare(kCylinder1, {w}, o);
  const std::vector<double> steepness =
      o.quick ? std::vector<double>{1.0 / 100, 1.0 / 400} : std::vector<double>{1.0 / 100, 1.0 / 200, 1.0 / 400, 1.0 / 800};
  const double fd = bemRao(p.db, w, 4);
  Curve td{"time domain, first harmonic / frequency domain RAO", {}, {}, "o-"};
  Curve one{"linear theory", {}, {}, "k--"};
  std::vector<double> difference;
  for (double st : steepness) {
    const RaoResult r = runRaoAnalysis(cylinderScene(kCylinder1, p), raoSettings({w}, st, o));
    const double ratio = r.bodies[0].rao[0][4] / fd;
    td.x.push_back(1.0 / st);
    td.y.push_back(ratio);
    one.x.push_back(1.0 / st);
    one.y.push_back(1.0);
    difference.push_back(std::abs(ratio - 1.0));
  }
  f.panels.push_back({"pitch at kR = 0.4 (frequency-domain RAO " + std::to_string(fd).substr(0, 5) + " k A)", "lambda / H",
                      "theta_1 / theta_RAO", {td, one}});
  const std::size_t at_400 = o.quick ? 1 : 2;  // index of H/lambda = 1/400
  f.checks.push_back({"pitch at resonance, H/lambda = 1/400: time vs frequency domain (relative)", difference[at_400], 0.03});
  f.checks.push_back({"the departure shrinks like A^2: difference(1/400) / difference(1/100) (A^2 scaling: 0.0625)",
                      difference[at_400] / difference.front(), 0.15});
  std::ostringstream c;
  c << std::setprecision(3) << "At the pitch resonance of cylinder 1 the frequency-domain pitch is " << fd
    << " k A, about 18 degrees at the paper's H/lambda = 1/100, and the nonlinear time domain settles "
    << 100.0 * difference.front() << " % lower (the one check of Figs. 3-6 that fails in the full run). Lowering the "
       "steepness, the time domain converges to the linear result: ";
  for (std::size_t i = 0; i < steepness.size(); ++i)
    c << (i ? ", " : "") << 100.0 * difference[i] << " % at lambda/H = " << 1.0 / steepness[i];
  c << ". The departure falls roughly with the square of the amplitude, the signature of the cubic restoring "
       "nonlinearity of a wall-sided body (the righting arm grows by BM tan^2(theta) / 2, about 5 % of GM at 18 "
       "degrees, which detunes the lightly damped resonance), not of an error in the linear force model.";
  f.commentary = c.str();
  return f;
}

const bool registered =
    registerCase({"fig03_05_cylinder1_rao", "Cylinder 1 first-order responses", cylinder1Responses}) &&
    registerCase({"fig08_09_surge_series", "Cylinder 1 surge series", cylinder1SurgeSeries}) &&
    registerCase({"fig05b_pitch_resonance_steepness", "Cylinder 1 pitch resonance vs steepness", cylinder1PitchResonance}) &&
    registerCase({"fig10_15_cylinder2", "Cylinder 2 responses", cylinder2Responses}) &&
    registerCase({"fig06_drift_both_cylinders", "Fig. 6 for both cylinders, complete terms", seedCylindersDrift});

}  // namespace
}  // namespace bhydro::validation
