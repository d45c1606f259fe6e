// Middle-field (control-surface) mean drift force and yaw moment, and the far-field yaw drift
// moment from the Kochin function (docs/theory-bem.md, secs. 6.1 and 8.3).
//
// The near field (bem_near_field_drift.h) needs the fluid velocity on the hull, which is singular
// at sharp edges (a cylinder's bilge), so it converges slowly there. The momentum balance of the
// fluid between the hull and a fixed closed control surface S_C that encloses it (Chen 2007,
// "Middle-field formulation for the computation of wave-drift loads", J. Eng. Math. 59, 61-82;
// Dai 1998; Ferreira & Lee 1995) moves the integration to S_C, where the flow is smooth: the
// velocity there comes from the panel solution through Green's representation (fieldValues), and
// the result is as accurate as the first-order solution, whatever the hull's edges.
#pragma once

#include <vector>

#include "bhydro/bem_solver.h"

namespace bhydro::bem {

// The control surface: the vertical circular cylinder r = radius about the reference point's
// vertical, from z = -depth to the calm water z = 0, closed by the disc z = -depth.
struct ControlSurfaceDef {
  double radius = 0.0;  // m, R_c; 0: 1.5 times the hull's largest horizontal distance from the axis
  double depth = 0.0;   // m, D; 0: the draft plus the clearance (R_c - that largest distance), at most the sea depth
  int azimuthal = 72;   // points around (trapezoid rule, spectrally accurate in the azimuth)
  int vertical = 16;    // Gauss-Legendre points on the side, z in [-D, 0]
  int radial = 12;      // Gauss-Legendre points on the disc's radius
};

// Potential and velocity of panel solutions at field points off the hull, from Green's
// representation (x in the fluid, n out of the body, G the free-surface Green function):
//   4 pi phi(x) = int_S [phi(xi) dG(x, xi)/dn_xi - (dphi/dn)(xi) G(x, xi)] dS,
// and its x-gradient (docs/theory-bem.md, eq. (8.1)). phi and vn are N x C (columns of panel
// potentials and normal velocities at frequency omega); potential is P x C, velocity[c] is P x 3.
// Any depth: in finite depth with the finite-depth Green function (its second derivatives by
// central differences, docs/theory-bem.md, sec. 8.3). Points must lie in the fluid, not on the hull.
struct FieldValues {
  Eigen::MatrixXcd potential;
  std::vector<Eigen::MatrixXcd> velocity;
};
FieldValues fieldValues(const BemSolver& solver, double omega, const std::vector<Vec3>& points,
                        const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& vn);

// Mean horizontal drift force and yaw moment about the reference point per unit wave amplitude
// squared by the momentum and angular-momentum balance on the control surface (n out of the
// fluid volume, overbars time means, u = grad Phi the total first-order velocity):
//   F_h = -rho int_SC [mean(u_h (u . n)) - 1/2 mean(|u|^2) n_h] dS - 1/2 rho g oint_C mean(zeta^2) n_h dl
//   M_z = -rho int_SC [mean((r x u)_z (u . n)) - 1/2 mean(|u|^2) (r x n)_z] dS - ...
// (docs/theory-bem.md, eq. (8.2)); for the freely floating body as well as the fixed one (the
// moving hull adds no momentum flux).
class MiddleFieldDrift {
 public:
  // Throws bhydro::Error when the control surface does not enclose the hull (radius or depth) or
  // reaches below the sea bed. In finite depth the default depth is clamped to the bed, where the
  // disc is dropped (it carries no horizontal momentum flux there).
  MiddleFieldDrift(const BemSolver& solver, const ControlSurfaceDef& def = {});
  double radius() const { return radius_; }
  double depth() const { return depth_; }
  // The velocities and potentials of r's problems (6 radiation modes, then the diffraction of
  // each heading) at the control surface's points: the costly step (about 2000 N kernel
  // evaluations), shared by any number of motion sets.
  struct Field {
    double omega = 0.0;
    std::vector<double> headings;
    FieldValues values;
  };
  Field field(const FrequencyResult& r) const;
  // (F_x, F_y, M_z) for each heading of r, xi[h] the motion amplitudes per unit wave amplitude
  // (zero for a fixed body).
  std::vector<Vec3> drift(const Field& field, const std::vector<CVec6>& xi) const;
  std::vector<Vec3> drift(const FrequencyResult& r, const std::vector<CVec6>& xi) const { return drift(field(r), xi); }

 private:
  const BemSolver* solver_;
  double radius_ = 0.0, depth_ = 0.0;
  std::vector<Vec3> points_;   // side, disc, then waterline points
  std::vector<Vec3> normals_;  // out of the fluid volume
  std::vector<double> weights_;
  std::size_t surface_count_ = 0;  // side and disc points; the rest are on the waterline circle
};

// Far-field mean yaw moment about the reference point per unit wave amplitude squared (Newman
// 1967, "The drift force and moment on ships in waves", J. Ship Res. 11; docs/theory-bem.md,
// eq. (6.4)), any depth, per heading of r:
//   M_z = -(rho K_f / 8 pi) int Im(H'(theta) conj(H(theta))) dtheta - (rho g / 2 w) Im H'(beta),
// H the Kochin function of the disturbance (BemSolver::kochin) and H' its angular derivative.
std::vector<double> farFieldYawDrift(const BemSolver& solver, const FrequencyResult& r, const std::vector<CVec6>& xi);

}  // namespace bhydro::bem
