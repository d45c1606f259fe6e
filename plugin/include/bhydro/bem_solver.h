// Frequency-domain panel solver (BEM): zero-speed linear potential flow about a floating body in
// infinite or finite depth, constant-strength source panels on the immersed hull, collocation at panel
// centroids (docs/theory-bem.md). Radiation (6 modes) and diffraction (per heading) problems,
// added mass A(w), damping B(w), A(0), A(inf), Froude-Krylov and diffraction excitation, RAOs.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bhydro/hydro_database.h"
#include "bhydro/mesh.h"
#include "bhydro/wetted_surface.h"

namespace bhydro::bem {

namespace detail {
struct RankineCache;  // rankine_cache.h
}

// The immersed hull as flat triangular panels (outward normals, into the water).
struct PanelMesh {
  std::vector<std::array<Vec3, 3>> vertices;
  std::vector<Vec3> centroid;
  std::vector<Vec3> normal;  // unit
  std::vector<double> area;
  std::vector<double> size;  // longest edge
  std::size_t count() const { return centroid.size(); }
  // The triangles of `mesh` (unused vertices ignored). Throws for degenerate triangles or any
  // vertex above z = 0 (more than 1e-9 of the mesh size).
  static PanelMesh fromTriangles(const TriangleMesh& mesh);
  // The same in water of finite depth (kInfiniteDepth: as above): panels lying on the bed
  // z = -depth (a bottom-mounted hull's base) are dropped, since no water wets them; a vertex
  // below the bed throws.
  static PanelMesh fromTriangles(const TriangleMesh& mesh, double depth);
};

// Reflection symmetries of the panel mesh about the vertical planes y = 0 and x = 0 of the mesh
// axes (a ship's centre plane and midship section). With them the N unknowns split into 2 or 4
// independent problems of N/2 or N/4 unknowns, one per parity class (docs/theory-bem.md, sec. 9).
struct PanelSymmetry {
  // Bit 1: y -> -y is a symmetry; bit 2: x -> -x is.
  unsigned planes = 0;
  // The panels of one half (y > 0) or quarter (x > 0, y > 0), and for each of them its images:
  // images[r][g] is the panel g(reduced[r]) for the reflections g = 0 (identity), 1 (y), 2 (x),
  // 3 (both), defined for the g whose planes are all symmetries.
  std::vector<std::size_t> reduced;
  std::vector<std::array<std::size_t, 4>> images;
  unsigned groupOrder() const { return planes == 3 ? 4u : planes ? 2u : 1u; }
};
// Finds which planes map every panel onto another one (centroid, area and mirrored normal equal
// within `tolerance` times the mesh size; a panel that is its own image, straddling the plane,
// rules that plane out).
PanelSymmetry detectSymmetry(const PanelMesh& panels, double tolerance = 1e-8);

// The linear solver of the panel method: dense LU (48 N^2 bytes, O(N^3) time), or fast:
// hierarchical matrices by adaptive cross approximation solved by GMRES (O(N log N) memory and
// time per iteration; docs/theory-bem.md, sec. 11); automatic: fast above kFastSolverPanels
// unknowns (after the symmetry reduction), dense below.
enum class BemLinearSolver { dense, fast, automatic };
constexpr std::size_t kFastSolverPanels = 4000;
// The fast solver's limit (its memory grows about as N log N: some 3 GB at 20000 panels).
constexpr std::size_t kMaxFastSolverPanels = 40000;

struct BemOptions {
  double density = kDefaultDensity;
  double gravity = kDefaultGravity;
  // m, or kInfiniteDepth. In finite depth: no A(0) (heave's diverges).
  double depth = kInfiniteDepth;
  std::vector<double> omega;              // rad/s, positive, strictly increasing
  std::vector<double> heading;            // rad, strictly increasing (may be empty)
  Vec3 reference_point = Vec3::Zero();    // CG, mesh coordinates
  bool compute_limits = true;             // A(0) and A(inf)
  // Rigid-body mass matrix about the reference point; when non-zero, RAOs are computed with the
  // hydrostatic stiffness (computeHydrostatics) plus the extra stiffness and damping.
  Mat6 mass = Mat6::Zero();
  Mat6 extra_stiffness = Mat6::Zero();
  Mat6 extra_damping = Mat6::Zero();
  bool progress = false;                  // progress bar on stderr
  // Irregular-frequency removal (solveHydroDatabase): null-field equations at points of the
  // interior waterplane (lidPoints), added to the body equations (docs/theory-bem.md, sec. 4).
  bool lid = false;
  // Mean drift: far field (Maruo; horizontal forces) into HydroDatabase::drift_far_field and near
  // field (pressure integration, 6 components; bem_near_field_drift.h) into drift_near_field.
  bool drift = true;
  // With drift, also the middle-field (control-surface) F_x, F_y, M_z into
  // HydroDatabase::drift_middle_field (bem_middle_field_drift.h, default control surface; any
  // depth). Costs about 2000 N Green function evaluations per frequency, 4 times that in finite depth.
  bool middle_field = false;
  // Use the planar symmetries of the immersed hull when present (detectSymmetry): the same
  // results (to round-off) in a half or a quarter of the assembly and an eighth or a sixteenth of
  // the factorisation time.
  bool use_symmetry = true;
  // false (default): the frequency-independent Rankine part of the influence matrices is kept
  // (16 N^2 bytes more) and reused at every frequency (the same matrices to the last bit), and the
  // null-field rows of the lid enter the single-precision factorisation as a rank-N_L update and
  // the double-precision refinement as a product (results within 1e-12 of the reference).
  // true: the earlier path, for checks: all recomputed at each frequency, the rank update formed
  // in double precision in the dense matrix, and solveHydroDatabase's frequencies one after the
  // other (docs/performance-bem.md).
  bool reference_path = false;
  BemLinearSolver solver = BemLinearSolver::automatic;
  // Fast solver: relative accuracy of each compressed block (adaptive cross approximation) and
  // the relative residual at which GMRES stops; 1e-5 and 1e-8 keep the coefficients within 1e-4
  // of the dense solver's (tests/bem_fast_solver_test.cpp).
  double fast_block_tolerance = 1e-5;
  double fast_gmres_tolerance = 1e-8;
  std::string source = "bhydro bem";
};

// One frequency: coefficients and the panel potentials (at centroids), for checks.
struct FrequencyResult {
  double omega = 0.0;
  double wavenumber = 0.0;  // propagating wavenumber k (k tanh kh = w^2/g; w^2/g in deep water)
  std::vector<double> headings;  // rad, of the diffraction problems
  Mat6 added_mass = Mat6::Zero();
  Mat6 damping = Mat6::Zero();
  std::vector<CVec6> froude_krylov;  // [heading]
  std::vector<CVec6> diffraction;    // [heading]
  Eigen::MatrixXcd radiation_potential;    // N x 6, per unit velocity of each mode
  Eigen::MatrixXcd diffraction_potential;  // N x headings, per unit wave amplitude
  double assembly_seconds = 0.0;           // wall time: influence matrices
  double solve_seconds = 0.0;              // wall time: LU factorisation and solves
  // Fast solver: the largest number of GMRES iterations over the right-hand sides (0: dense LU),
  // and the entries stored in the hierarchical matrices over N^2.
  int iterations = 0;
  double compression = 0.0;
};

class BemSolver {
 public:
  BemSolver(PanelMesh panels, const BemOptions& options);
  const PanelMesh& panels() const { return panels_; }
  const BemOptions& options() const { return options_; }
  // Generalised normals n_j (j = 0..5) at the centroids, rotations about the reference point.
  const Eigen::MatrixXd& generalisedNormals() const { return normals6_; }
  // The symmetry the solver uses (planes = 0 when BemOptions::use_symmetry is off or none exists).
  const PanelSymmetry& symmetry() const { return symmetry_; }
  // Whether the fast (hierarchical-matrix, GMRES) solver is used (BemOptions::solver).
  bool usesFastSolver() const { return fast_; }

  // Computes now the frequency-independent (Rankine) part of the influence matrices that the first
  // solveFrequency or solvePotentials would otherwise compute (on all threads; kept for every
  // later frequency). Optional; solveHydroDatabase calls it before solving frequencies in parallel.
  void prepareAssembly() const {
    if (!fast_) (void)rankineCache();
  }

  FrequencyResult solveFrequency(double omega, const std::vector<double>& headings) const;
  // The panel potentials (N x columns) for any normal velocities vn (N x columns) at frequency
  // omega, with the lid and the symmetry: what solveFrequency does for its 6 modes and headings,
  // for the modes of several bodies in one panel mesh (bem_multibody.h). Wall times optional.
  Eigen::MatrixXcd solvePotentials(double omega, const Eigen::MatrixXcd& vn, double* assembly_seconds = nullptr,
                                   double* solve_seconds = nullptr, int* iterations = nullptr,
                                   double* compression = nullptr) const;
  // The same at w -> 0 (image_sign +1, infinite depth only) and w -> inf (-1), real.
  Eigen::MatrixXd solveLimitPotentials(double image_sign, const Eigen::MatrixXd& vn) const;
  // Points on the interior free surface (z = 0 inside the waterline) for irregular-frequency
  // removal; empty (the default) solves the plain square system.
  void setLidPoints(std::vector<Vec3> points) { lid_points_ = std::move(points); }
  const std::vector<Vec3>& lidPoints() const { return lid_points_; }
  // Added mass at w -> 0 (G = 1/r + 1/r1) and w -> inf (G = 1/r - 1/r1), solved directly. In
  // finite depth A(inf) uses the layer's Green function (phi = 0 on z = 0, phi_z = 0 on the bed:
  // 1/r - 1/r1 + 1/r2 + infiniteFrequencyRemainder) and addedMassZero() throws.
  Mat6 addedMassZero() const { return limitAddedMass(+1.0); }
  Mat6 addedMassInfinite() const { return limitAddedMass(-1.0); }

  // Incident-wave potential phi_I = -(i g / w) e^{Kz} e^{i K (x cos b + y sin b)} and its normal
  // derivative at the panel centroids (per unit amplitude); in finite depth
  // phi_I = -(i g / w) cosh k(z+h) / cosh kh e^{i k (x cos b + y sin b)}, k tanh kh = K.
  Eigen::VectorXcd incidentPotential(double omega, double heading) const;
  Eigen::VectorXcd incidentNormalVelocity(double omega, double heading) const;
  // Haskind relation: excitation from the radiation potentials,
  //   X_j = -i w rho int (phi_I n_j - phi_j dphi_I/dn) dS (Newman 1977, eq. 6.166).
  CVec6 haskindExcitation(const FrequencyResult& r, double heading) const;

  // Kochin function of the disturbance (diffraction for heading index h plus the radiation due to
  // the motion amplitudes xi, m or rad per unit wave amplitude; xi = 0 for a fixed body) at the
  // directions theta (rad), any depth:
  //   H(theta) = int_S (dphi_d/dn - phi_d d/dn) Z(z) e^{-ik(x cos theta + y sin theta)} dS,
  // Z = e^{Kz}, k = K in deep water, Z = cosh k(z+h) / cosh kh in depth h, so that far away
  //   phi_d ~ -i K_f sqrt(1 / (2 pi k R)) e^{i(kR - pi/4)} Z(z) H(theta),
  // K_f = 2 k cosh^2 kh / (sinh 2kh + 2kh) (= K in deep water; docs/theory-bem.md, secs. 6, 10.6).
  std::vector<Complex> kochin(const FrequencyResult& r, std::size_t h, const CVec6& xi,
                              const std::vector<double>& theta) const;
  // Mean horizontal drift force per unit wave amplitude squared by the far-field momentum
  // balance (Maruo 1960; Newman 1967; Mei 1989, sec. 7.9, in finite depth), heading index h:
  //   F_x = -(rho k K_f / 8 pi) int |H|^2 cos theta dtheta - (rho g k / 2 w) cos b Re H(b)
  // and likewise F_y with sines; deep water: -(rho K^2 / 8 pi) ... - (rho w / 2) ...
  // (docs/theory-bem.md, sec. 6). Returns (F_x, F_y).
  Eigen::Vector2d farFieldDrift(const FrequencyResult& r, std::size_t h, double heading, const CVec6& xi) const;
  // All headings of r at once (xi[h] per heading): the far-field factors are computed once.
  std::vector<Eigen::Vector2d> farFieldDrift(const FrequencyResult& r, const std::vector<CVec6>& xi) const;
  // The same for a disturbance given on the panels: phi_d and dphi_d/dn at the centroids, N x r's
  // headings (the diffraction and every body's radiation of several bodies in one panel mesh,
  // bem_multibody.h). Only r's omega, wavenumber and headings are used.
  std::vector<Eigen::Vector2d> farFieldDrift(const FrequencyResult& r, const Eigen::MatrixXcd& phi,
                                             const Eigen::MatrixXcd& vn) const;

 private:
  Mat6 limitAddedMass(double image_sign) const;
  // The frequency-independent Rankine part of the influence matrices (1/r + 1/r1, and 1/r2 in
  // finite depth), built on first use, thread-safely, and shared by every frequency (and by
  // copies of the solver, whose panels are the same).
  const detail::RankineCache& rankineCache() const;
  // Panel potentials for the normal velocities vn (N x columns) by the parity classes of
  // symmetry_; `wave` selects G with the wave part at K, else 1/r + image_sign / r1.
  Eigen::MatrixXcd solveBySymmetry(double K, double image_sign, bool wave, const Eigen::MatrixXcd& vn) const;
  FrequencyResult coefficients(double omega, const std::vector<double>& headings, Eigen::MatrixXcd phi) const;
  PanelMesh panels_;
  BemOptions options_;
  Eigen::MatrixXd normals6_;  // N x 6
  PanelSymmetry symmetry_;
  std::vector<Vec3> lid_points_;
  std::shared_ptr<detail::RankineCache> rankine_cache_;
  bool fast_ = false;
};

// Grid points (spacing `spacing`) strictly inside the waterline loops, at least spacing / 2 from
// them, on z = 0.
std::vector<Vec3> lidPoints(const std::vector<WaterlineSegment>& waterline, double spacing);

// The whole pipeline on a closed hull with calm water at z = 0: immersedMesh(), hydrostatics,
// radiation and diffraction over the frequency list, limits and RAOs into a HydroDatabase.
// Throws bhydro::Error on bad input (empty or unsorted frequency list, no immersed panel, ...).
HydroDatabase solveHydroDatabase(const TriangleMesh& hull, const BemOptions& options);

// Validation of the options alone (frequencies, headings, depth), naming the offending value.
void validateBemOptions(const BemOptions& options);
// Refuses, before any allocation, a solve of more than limits::kMaxBemPanels panels, naming the
// panel count and the memory its dense matrices would need.
void checkPanelBudget(std::size_t panels);

}  // namespace bhydro::bem
