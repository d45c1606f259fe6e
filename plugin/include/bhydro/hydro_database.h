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

}  // namespace bhydro
