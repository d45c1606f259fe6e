// Constant-strength panel method in the potential (Green's second identity, source-dipole)
// formulation for the zero-speed radiation and diffraction problems (Newman & Sclavounos 1988;
// WAMIT User Manual v7, sec. 12.2 (low order); docs/theory-bem.md, sec. 3).
//
// For x on the wetted surface S (normal n out of the body, into the fluid) and G satisfying the
// free-surface and radiation conditions,
//   2 pi phi(x) - int_S phi(xi) dG(x, xi)/dn_xi dS = - int_S (dphi/dn)(xi) G(x, xi) dS.
// With phi constant on each flat panel and collocation at the centroids,
//   sum_j (2 pi delta_ij - C_ij) phi_j = - sum_j S_ij V_j,
//   C_ij = int_{S_j} dG(x_i, xi)/dn_xi dS,  S_ij = int_{S_j} G(x_i, xi) dS.
// The Rankine part of C is the solid angle that panel j (and its mirror image in z = 0) subtends
// at x_i: the discrete sum over the closed polyhedron (hull + image) is exactly -2 pi, so the
// flat-panel discretisation is consistent with the identity (Gauss's theorem), which the source
// formulation's adjoint kernel is not (its row sums carry an O(h) curvature error).
#include "bhydro/bem_solver.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include "bhydro/bem_green_function.h"
#include "bhydro/bem_green_function_finite_depth.h"
#include "bhydro/bem_middle_field_drift.h"
#include "bhydro/bem_near_field_drift.h"
#include "bhydro/error.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/limits.h"
#include "bhydro/waves.h"
#include "bhydro/wetted_surface.h"
#include "database_hooks.h"
#include "dense_lu.h"
#include "fast_solver.h"
#include "frequency_parallel.h"
#include "rankine_cache.h"
#include "triangle_rules.h"

namespace bhydro::bem {
namespace {

constexpr double kNearRankine = 4.0;   // exact Rankine integrals within this many panel sizes
constexpr double kMidRankine = 10.0;   // 3-point rule within this many, centroid beyond
constexpr double kNearWave = 4.0;      // 6-point rule for the wave part within this many

using detail::kDunavant6;
using detail::kTri3;
using detail::TriPoint;

inline Vec3 reflect(const Vec3& p) { return Vec3(p.x(), p.y(), -p.z()); }
// Mirror image in the sea bed z = -h.
inline Vec3 reflectInBed(const Vec3& p, double depth) { return Vec3(p.x(), p.y(), -2.0 * depth - p.z()); }

// The free-surface part of the Green function at one frequency: in infinite depth the wave
// part of G = 1/r + 1/r1 + Gw; in finite depth W of G = 1/r + 1/r1 + 1/r2 + W (the bed image
// 1/r2 being integrated exactly with the other Rankine terms).
struct WaveKernel {
  double K = 0.0;
  const FiniteDepthGreenFunction* finite = nullptr;
  FiniteDepthWaveGreen operator()(const Vec3& x, const Vec3& xi) const {
    if (finite) return finite->waveGreen(x, xi);
    const WaveGreen w = waveGreen(x, xi, K);
    return {w.g, w.grad, w.grad[2]};  // Gw depends on z + zeta only: dGw/dzeta = dGw/dz
  }
};

// int_{S_j} 1/|x - xi| dS and its gradient in x, by distance class.
void rankine(const PanelMesh& m, std::size_t j, const Vec3& x, bool self, double& pot, Vec3& grad) {
  const Vec3& c = m.centroid[j];
  const double d = (x - c).norm();
  const double s = m.size[j];
  if (self || d < kNearRankine * s) {
    const RankineIntegral r = rankineTriangle(x, m.vertices[j][0], m.vertices[j][1], m.vertices[j][2], self);
    pot = r.potential;
    grad = r.gradient;
    return;
  }
  pot = 0.0;
  grad.setZero();
  if (d < kMidRankine * s) {
    const auto& v = m.vertices[j];
    for (const TriPoint& q : kTri3) {
      const Vec3 xi = q.l0 * v[0] + q.l1 * v[1] + q.l2 * v[2];
      const Vec3 r = x - xi;
      const double rn = r.norm();
      const double w = q.w * m.area[j];
      pot += w / rn;
      grad -= w * r / (rn * rn * rn);
    }
    return;
  }
  const Vec3 r = x - c;
  pot = m.area[j] / d;
  grad = -m.area[j] * r / (d * d * d);
}

// Wave part of the influence of panel j at x: int Gw dS and int dGw/dn_xi dS.
void waveInfluence(const PanelMesh& m, const Vec3& x, std::size_t j, const WaveKernel& wave, Complex& g,
                   Complex& dgdn) {
  const Vec3& nj = m.normal[j];
  g = 0.0;
  dgdn = 0.0;
  const Vec3& c = m.centroid[j];
  const double r1 = (reflect(x) - c).norm();
  // The wave part depends on x - xi horizontally: grad_xi = (-dW/dx, -dW/dy, dW/dzeta).
  auto add = [&](const FiniteDepthWaveGreen& w, double a) {
    g += a * w.g;
    dgdn += a * (-nj.x() * w.grad[0] - nj.y() * w.grad[1] + nj.z() * w.dzeta);
  };
  if (r1 < kNearWave * m.size[j]) {
    const auto& v = m.vertices[j];
    for (const TriPoint& q : kDunavant6) {
      const Vec3 xi = q.l0 * v[0] + q.l1 * v[1] + q.l2 * v[2];
      add(wave(x, xi), q.w * m.area[j]);
    }
  } else {
    add(wave(x, c), m.area[j]);
  }
}

// Influence of panel j at centroid i: int G dS and int dG/dn_xi dS (n = n_j). mode: wave Green
// function `kernel`, or without wave part 1/r + image_sign/r1 (+1: w -> 0, -1: w -> inf). In
// finite depth (depth finite) the bed image 1/r2 is added, exactly integrated, in every mode, and
// for w -> inf (image_sign < 0) the layer's smooth remainder.
void influenceAt(const PanelMesh& m, const Vec3& x, bool self, std::size_t j, const WaveKernel& kernel,
                 double image_sign, bool wave, double depth, Complex& g, Complex& dgdn) {
  const Vec3& nj = m.normal[j];
  double p0, p1;
  Vec3 g0, g1;
  rankine(m, j, x, self, p0, g0);
  // 1/r1 = 1/|x' - xi| with x' the mirror image of x in z = 0.
  rankine(m, j, reflect(x), false, p1, g1);
  const double sgn = wave ? 1.0 : image_sign;
  g = Complex(p0 + sgn * p1, 0.0);
  // grad_xi (1/|y - xi|) = -grad_y (1/|y - xi|), with y = x and y = x'.
  dgdn = Complex(-nj.dot(g0) - sgn * nj.dot(g1), 0.0);
  if (std::isfinite(depth)) {
    // 1/r2 = 1/|x'' - xi| with x'' the mirror image of x in the bed (sign +1: phi_z = 0 there).
    double p2;
    Vec3 g2;
    rankine(m, j, reflectInBed(x, depth), false, p2, g2);
    g += p2;
    dgdn -= nj.dot(g2);
  }
  if (!wave && image_sign < 0.0 && std::isfinite(depth)) {
    // w -> inf in finite depth: the layer's Green function (phi = 0 on z = 0, phi_z = 0 on
    // z = -h) beyond its three exactly integrated images 1/r - 1/r1 + 1/r2; smooth on the scale
    // of the depth, so the centroid rule suffices. grad_xi = (-gx, -gy, d/dzeta).
    Vec3 grad;
    double dzeta;
    const double rem = infiniteFrequencyRemainder(x, m.centroid[j], depth, grad, dzeta);
    g += m.area[j] * rem;
    dgdn += m.area[j] * (-nj.x() * grad.x() - nj.y() * grad.y() + nj.z() * dzeta);
  }
  if (!wave) return;
  Complex gw, dgw;
  waveInfluence(m, x, j, kernel, gw, dgw);
  g += gw;
  dgdn += dgw;
}

void influence(const PanelMesh& m, std::size_t i, std::size_t j, const WaveKernel& kernel, double image_sign,
               bool wave, double depth, Complex& g, Complex& dgdn) {
  influenceAt(m, m.centroid[i], i == j, j, kernel, image_sign, wave, depth, g, dgdn);
}

// Solves M X = B by an LU factorisation in single precision refined in double precision
// (Wilkinson's iterative refinement; Higham 2002, "Accuracy and Stability of Numerical
// Algorithms", ch. 12): the O(N^3) factorisation runs at twice the double-precision speed and
// each refinement step costs O(N^2) per right-hand side. Converges when cond(M) << 1e7, as for
// this second-kind equation; falls back to a double-precision LU otherwise.
Eigen::MatrixXcd solveRefined(const Eigen::MatrixXcd& M, const Eigen::MatrixXcd& B) {
  const detail::FloatLU lu(M.data(), int(M.rows()));
  auto solve = [&](Eigen::MatrixXcd R) {
    lu.solveInPlace(R.data(), int(R.cols()));
    return R;
  };
  Eigen::MatrixXcd X = solve(B);
  const double bnorm = B.norm();
  for (int it = 0; it < 8; ++it) {
    const Eigen::MatrixXcd R = B - M * X;
    if (R.norm() <= 1e-13 * bnorm) return X;
    const Eigen::MatrixXcd dX = solve(R);
    X += dX;
    if (dX.norm() <= 1e-14 * X.norm()) return X;
  }
  if ((B - M * X).norm() <= 1e-10 * bnorm) return X;
  return Eigen::PartialPivLU<Eigen::MatrixXcd>(M).solve(B);
}

// The same for M' = M + alpha U V (U: N x N_L, V: N_L x N; the lid's null-field rows, sec. 4 of
// docs/theory-bem.md) without forming M' in double precision: the rank update is formed in single
// precision inside the factorisation, and the refinement's residual B - M X - alpha U (V X) costs
// O(N^2 + N N_L) per right-hand side instead of the O(N^2 N_L) of the dense update.
Eigen::MatrixXcd solveRefinedLowRank(const Eigen::MatrixXcd& M, const Eigen::MatrixXcd& U, const Eigen::MatrixXcd& V,
                                     double alpha, const Eigen::MatrixXcd& B) {
  const int n = int(M.rows()), rank = int(U.cols()), cols = int(B.cols());
  const detail::FloatLU lu(M.data(), n, U.data(), V.data(), rank, alpha);
  auto solve = [&](Eigen::MatrixXcd R) {
    lu.solveInPlace(R.data(), int(R.cols()));
    return R;
  };
  Eigen::MatrixXcd R(n, cols);
  auto residual = [&](const Eigen::MatrixXcd& X) {
    detail::residual(M.data(), n, U.data(), V.data(), rank, alpha, X.data(), B.data(), cols, R.data());
    return R.norm();
  };
  Eigen::MatrixXcd X = solve(B);
  const double bnorm = B.norm();
  for (int it = 0; it < 8; ++it) {
    if (residual(X) <= 1e-13 * bnorm) return X;
    const Eigen::MatrixXcd dX = solve(R);
    X += dX;
    if (dX.norm() <= 1e-14 * X.norm()) return X;
  }
  if (residual(X) <= 1e-10 * bnorm) return X;
  Eigen::MatrixXcd full = M;
  full.noalias() += alpha * (U * V);
  return Eigen::PartialPivLU<Eigen::MatrixXcd>(full).solve(B);
}

// The fast solver's settings from the options, and its entries: S_ij and M_ij of
// solvePotentials (wave part) or solveLimitPotentials (image_sign, no wave part), one at a time.
detail::FastSolverSettings fastSettings(const BemOptions& o) {
  detail::FastSolverSettings settings;
  settings.aca_tolerance = o.fast_block_tolerance;
  settings.gmres_tolerance = o.fast_gmres_tolerance;
  return settings;
}

detail::InfluenceEntries fastEntries(const PanelMesh& m, const WaveKernel& kernel, double image_sign, bool wave,
                                     double depth) {
  return [&m, kernel, image_sign, wave, depth](std::size_t i, std::size_t j, Complex& sv, Complex& mv) {
    Complex g, dg;
    influence(m, i, j, kernel, image_sign, wave, depth, g, dg);
    sv = g;
    mv = (i == j ? Complex(2.0 * kPi, 0.0) : Complex(0.0, 0.0)) - dg;
  };
}

double headingOf(const FrequencyResult& r, std::size_t h) {
  if (h >= r.headings.size()) throw Error("bem: heading index " + std::to_string(h) + " out of range");
  return r.headings[h];
}

struct Progress {
  bool on;
  std::size_t total, done = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  void step(const std::string& what) {
    if (!on) return;
    ++done;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int width = 30;
    const int filled = int(width * double(done) / double(total));
    std::cerr << "\rbhydro bem [" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done
              << "/" << total << " " << what << ", " << int(t) << " s" << (done == total ? "\n" : "") << std::flush;
  }
};

}  // namespace

PanelMesh PanelMesh::fromTriangles(const TriangleMesh& mesh) {
  PanelMesh p;
  Vec3 lo, hi;
  mesh.boundingBox(lo, hi);
  const double scale = std::max(1.0, (hi - lo).norm());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const std::array<Vec3, 3> v = {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
    const Vec3 an = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]);
    const double a = an.norm();
    if (!(a > 1e-14 * scale * scale)) {
      std::ostringstream os;
      os << "mesh '" << mesh.name << "': panel " << t << " is degenerate (area " << a << ")";
      throw Error(os.str());
    }
    for (const Vec3& q : v)
      if (q.z() > 1e-9 * scale) {
        std::ostringstream os;
        os << "mesh '" << mesh.name << "': panel " << t << " has a vertex above the calm waterline (z = " << q.z()
           << "); the panel solver needs the immersed hull (immersedMesh)";
        throw Error(os.str());
      }
    p.vertices.push_back(v);
    p.centroid.push_back((v[0] + v[1] + v[2]) / 3.0);
    p.normal.push_back(an / a);
    p.area.push_back(a);
    p.size.push_back(std::max({(v[1] - v[0]).norm(), (v[2] - v[1]).norm(), (v[0] - v[2]).norm()}));
  }
  if (p.centroid.empty()) throw Error("mesh '" + mesh.name + "' has no immersed panels");
  return p;
}

PanelMesh PanelMesh::fromTriangles(const TriangleMesh& mesh, double depth) {
  PanelMesh all = fromTriangles(mesh);
  if (!std::isfinite(depth)) return all;
  if (!(depth > 0.0)) {
    std::ostringstream os;
    os << "mesh '" << mesh.name << "': water depth " << depth << " m must be positive";
    throw Error(os.str());
  }
  // Panels on the bed are not wetted (a bottom-mounted hull stands on it): dropped. A vertex
  // below the bed is an error.
  const double tol = 1e-9 * std::max(1.0, depth);
  PanelMesh p;
  for (std::size_t i = 0; i < all.count(); ++i) {
    bool on_bed = true;
    for (const Vec3& v : all.vertices[i]) {
      if (v.z() < -depth - tol) {
        std::ostringstream os;
        os << "mesh '" << mesh.name << "': panel " << i << " has a vertex below the sea bed (z = " << v.z()
           << " m, water depth " << depth << " m)";
        throw Error(os.str());
      }
      on_bed = on_bed && v.z() < -depth + tol;
    }
    if (on_bed) continue;
    p.vertices.push_back(all.vertices[i]);
    p.centroid.push_back(all.centroid[i]);
    p.normal.push_back(all.normal[i]);
    p.area.push_back(all.area[i]);
    p.size.push_back(all.size[i]);
  }
  if (p.centroid.empty()) throw Error("mesh '" + mesh.name + "' has no wetted panels above the sea bed");
  return p;
}

std::vector<Vec3> lidPoints(const std::vector<WaterlineSegment>& waterline, double spacing) {
  std::vector<Vec3> pts;
  if (waterline.empty() || !(spacing > 0.0)) return pts;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : waterline)
    for (const Vec3& p : {s.a, s.b}) {
      x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
    }
  const int nx = std::max(1, int(std::floor((x1 - x0) / spacing))), ny = std::max(1, int(std::floor((y1 - y0) / spacing)));
  const double hx = (x1 - x0) / nx, hy = (y1 - y0) / ny;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      // Staggered grid so that points avoid the symmetry lines of symmetric waterplanes less.
      const double x = x0 + (i + 0.5) * hx, y = y0 + (j + 0.5) * hy;
      if (x > x1 || y > y1) continue;
      // Inside by ray crossings (+x direction) over all waterline segments; distance to the
      // waterline at least half a spacing.
      int crossings = 0;
      double dmin = 1e300;
      for (const auto& s : waterline) {
        const double ya = s.a.y() - y, yb = s.b.y() - y;
        if ((ya > 0) != (yb > 0)) {
          const double t = ya / (ya - yb);
          if (s.a.x() + t * (s.b.x() - s.a.x()) > x) ++crossings;
        }
        const Eigen::Vector2d a(s.a.x(), s.a.y()), b(s.b.x(), s.b.y()), p(x, y);
        const Eigen::Vector2d e = b - a;
        const double u = e.squaredNorm() > 0 ? std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
        dmin = std::min(dmin, (a + u * e - p).norm());
      }
      if (crossings % 2 == 1 && dmin > 0.5 * spacing) pts.emplace_back(x, y, 0.0);
    }
  return pts;
}

void checkPanelBudget(std::size_t panels) {
  // Dense N x N complex influence matrices: refused before they are allocated (bhydro/limits.h).
  if (panels <= limits::kMaxBemPanels) return;
  const double gb = limits::kBemBytesPerPanelSquared * double(panels) * double(panels) / 1e9;
  const double gb_limit = limits::kBemBytesPerPanelSquared * double(limits::kMaxBemPanels) * double(limits::kMaxBemPanels) / 1e9;
  std::ostringstream os;
  os << std::setprecision(3) << "bem: " << panels << " immersed panels would need about " << gb
     << " GB for the dense influence matrices; the limit is " << limits::kMaxBemPanels << " panels (" << gb_limit
     << " GB): coarsen the mesh (docs/cli.md, \"Limits\")";
  throw Error(os.str());
}

void validateBemOptions(const BemOptions& o) {
  if (!(o.depth == kInfiniteDepth) && !(o.depth > 0.0 && std::isfinite(o.depth))) {
    std::ostringstream os;
    os << "bem: water depth " << o.depth << " m must be positive and finite, or infinite (inf)";
    throw Error(os.str());
  }
  if (o.omega.empty()) throw Error("bem: the frequency list is empty");
  if (o.omega.size() > limits::kMaxFrequencies)
    throw Error("bem: " + std::to_string(o.omega.size()) + " frequencies, more than the limit of " +
                std::to_string(limits::kMaxFrequencies));
  for (std::size_t i = 0; i < o.omega.size(); ++i) {
    if (!(o.omega[i] > 0.0) || !std::isfinite(o.omega[i])) {
      std::ostringstream os;
      os << "bem: frequency " << i << " is " << o.omega[i] << " rad/s; frequencies must be positive and finite";
      throw Error(os.str());
    }
    if (i > 0 && !(o.omega[i] > o.omega[i - 1])) {
      std::ostringstream os;
      os << "bem: frequencies must be strictly increasing (omega[" << i - 1 << "] = " << o.omega[i - 1]
         << ", omega[" << i << "] = " << o.omega[i] << ")";
      throw Error(os.str());
    }
  }
  for (std::size_t i = 0; i < o.heading.size(); ++i) {
    if (!std::isfinite(o.heading[i])) throw Error("bem: heading " + std::to_string(i) + " is not finite");
    if (i > 0 && !(o.heading[i] > o.heading[i - 1])) throw Error("bem: headings must be strictly increasing");
  }
  if (!(o.density > 0.0) || !(o.gravity > 0.0)) throw Error("bem: density and gravity must be positive");
}

BemSolver::BemSolver(PanelMesh panels, const BemOptions& options) : panels_(std::move(panels)), options_(options) {
  const std::size_t n = panels_.count();
  if (options_.use_symmetry) symmetry_ = detectSymmetry(panels_);
  // The fast solver above kFastSolverPanels unknowns per symmetry class (automatic); it solves
  // the full problem (the symmetry reduction is the dense path's).
  fast_ = options_.solver == BemLinearSolver::fast ||
          (options_.solver == BemLinearSolver::automatic && n / symmetry_.groupOrder() > kFastSolverPanels);
  if (fast_) {
    symmetry_ = PanelSymmetry{};
    if (n > kMaxFastSolverPanels) {
      std::ostringstream os;
      os << "bem: " << n << " immersed panels, more than the fast solver's limit of " << kMaxFastSolverPanels
         << ": coarsen the mesh (docs/cli.md, \"Limits\")";
      throw Error(os.str());
    }
    if (!(options_.fast_block_tolerance > 0.0 && options_.fast_block_tolerance < 1.0) ||
        !(options_.fast_gmres_tolerance > 0.0 && options_.fast_gmres_tolerance < 1.0)) {
      std::ostringstream os;
      os << "bem: fast solver tolerances must lie in (0, 1), got block " << options_.fast_block_tolerance
         << ", GMRES " << options_.fast_gmres_tolerance;
      throw Error(os.str());
    }
  } else {
    checkPanelBudget(n);
  }
  if (!(options_.depth == kInfiniteDepth) && !(options_.depth > 0.0 && std::isfinite(options_.depth))) {
    std::ostringstream os;
    os << "bem: water depth " << options_.depth << " m must be positive and finite, or infinite";
    throw Error(os.str());
  }
  if (std::isfinite(options_.depth)) {
    // The hull may touch the bed (a bottom-mounted structure) but not go through it.
    const double h = options_.depth;
    for (std::size_t i = 0; i < n; ++i)
      for (const Vec3& v : panels_.vertices[i])
        if (v.z() < -h - 1e-9 * std::max(1.0, h)) {
          std::ostringstream os;
          os << "bem: panel " << i << " has a vertex below the sea bed (z = " << v.z() << " m, water depth " << h
             << " m)";
          throw Error(os.str());
        }
  }
  normals6_.resize(n, 6);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& nn = panels_.normal[i];
    const Vec3 rn = (panels_.centroid[i] - options_.reference_point).cross(nn);
    normals6_.row(i) << nn.x(), nn.y(), nn.z(), rn.x(), rn.y(), rn.z();
  }
  rankine_cache_ = std::make_shared<detail::RankineCache>();
}

Eigen::VectorXcd BemSolver::incidentPotential(double omega, double heading) const {
  const double K = omega * omega / options_.gravity;
  const std::size_t n = panels_.count();
  Eigen::VectorXcd phi(n);
  const double cb = std::cos(heading), sb = std::sin(heading);
  if (std::isfinite(options_.depth)) {
    // phi_I = -(i g / w) cosh k(z+h) / cosh kh e^{i k (x cos b + y sin b)}, k tanh kh = K
    // (docs/conventions.md), the profile written without overflow for large kh.
    const double h = options_.depth, k = solveDispersion(omega, h, options_.gravity);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& c = panels_.centroid[i];
      const double f = std::exp(k * c.z()) * (1.0 + std::exp(-2.0 * k * (c.z() + h))) / (1.0 + std::exp(-2.0 * k * h));
      phi[i] = Complex(0.0, -options_.gravity / omega) * f * std::exp(Complex(0.0, k * (c.x() * cb + c.y() * sb)));
    }
    return phi;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& c = panels_.centroid[i];
    // phi_I = -(i g / w) e^{Kz} e^{i K (x cos b + y sin b)}: eta = (i w / g) phi_I at z = 0.
    phi[i] = Complex(0.0, -options_.gravity / omega) * std::exp(K * c.z()) *
             std::exp(Complex(0.0, K * (c.x() * cb + c.y() * sb)));
  }
  return phi;
}

Eigen::VectorXcd BemSolver::incidentNormalVelocity(double omega, double heading) const {
  const double K = omega * omega / options_.gravity;
  const Eigen::VectorXcd phi = incidentPotential(omega, heading);
  const double cb = std::cos(heading), sb = std::sin(heading);
  Eigen::VectorXcd v(phi.size());
  if (std::isfinite(options_.depth)) {
    // grad phi_I = phi_I (i k cos b, i k sin b, k tanh k(z+h)).
    const double h = options_.depth, k = solveDispersion(omega, h, options_.gravity);
    for (Eigen::Index i = 0; i < phi.size(); ++i) {
      const Vec3& nn = panels_.normal[i];
      const double kz = k * std::tanh(k * (panels_.centroid[i].z() + h));
      v[i] = phi[i] * Complex(kz * nn.z(), k * (cb * nn.x() + sb * nn.y()));
    }
    return v;
  }
  for (Eigen::Index i = 0; i < phi.size(); ++i) {
    const Vec3& nn = panels_.normal[i];
    // grad phi_I = phi_I (i K cos b, i K sin b, K)
    v[i] = phi[i] * Complex(K * nn.z(), K * (cb * nn.x() + sb * nn.y()));
  }
  return v;
}

CVec6 BemSolver::haskindExcitation(const FrequencyResult& r, double heading) const {
  const Eigen::VectorXcd phi = incidentPotential(r.omega, heading);
  const Eigen::VectorXcd dphi = incidentNormalVelocity(r.omega, heading);
  CVec6 x;
  const Complex f(0.0, -r.omega * options_.density);
  for (int j = 0; j < 6; ++j) {
    Complex s = 0.0;
    for (std::size_t i = 0; i < panels_.count(); ++i)
      s += (phi[i] * normals6_(i, j) - r.radiation_potential(i, j) * dphi[i]) * panels_.area[i];
    x[j] = f * s;
  }
  return x;
}

namespace {

// Vertical profile of the outgoing wave and its far-field constants in any depth
// (docs/theory-bem.md, secs. 6 and 10.6). Deep water: Z = e^{Kz}, k = K_f = K.
// Finite depth h: Z(z) = cosh k(z+h) / cosh kh with k tanh kh = K, written without overflow, and
// the propagating term of John's (1950) series for the Green function (Wehausen & Laitone 1960,
// eq. 13.18), rewritten with Z,
//   G ~ 2 pi i K_f Z(z) Z(zeta) H0^(1)(kR),  K_f = k^2 / (K + h (k^2 - K^2))
//                                              = 2 k cosh^2 kh / (sinh 2kh + 2kh)  (-> K as kh -> inf).
struct OutgoingWaveProfile {
  double k = 0.0;          // wavenumber
  double k_f = 0.0;        // K_f above
  double depth = kInfiniteDepth;
  // Z(z) and dZ/dz.
  std::pair<double, double> at(double z) const {
    if (!std::isfinite(depth)) {
      const double e = std::exp(k * z);
      return {e, k * e};
    }
    const double e = std::exp(k * z) / (1.0 + std::exp(-2.0 * k * depth)), b = std::exp(-2.0 * k * (z + depth));
    return {e * (1.0 + b), k * e * (1.0 - b)};
  }
};

OutgoingWaveProfile outgoingWaveProfile(double K, double k, double depth) {
  OutgoingWaveProfile p;
  p.k = k;
  p.depth = depth;
  if (!std::isfinite(depth)) {
    p.k_f = K;
  } else {
    // 2 k cosh^2 kh / (sinh 2kh + 2kh) = k (1 + e^{-2kh})^2 / (1 - e^{-4kh} + 4kh e^{-2kh}).
    const double e = std::exp(-2.0 * k * depth);
    p.k_f = k * (1.0 + e) * (1.0 + e) / (1.0 - e * e + 4.0 * k * depth * e);
  }
  return p;
}

}  // namespace

std::vector<Complex> BemSolver::kochin(const FrequencyResult& r, std::size_t h, const CVec6& xi,
                                      const std::vector<double>& theta) const {
  const std::size_t n = panels_.count();
  const double w = r.omega, k = r.wavenumber;
  const OutgoingWaveProfile profile = outgoingWaveProfile(w * w / options_.gravity, k, options_.depth);
  // Disturbance potential and its normal velocity: phi_d = phi_D + sum_j (-i w xi_j) phi_j.
  const CVec6 u = Complex(0.0, -w) * xi;
  const Eigen::VectorXcd phi = r.diffraction_potential.col(Eigen::Index(h)) + r.radiation_potential * u;
  const Eigen::VectorXcd vn = -incidentNormalVelocity(w, headingOf(r, h)) + normals6_.cast<Complex>() * u;
  std::vector<Complex> H(theta.size());
  for (std::size_t t = 0; t < theta.size(); ++t) {
    const double c = std::cos(theta[t]), sn = std::sin(theta[t]);
    Complex sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& x = panels_.centroid[i];
      const Vec3& nn = panels_.normal[i];
      const auto [Z, dZ] = profile.at(x.z());
      // E = Z(z) e^{-ik(x cos theta + y sin theta)}, grad E = (-ik cos theta Z, -ik sin theta Z, Z') e^{...}.
      const Complex ph = std::exp(Complex(0.0, -k * (x.x() * c + x.y() * sn)));
      const Complex E = Z * ph;
      const Complex dE = ph * Complex(dZ * nn.z(), -k * Z * (nn.x() * c + nn.y() * sn));
      sum += (vn[i] * E - phi[i] * dE) * panels_.area[i];
    }
    H[t] = sum;
  }
  return H;
}

Eigen::Vector2d BemSolver::farFieldDrift(const FrequencyResult& r, std::size_t h, double heading, const CVec6& xi) const {
  std::vector<CVec6> all(r.headings.size(), CVec6::Zero());
  if (h >= all.size() || std::abs(r.headings[h] - heading) > 1e-12) throw Error("bem: farFieldDrift: heading mismatch");
  all[h] = xi;
  return farFieldDrift(r, all)[h];
}

std::vector<Eigen::Vector2d> BemSolver::farFieldDrift(const FrequencyResult& r, const std::vector<CVec6>& xi) const {
  const std::size_t n = panels_.count(), nh = r.headings.size();
  if (xi.size() != nh) throw Error("bem: farFieldDrift: one motion vector per heading is needed");
  Eigen::MatrixXcd phi(n, nh), vn(n, nh);
  for (std::size_t h = 0; h < nh; ++h) {
    const CVec6 u = Complex(0.0, -r.omega) * xi[h];
    phi.col(h) = r.diffraction_potential.col(Eigen::Index(h)) + r.radiation_potential * u;
    vn.col(h) = -incidentNormalVelocity(r.omega, r.headings[h]) + normals6_.cast<Complex>() * u;
  }
  return farFieldDrift(r, phi, vn);
}

std::vector<Eigen::Vector2d> BemSolver::farFieldDrift(const FrequencyResult& r, const Eigen::MatrixXcd& phi,
                                                      const Eigen::MatrixXcd& vn) const {
  const std::size_t n = panels_.count(), nh = r.headings.size();
  if (std::size_t(phi.rows()) != n || std::size_t(vn.rows()) != n || std::size_t(phi.cols()) != nh ||
      std::size_t(vn.cols()) != nh)
    throw Error("bem: farFieldDrift: the disturbance must be N x headings");
  const double w = r.omega, k = r.wavenumber, rho = options_.density, g = options_.gravity;
  const OutgoingWaveProfile profile = outgoingWaveProfile(w * w / g, k, options_.depth);
  // Trapezoid rule on the periodic integrand (spectrally accurate), 360 directions, plus the
  // wave headings themselves for the cross term.
  const int m = 360;
  std::vector<double> theta(m);
  for (int t = 0; t < m; ++t) theta[t] = 2.0 * kPi * t / m;
  for (double b : r.headings) theta.push_back(b);
  const Eigen::Index nt = Eigen::Index(theta.size());
  // E(theta, i) dS_i and dE/dn dS_i at the centroids, once for all headings,
  // E = Z(z) e^{-ik(x cos theta + y sin theta)}.
  std::vector<std::pair<double, double>> Z(n);
  for (std::size_t i = 0; i < n; ++i) Z[i] = profile.at(panels_.centroid[i].z());
  Eigen::MatrixXcd E(nt, n), dE(nt, n);
#pragma omp parallel for schedule(static)
  for (long t = 0; t < long(nt); ++t) {
    const double c = std::cos(theta[t]), sn = std::sin(theta[t]);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& x = panels_.centroid[i];
      const Vec3& nn = panels_.normal[i];
      const Complex ph = std::exp(Complex(0.0, -k * (x.x() * c + x.y() * sn))) * panels_.area[i];
      E(t, i) = Z[i].first * ph;
      dE(t, i) = ph * Complex(Z[i].second * nn.z(), -k * Z[i].first * (nn.x() * c + nn.y() * sn));
    }
  }
  const Eigen::MatrixXcd H = E * vn - dE * phi;  // nt x nh
  std::vector<Eigen::Vector2d> out(nh);
  // docs/theory-bem.md, eq. (6.3), any depth:
  //   F_x = -(rho k K_f / 8 pi) int |H|^2 cos theta dtheta - (rho g k / 2 w) cos b Re H(b);
  // deep water (k = K_f = K): -(rho K^2 / 8 pi) ... - (rho w / 2) ... (Maruo 1960; Newman 1967).
  const double c0 = -rho * k * profile.k_f / (8.0 * kPi), c1 = -0.5 * rho * g * k / w;
  for (std::size_t h = 0; h < nh; ++h) {
    double ix = 0.0, iy = 0.0;
    for (int t = 0; t < m; ++t) {
      const double a = std::norm(H(t, Eigen::Index(h)));
      ix += a * std::cos(theta[t]);
      iy += a * std::sin(theta[t]);
    }
    ix *= 2.0 * kPi / m;
    iy *= 2.0 * kPi / m;
    const double b = r.headings[h];
    const double cross = c1 * H(m + Eigen::Index(h), Eigen::Index(h)).real();
    out[h] = Eigen::Vector2d(c0 * ix + cross * std::cos(b), c0 * iy + cross * std::sin(b));
  }
  return out;
}

FrequencyResult BemSolver::solveFrequency(double omega, const std::vector<double>& headings) const {
  const std::size_t n = panels_.count();
  // Normal velocities of the 6 radiation modes and, per heading, of the diffraction problem:
  // dphi_D/dn = -dphi_I/dn.
  const std::size_t nh = headings.size();
  Eigen::MatrixXcd vn(n, 6 + nh);
  vn.leftCols(6) = normals6_.cast<Complex>();
  for (std::size_t h = 0; h < nh; ++h) vn.col(6 + h) = -incidentNormalVelocity(omega, headings[h]);
  double assembly = 0.0, solve = 0.0, compression = 0.0;
  int iterations = 0;
  Eigen::MatrixXcd phi = solvePotentials(omega, vn, &assembly, &solve, &iterations, &compression);
  FrequencyResult r = coefficients(omega, headings, std::move(phi));
  r.assembly_seconds = assembly;
  r.solve_seconds = solve;
  r.iterations = iterations;
  r.compression = compression;
  return r;
}

Eigen::MatrixXcd BemSolver::solvePotentials(double omega, const Eigen::MatrixXcd& vn, double* assembly_seconds,
                                            double* solve_seconds, int* iterations, double* compression) const {
  const std::size_t n = panels_.count();
  if (std::size_t(vn.rows()) != n) throw Error("bem: solvePotentials needs one normal velocity row per panel");
  const double K = omega * omega / options_.gravity;
  const double depth = options_.depth;
  const auto t0 = std::chrono::steady_clock::now();
  if (symmetry_.planes != 0) {
    Eigen::MatrixXcd phi = solveBySymmetry(K, 1.0, true, vn);
    if (assembly_seconds) *assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return phi;
  }
  // Finite depth: the Green function's table for this frequency (docs/theory-bem.md, sec. 10).
  std::optional<FiniteDepthGreenFunction> finite;
  if (std::isfinite(depth)) finite.emplace(K, depth);
  const WaveKernel kernel{K, finite ? &*finite : nullptr};
  const std::size_t nl = lid_points_.size();
  Eigen::MatrixXcd SL, ML;
  if (nl > 0) {
    // Null-field equations at points of the interior free surface (inside the body, outside the
    // fluid), where Green's identity gives 0 instead of 2 pi phi (Ohmatsu 1975; the CHIEF method
    // of Schenck 1968): 0 - sum_j C_lj phi_j = - sum_j S_lj V_j.
    SL.resize(nl, n);
    ML.resize(nl, n);
#pragma omp parallel for schedule(dynamic, 4)
    for (long ll = 0; ll < long(nl); ++ll)
      for (std::size_t j = 0; j < n; ++j) {
        Complex g, dg;
        influenceAt(panels_, lid_points_[std::size_t(ll)], false, j, kernel, 1.0, true, depth, g, dg);
        SL(ll, j) = g;
        ML(ll, j) = -dg;
      }
  }
  if (fast_) {
    // Hierarchical matrices and GMRES (fast_solver.h): entries one by one, the lid's null-field
    // rows dense (N_L x N) as the rank update alpha L^H L of the operator.
    const double a = nl > 0 ? 2.0 * kPi * double(n) / std::max(ML.squaredNorm(), 1e-300) : 0.0;
    const Eigen::MatrixXcd LH = ML.adjoint(), c = nl > 0 ? Eigen::MatrixXcd(-(SL * vn)) : Eigen::MatrixXcd();
    detail::FastSolveReport report;
    Eigen::MatrixXcd phi = detail::fastSolve(panels_.centroid, panels_.size, fastEntries(panels_, kernel, 1.0, true, depth),
                                             vn, LH, ML, c, a, fastSettings(options_), &report);
    if (assembly_seconds) *assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (iterations) *iterations = *std::max_element(report.iterations.begin(), report.iterations.end());
    if (compression) *compression = report.compression;
    return phi;
  }
  // Pass 1: Rankine part 1/r + 1/r1 of every entry, frequency-independent: from the cache, or
  // (reference_path) recomputed (rows in parallel).
  Eigen::MatrixXcd S, M;
  if (!options_.reference_path) {
    const detail::RankineCache& rankine_part = rankineCache();
    S = rankine_part.S.cast<Complex>();
    M = rankine_part.M.cast<Complex>();
  } else {
    S.resize(Eigen::Index(n), Eigen::Index(n));
    M.resize(Eigen::Index(n), Eigen::Index(n));
#pragma omp parallel for schedule(dynamic, 8)
    for (long ii = 0; ii < long(n); ++ii) {
      const std::size_t i = std::size_t(ii);
      for (std::size_t j = 0; j < n; ++j) {
        Complex g, dg;
        influence(panels_, i, j, kernel, 1.0, false, depth, g, dg);
        S(ii, Eigen::Index(j)) = g;
        M(ii, Eigen::Index(j)) = -dg;
      }
      M(ii, ii) += 2.0 * kPi;
    }
  }
  // Pass 2: wave part. Between centroids it is symmetric in field and source point, Gw depending
  // on R and z + zeta only, so one evaluation serves (i, j) and (j, i) when both use the centroid
  // rule: grad_x Gw(x_j, x_i) = (-gx, -gy, gz) of grad_x Gw(x_i, x_j). Each unordered pair is
  // handled by the row of its smaller index, the only writer of both entries in this pass.
#pragma omp parallel for schedule(dynamic, 8)
  for (long ii = 0; ii < long(n); ++ii) {
    const std::size_t i = std::size_t(ii);
    const Vec3& ci = panels_.centroid[i];
    const Vec3& ni = panels_.normal[i];
    for (std::size_t j = i; j < n; ++j) {
      const Vec3& cj = panels_.centroid[j];
      const double r1 = (reflect(ci) - cj).norm();
      const bool far_ij = r1 >= kNearWave * panels_.size[j], far_ji = r1 >= kNearWave * panels_.size[i];
      if (j != i && far_ij && far_ji) {
        const FiniteDepthWaveGreen w = kernel(ci, cj);
        const Vec3& nj = panels_.normal[j];
        S(i, j) += panels_.area[j] * w.g;
        S(j, i) += panels_.area[i] * w.g;
        // M = -int dG/dn_xi: (i, j) with grad_xi = (-gx, -gy, gz) and n_j; (j, i) with the
        // mirrored gradient, whose source-point form is (gx, gy, gz), and n_i.
        M(i, j) -= panels_.area[j] * (-nj.x() * w.grad[0] - nj.y() * w.grad[1] + nj.z() * w.dzeta);
        M(j, i) -= panels_.area[i] * (ni.x() * w.grad[0] + ni.y() * w.grad[1] + ni.z() * w.grad[2]);
        continue;
      }
      Complex g, dg;
      waveInfluence(panels_, ci, j, kernel, g, dg);
      S(i, j) += g;
      M(i, j) -= dg;
      if (j != i) {
        waveInfluence(panels_, cj, i, kernel, g, dg);
        S(j, i) += g;
        M(j, i) -= dg;
      }
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  Eigen::MatrixXcd phi;
  if (nl == 0) {
    phi = solveRefined(M, -(S * vn));
  } else {
    // The null-field rows hold for the exact solution, so any combination of them may be added
    // to the body rows without changing it: M' = M + a L^H L, b' = b + a L^H c (a rank-N_L
    // update, cheap for N_L << N). At an irregular frequency the interior mode v (M v = 0) has
    // L v != 0, so M' stays regular. a = 2 pi N / |L|_F^2 makes the added block of the size of
    // the 2 pi diagonal of M.
    const Eigen::MatrixXcd c = -(SL * vn);
    const double a = 2.0 * kPi * double(n) / std::max(ML.squaredNorm(), 1e-300);
    const Eigen::MatrixXcd LH = ML.adjoint();
    if (options_.reference_path) {
      M.noalias() += a * (LH * ML);
      phi = solveRefined(M, -(S * vn) + a * (LH * c));
    } else {
      phi = solveRefinedLowRank(M, LH, ML, a, -(S * vn) + a * (LH * c));
    }
  }
  const auto t2 = std::chrono::steady_clock::now();
  if (assembly_seconds) *assembly_seconds = std::chrono::duration<double>(t1 - t0).count();
  if (solve_seconds) *solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  return phi;
}

FrequencyResult BemSolver::coefficients(double omega, const std::vector<double>& headings, Eigen::MatrixXcd phi) const {
  const std::size_t n = panels_.count(), nh = headings.size();
  FrequencyResult r;
  r.omega = omega;
  // The wavenumber of the incident and radiated waves: K = w^2 / g in deep water, k0 with
  // k0 tanh(k0 h) = K in finite depth.
  r.wavenumber = std::isfinite(options_.depth) ? solveDispersion(omega, options_.depth, options_.gravity)
                                               : omega * omega / options_.gravity;
  r.headings = headings;
  r.radiation_potential = phi.leftCols(6);
  r.diffraction_potential = phi.rightCols(Eigen::Index(nh));
  const double rho = options_.density;
  // A_ij + i B_ij / w = -rho int phi_j n_i dS (time factor exp(-i w t); Newman 1977, eq. 6.150).
  Eigen::MatrixXd na = normals6_;
  for (std::size_t i = 0; i < n; ++i) na.row(i) *= panels_.area[i];
  const Eigen::MatrixXcd F = -rho * (na.transpose().cast<Complex>() * r.radiation_potential);
  r.added_mass = F.real();
  r.damping = omega * F.imag();
  const Complex iwr(0.0, omega * rho);
  for (std::size_t h = 0; h < nh; ++h) {
    // X_j = -i w rho int (phi_I + phi_D) n_j dS (pressure p = i w rho phi).
    const Eigen::VectorXcd phiI = incidentPotential(omega, headings[h]);
    r.froude_krylov.push_back(-iwr * (na.transpose().cast<Complex>() * phiI));
    r.diffraction.push_back(-iwr * (na.transpose().cast<Complex>() * r.diffraction_potential.col(h)));
  }
  return r;
}

Mat6 BemSolver::limitAddedMass(double image_sign) const {
  const std::size_t n = panels_.count();
  Eigen::MatrixXd na = normals6_;
  for (std::size_t i = 0; i < n; ++i) na.row(i) *= panels_.area[i];
  return -options_.density * (na.transpose() * solveLimitPotentials(image_sign, normals6_));
}

Eigen::MatrixXd BemSolver::solveLimitPotentials(double image_sign, const Eigen::MatrixXd& vn) const {
  const std::size_t n = panels_.count();
  const double depth = options_.depth;
  if (std::isfinite(depth) && image_sign > 0.0)
    throw Error("bem: A(0) is not defined in finite depth (the heave added mass grows without bound as w -> 0)");
  if (symmetry_.planes != 0) return solveBySymmetry(0.0, image_sign, false, vn.cast<Complex>()).real();
  const WaveKernel none{};
  if (fast_) {
    const Eigen::MatrixXcd no_lid;
    return detail::fastSolve(panels_.centroid, panels_.size, fastEntries(panels_, none, image_sign, false, depth),
                             vn.cast<Complex>(), no_lid, no_lid, no_lid, 0.0, fastSettings(options_), nullptr)
        .real();
  }
  Eigen::MatrixXd S(n, n), M(n, n);
#pragma omp parallel for schedule(dynamic, 8)
  for (long ii = 0; ii < long(n); ++ii) {
    const std::size_t i = std::size_t(ii);
    for (std::size_t j = 0; j < n; ++j) {
      Complex g, dg;
      influence(panels_, i, j, none, image_sign, false, depth, g, dg);
      S(i, j) = g.real();
      M(i, j) = -dg.real();
    }
    M(i, i) += 2.0 * kPi;
  }
  return Eigen::PartialPivLU<Eigen::MatrixXd>(M).solve(-(S * vn));
}

// Reflection g (bit 1: y -> -y, bit 2: x -> -x) of a point.
inline Vec3 reflected(const Vec3& p, unsigned g) {
  return Vec3((g & 2u) ? -p.x() : p.x(), (g & 1u) ? -p.y() : p.y(), p.z());
}

// The reflections g (as in reflected()) whose planes are all symmetries of `planes`: the group,
// identity first.
inline std::vector<unsigned> symmetryGroup(unsigned planes) {
  std::vector<unsigned> group;
  for (unsigned g = 0; g < 4; ++g)
    if ((g & ~planes) == 0u) group.push_back(g);
  return group;
}

// Character of the parity class c for the reflection g: the potential of class c takes the sign
// chi_c(g) = (-1)^(number of planes in both c and g) at the image g(x) of x.
inline double character(unsigned c, unsigned g) {
  const unsigned common = c & g;
  return ((common & 1u) ^ ((common >> 1) & 1u)) ? -1.0 : 1.0;
}

const detail::RankineCache& BemSolver::rankineCache() const {
  detail::RankineCache& cache = *rankine_cache_;
  std::call_once(cache.built, [&] {
    const double depth = options_.depth;
    const WaveKernel none{};
    if (symmetry_.planes == 0) {
      const std::size_t n = panels_.count();
      cache.S.resize(Eigen::Index(n), Eigen::Index(n));
      cache.M.resize(Eigen::Index(n), Eigen::Index(n));
#pragma omp parallel for schedule(dynamic, 8)
      for (long ii = 0; ii < long(n); ++ii) {
        const std::size_t i = std::size_t(ii);
        for (std::size_t j = 0; j < n; ++j) {
          Complex g, dg;
          influence(panels_, i, j, none, 1.0, false, depth, g, dg);
          cache.S(ii, Eigen::Index(j)) = g.real();
          cache.M(ii, Eigen::Index(j)) = -dg.real();
        }
        cache.M(ii, ii) += 2.0 * kPi;
      }
      return;
    }
    const PanelSymmetry& sym = symmetry_;
    const std::size_t nr = sym.reduced.size();
    const std::vector<unsigned> group = symmetryGroup(sym.planes);
    cache.Sg.assign(group.size(), Eigen::MatrixXd(nr, nr));
    cache.Mg.assign(group.size(), Eigen::MatrixXd(nr, nr));
#pragma omp parallel for schedule(dynamic, 8)
    for (long rr = 0; rr < long(nr); ++rr) {
      const std::size_t r = std::size_t(rr);
      const Vec3& x = panels_.centroid[sym.reduced[r]];
      for (std::size_t k = 0; k < group.size(); ++k) {
        const Vec3 gx = reflected(x, group[k]);
        for (std::size_t s = 0; s < nr; ++s) {
          Complex g, dg;
          influenceAt(panels_, gx, group[k] == 0u && s == r, sym.reduced[s], none, 1.0, false, depth, g, dg);
          cache.Sg[k](rr, Eigen::Index(s)) = g.real();
          cache.Mg[k](rr, Eigen::Index(s)) = -dg.real();
        }
      }
    }
  });
  return cache;
}

// With G(g x, xi) = G(x, g xi) for every reflection g about a vertical plane (the free-surface
// Green function depends on the horizontal distance only), the influence of the image panel g(s)
// at x equals that of panel s at g(x) (normals mirrored with the panel). For a potential of
// parity class c, phi(g(s)) = chi_c(g) phi(s), so the equation at the reduced collocation point
// r becomes
//   sum_s [2 pi delta_rs - sum_g chi_c(g) C(g x_r, s)] phi_s = - sum_s [sum_g chi_c(g) S(g x_r, s)] V_s,
// one system of N / |G| unknowns per class (the group-theoretic reduction of boundary-integral
// equations; Bonnet 1999, "Boundary Integral Equation Methods for Solids and Fluids", sec. 3.5).
// Each normal velocity is split into its class components V_c(s) = (1/|G|) sum_g chi_c(g) V(g(s))
// and the full potential recombined as phi(g(s)) = sum_c chi_c(g) phi_c(s).
Eigen::MatrixXcd BemSolver::solveBySymmetry(double K, double image_sign, bool wave, const Eigen::MatrixXcd& vn) const {
  const PanelSymmetry& sym = symmetry_;
  const std::size_t nr = sym.reduced.size(), cols = std::size_t(vn.cols());
  const std::vector<unsigned> group = symmetryGroup(sym.planes);
  const double order = double(group.size());
  // The finite-depth Green function (invariant under horizontal reflections too: it depends on
  // R, z + zeta and z - zeta) with its per-frequency table.
  const double depth = options_.depth;
  std::optional<FiniteDepthGreenFunction> finite;
  if (wave && std::isfinite(depth)) finite.emplace(K, depth);
  const WaveKernel kernel{K, finite ? &*finite : nullptr};
  // Influence blocks per reflection: Sg[g](r, s) = int_{S_s} G(g x_r, xi) dS, likewise Mg. With
  // the wave part, the Rankine part comes from the cache (the same sums in the same order as
  // influenceAt's) and only the wave part is evaluated here.
  const detail::RankineCache* rankine_part = wave && !options_.reference_path ? &rankineCache() : nullptr;
  std::vector<Eigen::MatrixXcd> Sg(group.size(), Eigen::MatrixXcd(nr, nr)), Mg(group.size(), Eigen::MatrixXcd(nr, nr));
#pragma omp parallel for schedule(dynamic, 8)
  for (long rr = 0; rr < long(nr); ++rr) {
    const std::size_t r = std::size_t(rr);
    const Vec3& x = panels_.centroid[sym.reduced[r]];
    for (std::size_t k = 0; k < group.size(); ++k) {
      const Vec3 gx = reflected(x, group[k]);
      for (std::size_t s = 0; s < nr; ++s) {
        Complex g, dg;
        const std::size_t ps = sym.reduced[s];
        if (rankine_part) {
          waveInfluence(panels_, gx, ps, kernel, g, dg);
          Sg[k](r, s) = rankine_part->Sg[k](r, s) + g;
          Mg[k](r, s) = rankine_part->Mg[k](r, s) - dg;
          continue;
        }
        influenceAt(panels_, gx, group[k] == 0u && s == r, ps, kernel, image_sign, wave, depth, g, dg);
        Sg[k](r, s) = g;
        Mg[k](r, s) = -dg;
      }
    }
  }
  // Null-field rows at all the lid points: LHg[g](l, s) = influence of panel s at g(x_l), so that
  // the full rows at x_l act on a class-c potential as sum_g chi_c(g) LHg[g] and the full
  // normal-equation term L^H L of solveFrequency, restricted to the reduced rows, is
  // LHg[0]^H (sum_g chi_c(g) LHg[g]): the reduced systems are the full system's rows exactly.
  const std::size_t nl = wave ? lid_points_.size() : 0;
  std::vector<Eigen::MatrixXcd> SLg(group.size(), Eigen::MatrixXcd(nl, nr)), MLg(group.size(), Eigen::MatrixXcd(nl, nr));
  double lid_norm = 0.0;  // |L|_F^2 of the full null-field block
  if (nl > 0) {
#pragma omp parallel for schedule(dynamic, 4)
    for (long ll = 0; ll < long(nl); ++ll)
      for (std::size_t k = 0; k < group.size(); ++k) {
        const Vec3 gx = reflected(lid_points_[std::size_t(ll)], group[k]);
        for (std::size_t s = 0; s < nr; ++s) {
          Complex g, dg;
          influenceAt(panels_, gx, false, sym.reduced[s], kernel, 1.0, true, depth, g, dg);
          SLg[k](ll, s) = g;
          MLg[k](ll, s) = -dg;
        }
      }
    for (const auto& m : MLg) lid_norm += m.squaredNorm();
  }
  Eigen::MatrixXcd phi = Eigen::MatrixXcd::Zero(Eigen::Index(panels_.count()), Eigen::Index(cols));
  // sum_g chi_c(g) blocks[g]: a block of class c.
  auto classBlock = [&](unsigned c, const std::vector<Eigen::MatrixXcd>& blocks) {
    Eigen::MatrixXcd sum = Eigen::MatrixXcd::Zero(blocks[0].rows(), blocks[0].cols());
    for (std::size_t k = 0; k < group.size(); ++k) sum += character(c, group[k]) * blocks[k];
    return sum;
  };
  for (unsigned c : group) {  // the classes are indexed like the reflections
    const Eigen::MatrixXcd S = classBlock(c, Sg);
    Eigen::MatrixXcd M = classBlock(c, Mg);
    M.diagonal().array() += 2.0 * kPi;
    Eigen::MatrixXcd v(nr, cols);
    for (std::size_t r = 0; r < nr; ++r) {
      v.row(Eigen::Index(r)).setZero();
      for (unsigned g : group) v.row(Eigen::Index(r)) += character(c, g) / order * vn.row(Eigen::Index(sym.images[r][g]));
    }
    if (v.squaredNorm() == 0.0) continue;  // e.g. heave has no antisymmetric part
    Eigen::MatrixXcd rhs = -(S * v);
    Eigen::MatrixXcd phic;
    if (nl > 0) {
      const Eigen::MatrixXcd SL = classBlock(c, SLg), ML = classBlock(c, MLg);
      const double a = 2.0 * kPi * double(panels_.count()) / std::max(lid_norm, 1e-300);
      const Eigen::MatrixXcd LH = MLg[0].adjoint();  // group[0] is the identity
      rhs += a * (LH * (-(SL * v)));
      if (options_.reference_path) {
        M.noalias() += a * (LH * ML);
        phic = solveRefined(M, rhs);
      } else {
        phic = solveRefinedLowRank(M, LH, ML, a, rhs);
      }
    } else {
      phic = solveRefined(M, rhs);
    }
    for (std::size_t r = 0; r < nr; ++r)
      for (unsigned g : group) phi.row(Eigen::Index(sym.images[r][g])) += character(c, g) * phic.row(Eigen::Index(r));
  }
  return phi;
}

HydroDatabase solveHydroDatabase(const TriangleMesh& hull, const BemOptions& o) {
  return solveHydroDatabase(hull, o, nullptr);
}

HydroDatabase solveHydroDatabase(const TriangleMesh& hull, const BemOptions& o, PanelVelocityTable* velocities) {
  return detail::solveHydroDatabase(hull, o, velocities, detail::DatabaseHooks{});
}

HydroDatabase detail::solveHydroDatabase(const TriangleMesh& hull, const BemOptions& o, PanelVelocityTable* velocities,
                                         const DatabaseHooks& hooks) {
  validateBemOptions(o);
  std::vector<WaterlineSegment> waterline;
  const TriangleMesh wet = immersedMesh(hull, &waterline);
  BemSolver solver(PanelMesh::fromTriangles(wet, o.depth), o);
  const bool finite_depth = std::isfinite(o.depth);
  if (o.lid) {
    std::vector<double> sizes = solver.panels().size;
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    solver.setLidPoints(lidPoints(waterline, 1.5 * sizes[sizes.size() / 2]));
  }
  const Hydrostatics hs = computeHydrostatics(hull, o.reference_point, o.density, o.gravity);
  HydroDatabase db;
  db.source = o.source;
  db.density = o.density;
  db.gravity = o.gravity;
  db.depth = o.depth;
  db.reference_point = o.reference_point;
  db.omega = o.omega;
  db.heading = o.heading;
  db.hydrostatic_stiffness = hs.stiffness;
  db.volume = hs.volume;
  db.center_of_buoyancy = hs.center_of_buoyancy;
  db.mass_matrix = o.mass;
  const std::size_t nw = o.omega.size(), nh = o.heading.size();
  db.excitation.assign(nh, std::vector<CVec6>(nw));
  db.froude_krylov.assign(nh, std::vector<CVec6>(nw));
  db.diffraction.assign(nh, std::vector<CVec6>(nw));
  const bool rao = !o.mass.isZero();
  if (rao) db.rao.assign(nh, std::vector<CVec6>(nw));
  Progress progress{o.progress, nw + (o.compute_limits ? 2u : 0u)};
  if (o.progress && o.use_symmetry) {
    const unsigned planes = solver.symmetry().planes;
    std::cerr << "bhydro bem: symmetry: "
              << (planes == 3   ? "planes y = 0 and x = 0 (4 problems of N/4)"
                  : planes == 1 ? "plane y = 0 (2 problems of N/2)"
                  : planes == 2 ? "plane x = 0 (2 problems of N/2)"
                                : "none found (the full problem)")
              << "\n";
  }
  if (o.progress)
    std::cerr << "bhydro bem: linear solver: "
              << (solver.usesFastSolver() ? "fast (hierarchical matrices by ACA, GMRES)" : "dense LU") << ", "
              << solver.panels().count() << " panels\n";
  // Near-field drift (docs/theory-bem.md, sec. 8): gradient stencils and waterline, once.
  std::unique_ptr<NearFieldDrift> near_field;
  const bool drift = o.drift && nh > 0;
  if (drift || hooks.frequency) near_field = std::make_unique<NearFieldDrift>(solver);
  // Middle-field drift (docs/theory-bem.md, sec. 8.3): the control surface's points, once.
  std::unique_ptr<MiddleFieldDrift> middle_field;
  if (o.drift && o.middle_field && nh > 0) middle_field = std::make_unique<MiddleFieldDrift>(solver);
  std::unique_ptr<PanelGradient> gradient;
  if (velocities) {
    gradient = std::make_unique<PanelGradient>(solver.panels());
    *velocities = PanelVelocityTable{};
    // Rows: the panels, then the quadrature points of the panels next to sharp edges
    // (bem_edge_velocity.h), which carry those panels' second-order integrals: such a panel's
    // own row keeps its centroid velocity (the waterline extrapolates from it) with weight 0,
    // its points its potential (the first-order force sums to the panel's). The same
    // quadrature as the near-field drift's (near_field_drift.cpp), so that the time domain
    // follows it.
    const EdgeVelocity& edge = gradient->edge();
    for (std::size_t i = 0; i < solver.panels().count(); ++i) {
      velocities->centroid.push_back(solver.panels().centroid[i] - o.reference_point);
      velocities->normal.push_back(solver.panels().normal[i]);
      velocities->area.push_back(edge.isEdgePanel(i) ? 0.0 : solver.panels().area[i]);
    }
    for (const EdgePoint& q : edge.points()) {
      velocities->centroid.push_back(q.position - o.reference_point);
      velocities->normal.push_back(q.normal);
      velocities->area.push_back(q.weight);
    }
    velocities->omega = o.omega;
    velocities->heading = o.heading;
    // The waterline for the time domain's disturbance-elevation term (QuadraticVelocityModel).
    velocities->waterline = waterlineEdges(solver.panels());
    for (auto& e : velocities->waterline) {
      e.a -= o.reference_point;
      e.b -= o.reference_point;
    }
  }
  if (o.compute_limits) {
    // A(0) only in infinite depth: in finite depth the heave added mass grows without bound as
    // w -> 0 (docs/theory-bem.md, sec. 10.4), so the database has none.
    if (!finite_depth) {
      db.added_mass_zero = solver.addedMassZero();
      db.has_added_mass_zero = true;
    }
    progress.step(finite_depth ? "A(0): none in finite depth" : "A(0)");
    db.added_mass_inf = solver.addedMassInfinite();
    db.has_added_mass_inf = true;
    progress.step("A(inf)");
  }
  // Every frequency writes only its own slots, so they may be solved concurrently
  // (frequency_parallel.h): the Rankine part of the influence matrices and the Green function's
  // tables are built first, shared by all.
  db.added_mass.assign(nw, Mat6::Zero());
  db.damping.assign(nw, Mat6::Zero());
  if (o.drift && nh > 0) {
    db.drift_far_field.assign(nh, std::vector<Vec6>(nw, Vec6::Zero()));
    db.drift_near_field.assign(nh, std::vector<Vec6>(nw, Vec6::Zero()));
    if (middle_field) db.drift_middle_field.assign(nh, std::vector<Vec6>(nw, Vec6::Zero()));
  }
  if (velocities) {
    velocities->diffraction.resize(nw);
    velocities->radiation.resize(nw);
    velocities->diffraction_potential.resize(nw);
    velocities->radiation_potential.resize(nw);
  }
  if (!finite_depth) (void)waveTerms(1.0, 1.0);
  if (!o.reference_path) solver.prepareAssembly();
  if (hooks.prepared) hooks.prepared(solver);
  std::mutex progress_mutex;
  // The reference path solves one frequency after the other, as before frequencies ran in parallel.
  const std::size_t threads = o.reference_path ? 1 : detail::concurrentFrequencies(nw, solver.panels().count());
  detail::forEachFrequency(nw, threads, [&](std::size_t w) {
    const FrequencyResult r = solver.solveFrequency(o.omega[w], o.heading);
    db.added_mass[w] = r.added_mass;
    db.damping[w] = r.damping;
    for (std::size_t h = 0; h < nh; ++h) {
      db.froude_krylov[h][w] = r.froude_krylov[h];
      db.diffraction[h][w] = r.diffraction[h];
      db.excitation[h][w] = r.froude_krylov[h] + r.diffraction[h];
    }
    if (rao) {
      const double om = o.omega[w];
      // [-w^2 (M + A) - i w (B + B_extra) + C + C_extra] xi = X (time factor exp(-i w t)).
      const Eigen::Matrix<Complex, 6, 6> Z =
          (-om * om * (o.mass + r.added_mass) + hs.stiffness + o.extra_stiffness).cast<Complex>() +
          Complex(0.0, -om) * (r.damping + o.extra_damping).cast<Complex>();
      const Eigen::FullPivLU<Eigen::Matrix<Complex, 6, 6>> lu(Z);
      for (std::size_t h = 0; h < nh; ++h) db.rao[h][w] = lu.solve(db.excitation[h][w]);
    }
    // Freely floating when the RAOs are known, fixed otherwise.
    std::vector<CVec6> xi(nh, CVec6::Zero());
    if (rao)
      for (std::size_t h = 0; h < nh; ++h) xi[h] = db.rao[h][w];
    // The panel velocities, once for the near-field drift and the hooks (the QTF).
    std::unique_ptr<const PanelVelocities> vel;
    if (near_field) vel = std::make_unique<const PanelVelocities>(panelVelocities(solver, near_field->gradient(), r));
    if (hooks.frequency) hooks.frequency(w, r, *vel, xi);
    if (drift) {
      // Far-field drift (Maruo's formula with the Kochin function of the depth, docs/theory-bem.md,
      // sec. 6) and Newman's yaw moment (sec. 6.1): F_x, F_y and M_z (the others are left at zero).
      {
        const std::vector<Eigen::Vector2d> f = solver.farFieldDrift(r, xi);
        const std::vector<double> yaw = farFieldYawDrift(solver, r, xi);
        for (std::size_t h = 0; h < nh; ++h) {
          db.drift_far_field[h][w][0] = f[h].x();
          db.drift_far_field[h][w][1] = f[h].y();
          db.drift_far_field[h][w][5] = yaw[h];
        }
      }
      // Near-field drift, all six components, same motions (rotation term with the first-order
      // force M x'' - external forces from the options), in any depth.
      for (std::size_t h = 0; h < nh; ++h) db.drift_near_field[h][w] = near_field->drift(r, *vel, h, xi[h]).total();
      if (middle_field) {
        const std::vector<Vec3> m = middle_field->drift(r, xi);
        for (std::size_t h = 0; h < nh; ++h) {
          db.drift_middle_field[h][w][0] = m[h].x();
          db.drift_middle_field[h][w][1] = m[h].y();
          db.drift_middle_field[h][w][5] = m[h].z();
        }
      }
    }
    if (velocities) {
      PanelVelocities v = panelVelocities(solver, *gradient, r);
      const std::vector<EdgePoint>& points = gradient->edge().points();
      const Eigen::Index np = Eigen::Index(solver.panels().count()), ne = Eigen::Index(points.size());
      // The panels' rows stacked over the edge points' (the table's row order above).
      auto stacked = [&](const Eigen::MatrixXcd& panel_rows, const Eigen::MatrixXcd* point_rows) {
        Eigen::MatrixXcd m(np + ne, panel_rows.cols());
        m.topRows(np) = panel_rows;
        for (Eigen::Index q = 0; q < ne; ++q)
          m.row(np + q) = point_rows ? point_rows->row(q) : panel_rows.row(Eigen::Index(points[std::size_t(q)].panel));
        return m;
      };
      for (std::size_t h = 0; h < nh; ++h)
        velocities->diffraction[w].push_back(stacked(v.diffraction[h], ne ? &v.edge_diffraction[h] : nullptr));
      for (int j = 0; j < 6; ++j)
        velocities->radiation[w].push_back(stacked(v.radiation[std::size_t(j)], ne ? &v.edge_radiation[std::size_t(j)] : nullptr));
      std::vector<Eigen::VectorXcd> phi_d;
      for (std::size_t h = 0; h < nh; ++h)
        phi_d.push_back(stacked(r.diffraction_potential.col(Eigen::Index(h)), nullptr).col(0));
      velocities->diffraction_potential[w] = std::move(phi_d);
      velocities->radiation_potential[w] = stacked(r.radiation_potential, nullptr);
    }
    std::ostringstream what;
    what << "w = " << o.omega[w] << " rad/s";
    if (r.iterations > 0) what << ", GMRES " << r.iterations << " iterations";
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress.step(what.str());
  });
  if (hooks.finished) hooks.finished();
  db.validate();
  return db;
}

}  // namespace bhydro::bem
