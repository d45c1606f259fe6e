// The moving body's second-order disturbance terms in the time domain (moving_body_terms_model.h)
// against the frequency-domain near-field terms at the same motions (bem_near_field_drift.h).
#include <gtest/gtest.h>

#include <cmath>

#include "bhydro/bem_near_field_drift.h"
#include "bhydro/bem_panel_velocities.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/moving_body_terms_model.h"
#include "bhydro/wetted_surface.h"
#include "reference/disturbance_drift_terms.h"
#include "test_support.h"

using namespace bhydro;

namespace {

// Re(a x conj(b)) / 2, written out (Eigen's cross conjugates complex operands).
Vec3 meanCross(const Eigen::Vector3cd& a, const Eigen::Vector3cd& b) {
  const Eigen::Vector3cd c = b.conjugate();
  return 0.5 * Eigen::Vector3cd(a[1] * c[2] - a[2] * c[1], a[2] * c[0] - a[0] * c[2], a[0] * c[1] - a[1] * c[0]).real();
}

struct Case {
  TriangleMesh hull;
  Vec3 cg;
  double omega;
  CVec6 xi;  // prescribed motion amplitudes per unit wave amplitude (translations m/m, rotations rad/m)
};

struct Means {
  MovingBodyTerms td;  // time-domain means per unit amplitude squared, body axes
  Vec6 fd_motion, fd_phase_shift, fd_rotation, fd_added_mass_frame;
};

// Runs the model over harmonic motions Re{xi A e^{-iwt}} (surge, heave, pitch; 512 substeps a
// period, three periods: the first fills the moving average, the last is averaged) and computes
// the frequency-domain means of the same terms:
//   motion        the near-field motion term of the total potential minus that of the incident
//                 wave alone (the disturbance's part; bem::NearFieldDrift)
//   phase shift   -1/2 Re{i k F_D conj(xi_1)} (head seas), F_D the solver's diffraction force
//   rotation      1/2 Re{alpha x conj(F_D + F_R - w^2 A(inf) xi)}, F_R = (w^2 A + i w B) xi the
//                 solver's radiation force (F = -A x'' - B x'), alpha = (xi_4, xi_5, 0)
//   added-mass frame  A(inf) 1/2 Re{[w x conj(v); 0]}, w = -i w alpha, v = -i w xi_t.
Means run(const Case& k, const Mat6& added_mass_inf) {
  bem::BemOptions o;
  o.reference_point = k.cg;
  o.omega = {k.omega};
  o.heading = {0.0};
  o.compute_limits = false;
  PanelVelocityTable table;
  bem::solveHydroDatabase(k.hull, o, &table);
  const double A = 1e-3, w = k.omega;
  const WaveField waves = WaveField::regular(WaveFieldSettings{}, A, w);
  MovingBodyTermsOptions options;
  options.radiation_omega = w;
  options.added_mass_inf = added_mass_inf;
  options.phase_origin = -k.cg;  // the panel solution's phases refer to the mesh origin
  MovingBodyTermsModel model(table, waves, options);
  const int per_period = 512, periods = 3;
  const double dt = 2 * kPi / w / per_period;
  auto state = [&](double t) {
    const Complex e = A * std::exp(Complex(0.0, -w * t));
    const Complex de = Complex(0.0, -w) * e;
    BodyState s;
    s.pose.position = k.cg + Vec3((k.xi[0] * e).real(), 0.0, (k.xi[2] * e).real());
    s.pose.orientation = Quat(Eigen::AngleAxisd((k.xi[4] * e).real(), Vec3::UnitY()));
    s.linear_velocity = Vec3((k.xi[0] * de).real(), 0.0, (k.xi[2] * de).real());
    s.angular_velocity = Vec3(0.0, (k.xi[4] * de).real(), 0.0);
    return s;
  };
  Means m;
  ForceContext c;
  c.waves = &waves;
  c.dt = dt;
  for (int step = 0; step < periods * per_period; ++step) {
    c.time = step * dt;
    c.state = state(c.time);
    const MovingBodyTerms t = model.terms(c);
    if (step >= (periods - 1) * per_period) {
      m.td.motion += t.motion / (per_period * A * A);
      m.td.phase_shift += t.phase_shift / (per_period * A * A);
      m.td.rotation += t.rotation / (per_period * A * A);
      m.td.added_mass_frame += t.added_mass_frame / (per_period * A * A);
    }
    ForceContext end = c;
    end.time = c.time + dt;
    end.state = state(end.time);
    model.endStep(end);
  }
  // Frequency domain on the same panels.
  const bem::BemSolver solver(bem::PanelMesh::fromTriangles(immersedMesh(k.hull)), o);
  const bem::NearFieldDrift nf(solver);
  const bem::FrequencyResult r = solver.solveFrequency(w, {0.0});
  const bem::PanelVelocities v = bem::panelVelocities(solver, nf.gradient(), r);
  m.fd_motion = reference::disturbanceDriftTerms(nf, r, v, 0, k.xi).motion;
  const CVec6& fD = r.diffraction[0];
  m.fd_phase_shift = -0.5 * (Complex(0.0, r.wavenumber) * fD * std::conj(k.xi[0])).real();
  const CVec6 fR = (w * w * r.added_mass).cast<Complex>() * k.xi + Complex(0.0, w) * r.damping.cast<Complex>() * k.xi;
  const CVec6 f1 = fD + fR - (w * w * added_mass_inf).cast<Complex>() * k.xi;  // F_D + F_R + A(inf) x''
  const Eigen::Vector3cd alpha(k.xi[3], k.xi[4], 0.0);
  m.fd_rotation << meanCross(alpha, f1.head<3>()), meanCross(alpha, f1.tail<3>());
  const Eigen::Vector3cd omega_b = Complex(0.0, -w) * Eigen::Vector3cd(k.xi[3], k.xi[4], k.xi[5]);
  const Eigen::Vector3cd v_b = Complex(0.0, -w) * Eigen::Vector3cd(k.xi.head<3>());
  Vec6 wxv = Vec6::Zero();
  wxv.head<3>() = meanCross(omega_b, v_b);
  m.fd_added_mass_frame = added_mass_inf * wxv;
  return m;
}

// Harmonic surge, heave and pitch of the size of a free body's response near kR = 1 (per unit
// wave amplitude), with phases apart so that every cross product has a mean.
CVec6 motions(double k) {
  CVec6 xi = CVec6::Zero();
  xi[0] = std::polar(0.7, 1.9);
  xi[2] = std::polar(0.8, -0.4);
  xi[4] = std::polar(0.6 * k, 0.7);
  return xi;
}

void expectClose(const char* what, double td, double fd, double tolerance, double scale) {
  std::cout << what << ": time domain " << td << ", frequency domain " << fd << " (rho g A^2 R)\n";
  EXPECT_NEAR(td, fd, tolerance * std::abs(fd)) << what;
  EXPECT_GT(std::abs(fd), 1e-3 * scale) << what << ": not a trivial zero";
}

// Each term's time mean against its frequency-domain mean, surge force and pitch moment. The
// operators are exact harmonic means of the same panel quantities; what separates the two
// domains is the three-point backward difference of the acceleration (512 substeps a period,
// second order) and, for the rotation and phase-shift terms, the diffraction force the model
// integrates from the panel potentials against the solver's own: 0.5 % (measured: below 0.05 %;
// a two-point difference gave up to 4.5 %).
void checkTerms(const Case& k, double radius) {
  const double scale = kDefaultDensity * kDefaultGravity * radius;
  const Means m = run(k, Mat6::Zero());
  expectClose("motion, surge", m.td.motion[0] / scale, m.fd_motion[0] / scale, 0.005, 1.0);
  expectClose("motion, heave", m.td.motion[2] / scale, m.fd_motion[2] / scale, 0.005, 1.0);
  expectClose("phase shift, surge", m.td.phase_shift[0] / scale, m.fd_phase_shift[0] / scale, 0.005, 1.0);
  expectClose("rotation, surge", m.td.rotation[0] / scale, m.fd_rotation[0] / scale, 0.005, 1.0);
  expectClose("rotation, heave", m.td.rotation[2] / scale, m.fd_rotation[2] / scale, 0.005, 1.0);
  EXPECT_NEAR(m.td.motion[4], m.fd_motion[4], 0.005 * m.fd_motion.tail<3>().norm() + 1e-9);
}

}  // namespace

TEST(movingBodyTermsModel, FloatingHemisphereTermsMatchTheFrequencyDomain) {
  const double w = std::sqrt(1.0 * kDefaultGravity);  // kR = 1
  checkTerms({makeSphere(1.0, 10, 24), Vec3(0, 0, -0.2), w, motions(1.0)}, 1.0);
}

TEST(movingBodyTermsModel, SeedCylinder1TermsMatchTheFrequencyDomain) {
  const double w = std::sqrt(1.25 * kDefaultGravity);  // kR = 1.25
  checkTerms({makeSeedCylinder1(), Vec3(0, 0, -1.0 + 0.485), w, motions(1.25)}, 1.0);
}

// With A(inf) given, the rotation term leaves out the added-mass force that HydroWorld applies in
// rotated axes, and the added-mass frame term takes back its -A(inf) omega x U.
TEST(movingBodyTermsModel, AddedMassInAxesThatTurnWithTheBodyIsNotRotatedTwice) {
  const double w = std::sqrt(1.0 * kDefaultGravity);
  Mat6 a_inf = Mat6::Zero();
  a_inf.diagonal() << 1000.0, 1000.0, 1500.0, 200.0, 300.0, 10.0;
  a_inf(0, 4) = a_inf(4, 0) = 150.0;
  const Case k{makeSphere(1.0, 10, 24), Vec3(0, 0, -0.2), w, motions(1.0)};
  const Means m = run(k, a_inf);
  const double scale = kDefaultDensity * kDefaultGravity;
  expectClose("rotation with A(inf), surge", m.td.rotation[0] / scale, m.fd_rotation[0] / scale, 0.005, 1.0);
  expectClose("added-mass frame, surge", m.td.added_mass_frame[0] / scale, m.fd_added_mass_frame[0] / scale, 0.005,
              1.0);
}
