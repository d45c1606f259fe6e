// Several bodies in one panel solve: the panels of every body's immersed hull form one boundary,
// so each radiation and diffraction potential is that of the whole system (each body scatters
// and radiates onto the others). Mode 6b + j (j = surge .. yaw) moves body b alone with unit
// velocity: its normal velocity is n_j on b's panels and 0 on the others' (docs/theory-bem.md,
// "Several bodies"). Added mass and damping are 6B x 6B with the interaction blocks A_ab.
#pragma once

#include <string>
#include <vector>

#include "bhydro/bem_solver.h"

namespace bhydro::bem {

struct MultiBodyHull {
  std::string name;
  TriangleMesh hull;                    // closed, world coordinates: the body in place, calm water z = 0
  Vec3 reference_point = Vec3::Zero();  // m, world: the body's CG; its modes rotate about it
  Mat6 mass = Mat6::Zero();             // rigid-body mass matrix about the reference point (RAOs when non-zero)
};

struct MultiBodyBemResult {
  std::vector<std::string> names;
  std::vector<Vec3> reference_points;   // m, world
  double density = kDefaultDensity, gravity = kDefaultGravity, depth = kInfiniteDepth;
  std::vector<double> omega, heading;   // rad/s, rad
  std::vector<Eigen::MatrixXd> added_mass, damping;  // [w] 6B x 6B, kg (m) and N s/m (...)
  bool has_added_mass_inf = false, has_added_mass_zero = false;
  Eigen::MatrixXd added_mass_inf, added_mass_zero;   // 6B x 6B
  // Per unit wave amplitude, time factor exp(-i w t), [h][w] 6B.
  std::vector<std::vector<Eigen::VectorXcd>> froude_krylov, diffraction, excitation;
  // The excitation by the Haskind relation from the radiation potentials of the joint solve
  // (Newman 1977, eq. 6.166, over all bodies' panels), [h][w] 6B: a check of the diffraction.
  std::vector<std::vector<Eigen::VectorXcd>> haskind;
  Eigen::MatrixXd hydrostatic_stiffness;  // 6B x 6B, block diagonal, each about its reference point
  Eigen::MatrixXd mass;                   // 6B x 6B, block diagonal
  std::vector<double> volume;             // m^3, per body
  std::vector<Vec3> center_of_buoyancy;   // m, world, per body
  std::vector<std::vector<Eigen::VectorXcd>> rao;  // [h][w] 6B, when every body has a mass
  // Mean drift (BemOptions::drift), per unit wave amplitude squared, the bodies freely floating
  // when every body has a mass (their coupled RAOs), fixed otherwise, [h][w]:
  // drift_near_field: 6B, each body's near-field (pressure integration) force and moment about its
  // reference point, on its own hull, in the total first-order field of the joint solve
  // (incident + diffraction + every body's radiation; bem_near_field_drift.h);
  // drift_far_field_group: (F_x, F_y) on the whole group by the far-field momentum balance
  // (Maruo), which cannot be split between the bodies: it equals the sum of the bodies' near-field
  // F_x, F_y.
  std::vector<std::vector<Eigen::VectorXd>> drift_near_field;
  std::vector<std::vector<Eigen::Vector2d>> drift_far_field_group;
  std::size_t bodyCount() const { return names.size(); }
  // Body b's own 6 x 6 block, or the interaction block (a, b).
  Mat6 block(const Eigen::MatrixXd& m, std::size_t a, std::size_t b) const {
    return m.block<6, 6>(Eigen::Index(6 * a), Eigen::Index(6 * b));
  }
};

// Solves all bodies together (BemOptions: frequencies, headings, depth, density, lid per body,
// symmetry when the whole panel set has it, drift; reference_point, mass and the extra matrices
// are ignored: each body brings its own). Throws bhydro::Error naming the body for a bad hull.
MultiBodyBemResult solveMultiBody(const std::vector<MultiBodyHull>& bodies, const BemOptions& options);

// The coupled 6B equations of motion at frequency index w and heading index h, with extra
// stiffness and damping (6B x 6B; a power take-off between bodies):
//   [-w^2 (M + A) - i w (B + B_extra) + C + C_extra] xi = X.
Eigen::VectorXcd solveCoupledMotion(const MultiBodyBemResult& r, std::size_t w, std::size_t h,
                                    const Eigen::MatrixXd& extra_stiffness, const Eigen::MatrixXd& extra_damping);

// Body b's part of a multi-body solution as a one-body database, in the coordinates of its mesh
// whose origin is at `mesh_origin` (world, axes parallel to the world's): its own 6 x 6 blocks
// (the interaction blocks are left out: HydroWorld::setCoupledAddedMass and
// addCoupledRadiation() take them), its excitation from the joint solve with the phase referred
// to the mesh origin, X' = X exp(-i k (x_o cos b + y_o sin b)) (its RAOs likewise), its
// hydrostatics and its near-field drift.
HydroDatabase bodyDatabase(const MultiBodyBemResult& r, std::size_t b, const Vec3& mesh_origin);
// The 6 x 6 block (a, b) of each frequency's damping (for the kernels K_ab across bodies).
std::vector<Mat6> dampingBlocks(const MultiBodyBemResult& r, std::size_t a, std::size_t b);

// The joint solution as a multi-body database (what `bhydro bem` writes for several bodies:
// every format that holds several bodies), and back. Reference points and phases are the
// solution's (world). fromDatabase places a file's coordinates in the world with their origin
// at `file_origin` (m, world, axes parallel): reference points shifted by it and the phases
// re-referred from the file's origin to the world's, X = X_file exp(i k (x_o cos b + y_o sin b)).
// A file without A(inf) gets each block's Ogilvie estimate from its table (estimateAddedMassInf).
MultiBodyDatabase toDatabase(const MultiBodyBemResult& r, const std::string& source);
MultiBodyBemResult fromDatabase(const MultiBodyDatabase& db, const Vec3& file_origin = Vec3::Zero());

// A linear PTO between DOF `dof` of bodies a and b (the relative motion xi_a - xi_b), as the
// 6B x 6B matrix it adds: value on (a, a) and (b, b), -value on (a, b) and (b, a).
Eigen::MatrixXd relativeDofMatrix(std::size_t bodies, std::size_t a, std::size_t b, int dof, double value);

}  // namespace bhydro::bem
