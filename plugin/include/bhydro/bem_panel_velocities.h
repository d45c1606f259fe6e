// Fluid velocity and pressure on the panels of the frequency-domain solver (docs/theory-bem.md,
// sec. 8): what the near-field drift (bem_near_field_drift.h) and the time-domain quadratic
// pressure (docs/theory.md, "Quadratic velocity") need beyond the panel potentials.
//
// The constant-panel solution gives phi at the centroids and, from the body boundary condition,
// the normal velocity V exactly. The tangential velocity is rebuilt from the centroid values of
// the panel and its neighbours by a weighted least-squares fit in the panel's tangent plane
// (PanelGradient below).
#pragma once

#include <vector>

#include "bhydro/bem_edge_velocity.h"
#include "bhydro/bem_solver.h"
#include "bhydro/quadratic_velocity_model.h"

namespace bhydro::bem {

// A linear operator from panel values (phi, V = dphi/dn) to the gradient of phi at each centroid:
//   grad phi_i = V_i n_i + sum_j c_ij (phi_j - phi_i - V_i (x_j - x_i) . n_i).
// The c_ij come from a least-squares fit of
//   phi_j - phi_i - V_i d_j . n_i = g . d_j + (1/2) d_j^T H d_j,  d_j = P_i (x_j - x_i),
// with P_i the projection on panel i's tangent plane and weights 1 / |d_j|^2, over the panels
// that share a vertex with panel i and whose normal is within `max_normal_angle` of n_i (so that
// the stencil does not reach across a sharp edge such as a cylinder's bilge, where the velocity
// is singular). Subtracting V_i d_j . n_i makes the fit exact for any linear potential, whatever
// the curvature of the hull (the out-of-plane offset of the neighbours is carried by the known
// normal derivative); the quadratic terms make it second-order accurate on irregular stencils.
// Panels with too few neighbours for the quadratic fit use the linear one (g only).
class PanelGradient {
 public:
  explicit PanelGradient(const PanelMesh& panels, double max_normal_angle = 50.0 * kPi / 180.0);

  // N x 3 gradient for each column of phi (N x m) and normal velocity vn (N x m): result[k] is the
  // velocity field of column k.
  std::vector<Eigen::MatrixXcd> velocity(const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& vn) const;
  Eigen::MatrixXcd velocity(const Eigen::VectorXcd& phi, const Eigen::VectorXcd& vn) const;
  // How many panels fell back to the linear fit (for diagnostics and tests).
  std::size_t linearFitCount() const { return linear_fits_; }
  // The panels next to sharp convex edges, their singular velocity fit and quadrature points
  // (bem_edge_velocity.h), on the same welded stencils.
  const EdgeVelocity& edge() const { return edge_; }

 private:
  struct Term {
    std::size_t panel;
    Vec3 c;      // coefficient of phi_j, a tangent vector of panel i
    double dn;   // (x_j - x_i) . n_i
  };
  const PanelMesh* panels_;
  std::vector<std::vector<Term>> stencil_;
  std::size_t linear_fits_ = 0;
  EdgeVelocity edge_;
};

// The velocities of one frequency's problems on the panels (complex amplitudes, time factor
// exp(-i w t), N x 3 each, world = body axes at rest):
//   radiation[j]   per unit velocity of mode j (j = 0..5, rotations about the reference point),
//   diffraction[h] per unit wave amplitude, heading index h (disturbance only),
//   incident[h]    the incident wave's analytic velocity grad phi_I at the centroids.
// The edge_ members are the same at the quadrature points of the panels next to sharp edges
// (PanelGradient::edge().points(), E x 3 each; empty without sharp edges): the second-order
// integrals over those panels use them instead of the centroid values (near_field_drift.cpp).
struct PanelVelocities {
  double omega = 0.0;
  std::vector<Eigen::MatrixXcd> radiation;
  std::vector<Eigen::MatrixXcd> diffraction;
  std::vector<Eigen::MatrixXcd> incident;
  std::vector<Eigen::MatrixXcd> edge_radiation;
  std::vector<Eigen::MatrixXcd> edge_diffraction;
  std::vector<Eigen::MatrixXcd> edge_incident;
};

// grad phi_I of the unit-amplitude incident wave at the centroids (deep water):
// phi_I (i K cos b, i K sin b, K).
Eigen::MatrixXcd incidentVelocity(const BemSolver& solver, double omega, double heading);
// The same at any points (deep or finite depth as the solver's options), P x 3.
Eigen::MatrixXcd incidentVelocityAt(const BemSolver& solver, double omega, double heading, const std::vector<Vec3>& points);

// All velocities of r (radiation, diffraction and incident for each of r's headings).
PanelVelocities panelVelocities(const BemSolver& solver, const PanelGradient& gradient, const FrequencyResult& r);

// Linear dynamic pressure on the panels, p = -rho dPhi/dt = i w rho phi (N x 6 for radiation per
// unit velocity, N x headings for diffraction per unit amplitude, N x headings for the incident
// wave), Pa per (m/s) or per m.
struct PanelPressures {
  Eigen::MatrixXcd radiation;
  Eigen::MatrixXcd diffraction;
  Eigen::MatrixXcd incident;
};
PanelPressures panelPressures(const BemSolver& solver, const FrequencyResult& r);

// solveHydroDatabase that also keeps the panel velocities of every frequency (body axes about
// the reference point) for the time domain's quadratic pressure (quadratic_velocity_model.h).
HydroDatabase solveHydroDatabase(const TriangleMesh& hull, const BemOptions& options, PanelVelocityTable* velocities);

}  // namespace bhydro::bem
