// Frequency-domain hydrodynamic coefficients of one body: what the panel solver writes and the
// importers read, and what the time-domain radiation and diffraction models consume.
//
// Time convention: a harmonic quantity q(t) = Re{ Q exp(-i w t) } (the NEMOH / Capytaine
// convention). Importers of exp(+i w t) formats (WAMIT) conjugate on import.
// Wave excitation is per unit incident-wave amplitude, for the wave
// eta = Re{ A exp(i (k x cos beta + k y sin beta - w t)) }, i.e. with its crest at the
// reference point at t = 0. Forces and moments are about `reference_point` (the CG unless the
// file said otherwise), in the body's axes at its equilibrium position.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bhydro/types.h"

namespace bhydro {

using Complex = std::complex<double>;
using CVec6 = Eigen::Matrix<Complex, 6, 1>;

struct HydroDatabase {
  std::string source;                 // file or solver description, for messages
  double density = kDefaultDensity;   // kg/m^3
  double gravity = kDefaultGravity;   // m/s^2
  double depth = kInfiniteDepth;      // m
  Vec3 reference_point = Vec3::Zero();  // m, mesh coordinates (calm water at z = 0)

  std::vector<double> omega;    // rad/s, strictly increasing
  std::vector<double> heading;  // rad, strictly increasing

  std::vector<Mat6> added_mass;  // [omega], kg, kg m, kg m^2
  std::vector<Mat6> damping;     // [omega], kg/s, ...
  bool has_added_mass_inf = false;
  Mat6 added_mass_inf = Mat6::Zero();
  bool has_added_mass_zero = false;
  Mat6 added_mass_zero = Mat6::Zero();

  // [heading][omega], per unit wave amplitude (N/m, N m/m).
  std::vector<std::vector<CVec6>> excitation;     // Froude-Krylov + diffraction
  std::vector<std::vector<CVec6>> froude_krylov;
  std::vector<std::vector<CVec6>> diffraction;
  std::vector<std::vector<CVec6>> rao;            // optional: m/m, rad/m
  std::vector<std::vector<Vec6>> drift_near_field;  // optional, mean force per A^2 (N/m^2)
  std::vector<std::vector<Vec6>> drift_far_field;   // optional
  // optional: the control surface's F_x, F_y, M_z (components 0, 1, 5; the others 0), N/m^2 per A^2
  // and N m/m^2 (bem_middle_field_drift.h)
  std::vector<std::vector<Vec6>> drift_middle_field;

  // Hydrostatics at equilibrium, about reference_point (optional: zero when absent).
  Mat6 hydrostatic_stiffness = Mat6::Zero();
  double volume = 0.0;
  Vec3 center_of_buoyancy = Vec3::Zero();
  Mat6 mass_matrix = Mat6::Zero();  // optional, zero when absent

  std::size_t frequencyCount() const { return omega.size(); }
  std::size_t headingCount() const { return heading.size(); }
  // Throws bhydro::Error naming `source` and the field when sizes disagree or values are non-finite.
  void validate() const;
};

// Passivity of the radiation damping: a body that radiates waves loses energy to them, so B(w)
// is positive semi-definite at every frequency (Newman 1977, "Marine Hydrodynamics", sec. 6.18;
// Perez & Fossen 2008 for the kernel's passivity). A diagonal B_ii(w) negative (beyond 1e-3 of
// that coefficient's largest magnitude) is an Error naming the database, the degree of freedom
// and the frequencies when its kernel K_ii(0) = (2/pi) int B_ii dw is negative too, a warning
// otherwise (local noise of a panel solver); a further warning names the frequencies where B(w),
// scaled by its diagonal, has an eigenvalue below -1e-3 (a kernel that is not passive).
std::vector<std::string> checkDampingPassivity(const HydroDatabase& db);

// Re-expresses every coefficient about another point (mesh coordinates): with r = old - new,
// velocities transform as V_old = T V_new, T = [I, -[r]x; 0, I], so matrices become T^T A T and
// forces (F, M) become (F, M + r x F). Hydrostatic stiffness is left as is (it depends on the
// CG, not only on the reference point; recompute it with computeHydrostatics).
void moveReferencePoint(HydroDatabase& db, const Vec3& new_point);

// Frequency-domain coefficients of B interacting bodies (what every reader returns; a one-body
// file gives B = 1). Same conventions as HydroDatabase. The generalised dof index of body b's
// dof i (0..5: surge, sway, heave, roll, pitch, yaw) is 6 b + i; body b's forces and moments are
// about its own reference point, its rotations about that point, in world axes.
// added_mass[w](6a + i, 6b + j) is the force on body a in its dof i due to the acceleration of
// body b in its dof j (so the diagonal 6 x 6 blocks are each body's own coefficients, and
// A = A^T for a panel solution: A_ab = A_ba^T).
struct MultiBodyDatabase {
  struct Body {
    std::string name;                                 // e.g. "float" (file's name, or "body1")
    Vec3 reference_point = Vec3::Zero();              // m, world (mesh) coordinates, calm water z = 0
    Vec3 cg = Vec3::Zero();                           // m, world coordinates (zero when unknown)
    double volume = 0.0;                              // m^3 displaced (0 when unknown)
    Vec3 center_of_buoyancy = Vec3::Zero();           // m, world coordinates
    Mat6 hydrostatic_stiffness = Mat6::Zero();        // about reference_point, N/m, N, N m (zero when absent)
    Mat6 mass_matrix = Mat6::Zero();                  // about reference_point, kg, kg m, kg m^2 (zero when absent)
  };

  std::string source;                 // file or solver description, for messages
  double density = kDefaultDensity;   // kg/m^3
  double gravity = kDefaultGravity;   // m/s^2
  double depth = kInfiniteDepth;      // m
  std::vector<Body> bodies;           // B >= 1

  std::vector<double> omega;    // rad/s, strictly increasing
  std::vector<double> heading;  // rad, strictly increasing

  std::vector<Eigen::MatrixXd> added_mass;  // [omega] 6B x 6B
  std::vector<Eigen::MatrixXd> damping;     // [omega] 6B x 6B
  bool has_added_mass_inf = false;
  Eigen::MatrixXd added_mass_inf;           // 6B x 6B when has_added_mass_inf
  bool has_added_mass_zero = false;
  Eigen::MatrixXd added_mass_zero;          // 6B x 6B when has_added_mass_zero

  // [heading][omega], each 6B long, per unit wave amplitude (N/m, N m/m; RAOs m/m, rad/m).
  std::vector<std::vector<Eigen::VectorXcd>> excitation;     // Froude-Krylov + diffraction
  std::vector<std::vector<Eigen::VectorXcd>> froude_krylov;  // optional
  std::vector<std::vector<Eigen::VectorXcd>> diffraction;    // optional
  std::vector<std::vector<Eigen::VectorXcd>> rao;            // optional
  std::vector<std::vector<Eigen::VectorXd>> drift_near_field;  // optional, N/m^2 per A^2
  std::vector<std::vector<Eigen::VectorXd>> drift_far_field;   // optional
  std::vector<std::vector<Eigen::VectorXd>> drift_middle_field;  // optional (F_x, F_y, M_z of each body)

  std::vector<std::string> warnings;  // what the reader dropped or assumed (e.g. NaN frequencies)

  std::size_t bodyCount() const { return bodies.size(); }
  std::size_t dofCount() const { return 6 * bodies.size(); }
  std::size_t frequencyCount() const { return omega.size(); }
  std::size_t headingCount() const { return heading.size(); }

  // Body b (0-based) alone: its own diagonal blocks, the interaction with the other bodies
  // dropped, as a single-body database (source "FILE (body b+1 'name')").
  HydroDatabase body(std::size_t b) const;
  // The one-body database as a B = 1 multi-body one (body name `name`).
  static MultiBodyDatabase fromSingle(const HydroDatabase& db, const std::string& name = "body1");
  // Throws bhydro::Error naming `source` and the field when sizes disagree or values are non-finite.
  void validate() const;
};

// The body a caller that wants one body asked for: `body_one_based` (1..B) selects it; 0 means
// "the file's only body" and throws bhydro::Error naming the file and its B bodies when B > 1
// (never silently the first or the last).
HydroDatabase selectBody(const MultiBodyDatabase& db, int body_one_based = 0);

// The bodies `bodies` (0-based indices into db.bodies, distinct) of a multi-body database, in
// that order, with their interaction blocks: a system of fewer bodies. Throws bhydro::Error
// naming the file for an index out of range or given twice.
MultiBodyDatabase selectBodies(const MultiBodyDatabase& db, const std::vector<std::size_t>& bodies);

// Moves every body's reference point to new_points[b] (same coordinates as reference_point):
// the rigid-body transform of the 6 x 6 blocks, A'_ab = T_a^T A_ab T_b with
// T = [I, -[r]x; 0, I], r = old - new (the one-body moveReferencePoint on each pair), the
// moments of the force vectors, and the RAOs' translations; the interaction blocks keep
// A_ab = A_ba^T, and each body's mass matrix; the hydrostatic stiffness is left as it is (as the
// one-body moveReferencePoint does).
void moveReferencePoints(MultiBodyDatabase& db, const std::vector<Vec3>& new_points);

}  // namespace bhydro
