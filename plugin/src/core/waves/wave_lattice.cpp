// The lattice wave path (bhydro/wave_lattice.h): per body and substep the incident wave's sums
// over components are taken at a few dozen lattice nodes instead of at every hull vertex and
// crossing, and the points interpolated from them. The component phasors along the lattice's
// axes come from one sine and cosine per component and axis and angle addition with the
// (cached) phasor of one spacing; the node phasors from the axes' product,
//   exp(i (kx x_a + ky y_b - w t + phase)) = exp(i (kx x_a - w t + phase)) exp(i ky y_b).
// The depth profiles at the lattice's levels z' = -m h are cached per thread, with the other
// per-component constants, as long as the wave field and the spacing stay the same.
#include "bhydro/wave_lattice.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "bhydro/error.h"
#include "vector_math.h"

namespace bhydro {
namespace {

// max over the stencil of sum_i |l_i(s)| for the 4-point Lagrange basis on s in [0, 3]
// (1.6311 at s = 0.26 and 2.74; 1.25 in the central cell), rounded up.
constexpr double kLebesgue = 1.6312;
// max |s (s-1) (s-2) (s-3)| / 4! over s in [0, 3] (the maximum 1 is in the end cells).
constexpr double kRemainder = 1.0 / 24.0;

bool deepWater(const WaveFieldSettings& s) { return std::isinf(s.depth); }

struct ComponentSums {
  double amplitude = 0.0;     // sum A_j, m
  double slope = 0.0;         // sum A_j k_j
  double fourth = 0.0;        // sum A_j k_j^4, m^-3
  double quadratic4 = 0.0;    // Q4, (m/s)^2 m^-4
};

ComponentSums componentSums(const WaveField& waves) {
  ComponentSums s;
  const double g = waves.settings().gravity;
  double moments[3][5] = {};  // M_m for u, v, w: sum |a_j| k_j^m
  for (const WaveComponent& c : waves.components()) {
    const double k = c.wavenumber, a = c.amplitude;
    s.amplitude += a;
    s.slope += a * k;
    s.fourth += a * k * k * k * k;
    const double velocity[3] = {std::abs(a * g / c.omega * k * std::cos(c.heading)),
                                std::abs(a * g / c.omega * k * std::sin(c.heading)), a * g / c.omega * k};
    for (int f = 0; f < 3; ++f) {
      double km = 1.0;
      for (int m = 0; m <= 4; ++m, km *= k) moments[f][m] += velocity[f] * km;
    }
  }
  constexpr double kBinomial4[5] = {1.0, 4.0, 6.0, 4.0, 1.0};
  for (int f = 0; f < 3; ++f)
    for (int m = 0; m <= 4; ++m) s.quadratic4 += kBinomial4[m] * moments[f][m] * moments[f][4 - m];
  return s;
}

// Per-thread constants of one wave field at one spacing.
struct LatticeConstants {
  std::vector<WaveComponent> source;
  WaveFieldSettings settings;
  double spacing = 0.0;
  std::vector<double> kx, ky, amp, omega, phase, amp_u, amp_v, amp_w;
  std::vector<double> step_cx, step_sx, step_cy, step_sy;  // cos, sin of kx h and ky h
  int levels = 0;
  std::vector<double> f, fz;  // level major: the profile and its sinh twin at z' = -m h
  // Level major, then component: (A f, A g kx f / w, A g ky f / w, A g k fz / w) of component j
  // at level m in coef[(m * components + j) * 4 + 0..3], the four sums' weights (build()).
  std::vector<double> coef;

  bool matches(const WaveField& waves, double h) const {
    if (h != spacing || source.size() != waves.components().size()) return false;
    const WaveFieldSettings& s = waves.settings();
    if (s.gravity != settings.gravity || s.density != settings.density || s.depth != settings.depth) return false;
    for (std::size_t j = 0; j < source.size(); ++j) {
      const WaveComponent &a = source[j], &b = waves.components()[j];
      if (a.amplitude != b.amplitude || a.omega != b.omega || a.wavenumber != b.wavenumber ||
          a.heading != b.heading || a.phase != b.phase)
        return false;
    }
    return true;
  }

  void reset(const WaveField& waves, double h) {
    source = waves.components();
    settings = waves.settings();
    spacing = h;
    const double g = settings.gravity;
    const std::size_t m = source.size();
    for (auto* v : {&kx, &ky, &amp, &omega, &phase, &amp_u, &amp_v, &amp_w, &step_cx, &step_sx, &step_cy, &step_sy})
      v->resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      const WaveComponent& c = source[j];
      kx[j] = c.wavenumber * std::cos(c.heading);
      ky[j] = c.wavenumber * std::sin(c.heading);
      amp[j] = c.amplitude;
      omega[j] = c.omega;
      phase[j] = c.phase;
      // grad Phi = (g A k / w) (f cos(theta) cos(beta), f cos(theta) sin(beta), fz sin(theta))
      // (Newman 1977, eq. 6.20; wave_kernels.cpp).
      amp_u[j] = c.amplitude * g / c.omega * kx[j];
      amp_v[j] = c.amplitude * g / c.omega * ky[j];
      amp_w[j] = c.amplitude * g / c.omega * c.wavenumber;
      step_cx[j] = std::cos(kx[j] * h);
      step_sx[j] = std::sin(kx[j] * h);
      step_cy[j] = std::cos(ky[j] * h);
      step_sy[j] = std::sin(ky[j] * h);
    }
    levels = 0;
    f.clear();
    fz.clear();
  }

  // Profiles f = cosh k(z'+d) / cosh kd, fz = sinh k(z'+d) / cosh kd (exp(k z') both in deep
  // water) at z' = -m h for m < nz.
  void ensureLevels(int nz) {
    if (nz <= levels) return;
    const std::size_t m = source.size();
    f.resize(static_cast<std::size_t>(nz) * m);
    fz.resize(static_cast<std::size_t>(nz) * m);
    coef.resize(static_cast<std::size_t>(nz) * m * 4);
    const bool deep = deepWater(settings);
    const double d = settings.depth;
    for (int level = levels; level < nz; ++level) {
      const double zp = -spacing * level;
      for (std::size_t j = 0; j < m; ++j) {
        const double k = source[j].wavenumber;
        const double e = std::exp(k * zp);
        double fj = e, fzj = e;
        if (!deep) {
          // Decaying exponentials only: cosh k(z+d)/cosh kd = e^{kz} (1 + e^{-2k(z+d)}) / (1 + e^{-2kd}).
          const double b = std::exp(-2.0 * k * (zp + d)), n = 1.0 / (1.0 + std::exp(-2.0 * k * d));
          fj = e * (1.0 + b) * n;
          fzj = e * (1.0 - b) * n;
        }
        f[static_cast<std::size_t>(level) * m + j] = fj;
        fz[static_cast<std::size_t>(level) * m + j] = fzj;
        double* c = coef.data() + (static_cast<std::size_t>(level) * m + j) * 4;
        c[0] = amp[j] * fj;
        c[1] = amp_u[j] * fj;
        c[2] = amp_v[j] * fj;
        c[3] = amp_w[j] * fzj;
      }
    }
    levels = nz;
  }
};

thread_local LatticeConstants tls_constants;
thread_local std::vector<double> tls_node_cos, tls_node_sin, tls_axis, tls_sums;

void sinCosAnyPhase(double x, double& s, double& c) {
  if (std::abs(x) <= detail::kMaxFastPhase) {
    detail::sinCos(x, s, c);
  } else {
    s = std::sin(x);
    c = std::cos(x);
  }
}

// Stencil of the 4-point Lagrange interpolation at lattice coordinate u (node units) on n >= 4
// nodes: the first node and the weights l_i(s), s = u - first in [0, 3] inside the lattice.
inline int cubicStencil(double u, int n, double w[4]) {
  int first = static_cast<int>(std::floor(u)) - 1;
  first = std::clamp(first, 0, n - 4);
  const double s = u - first;
  const double s1 = s - 1.0, s2 = s - 2.0, s3 = s - 3.0;
  w[0] = -s1 * s2 * s3 * (1.0 / 6.0);
  w[1] = s * s2 * s3 * 0.5;
  w[2] = -s * s1 * s3 * 0.5;
  w[3] = s * s1 * s2 * (1.0 / 6.0);
  return first;
}

// sum_r wy[r] sum_c wx[c] grid[(b + r) nx + a + c]: the bicubic part of every interpolation.
inline double bicubic(const double* grid, int nx, int a, int b, const double wx[4], const double wy[4]) {
  double v = 0.0;
  for (int r = 0; r < 4; ++r) {
    const double* row = grid + static_cast<std::size_t>(b + r) * nx + a;
    v += wy[r] * (wx[0] * row[0] + wx[1] * row[1] + wx[2] * row[2] + wx[3] * row[3]);
  }
  return v;
}

// These vectors never cross a function boundary outside this file (internal linkage, inlined):
// GCC's and clang's note that their return "changes the ABI" without AVX (builds without
// -march=native, the sanitizer builds) does not apply.
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
// Eight doubles, one AVX-512 register where this file is built with -march=native on such a
// machine (two AVX or four SSE2 registers elsewhere): the GCC and clang vector extension.
typedef double Lanes8 __attribute__((vector_size(64)));
constexpr std::size_t kNodeBlock = 8;

typedef double Lanes4 __attribute__((vector_size(32)));
inline Lanes4 splat4(double x) { return Lanes4{x, x, x, x}; }
inline Lanes4 load4(const double* p) {
  Lanes4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline Lanes8 splat8(double x) { return Lanes8{x, x, x, x, x, x, x, x}; }
inline Lanes8 load8(const double* p) {
  Lanes8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store8(double* p, const Lanes8& v) { std::memcpy(p, &v, sizeof v); }

// The pressure lattice's four sums P, U, V, W (build()) at levels [first, first + L) of the 8
// nodes [q0, q0 + 8), summed over the components with their 4 L accumulators in registers. The
// first lattice looped over components outside, levels and nodes inside, and so loaded and
// stored every accumulator once per component and level (10 memory operations per 4
// multiply-adds: 14 % of a fleet substep, docs/performance.md); here each component costs two
// loads of node phasors and 4 L broadcast weights. Per node the same products are added in the
// same (component) order.
template <int L>
void levelSums(const double* nc, const double* ns, std::size_t stride, std::size_t m, std::size_t q0, const double* coef,
               int first, double* P, double* U, double* V, double* W) {
  Lanes8 p[L], u[L], v[L], w[L];
  for (int l = 0; l < L; ++l) p[l] = u[l] = v[l] = w[l] = splat8(0.0);
  for (std::size_t j = 0; j < m; ++j) {
    const Lanes8 c = load8(nc + j * stride + q0);
    const Lanes8 s = load8(ns + j * stride + q0);
    for (int l = 0; l < L; ++l) {
      const double* a = coef + ((static_cast<std::size_t>(first + l)) * m + j) * 4;
      p[l] += splat8(a[0]) * c;
      u[l] += splat8(a[1]) * c;
      v[l] += splat8(a[2]) * c;
      w[l] += splat8(a[3]) * s;
    }
  }
  for (int l = 0; l < L; ++l) {
    const std::size_t o = static_cast<std::size_t>(first + l) * stride + q0;
    store8(P + o, p[l]);
    store8(U + o, u[l]);
    store8(V + o, v[l]);
    store8(W + o, w[l]);
  }
}

int nodesCovering(double extent, double h) {
  const double cells = std::ceil(extent / h);
  if (!(cells < 1e5)) throw Error("wave lattice: the spacing " + std::to_string(h) + " m gives over 1e5 nodes across " +
                                  std::to_string(extent) + " m");
  return std::max(4, static_cast<int>(cells) + 1);
}

// A spacing far below the wavelengths (a scene's lattice_spacing of 1e-4 m on a 1 m crate) asks
// for gigabytes of nodes: refused before the allocation, not a std::bad_alloc after it. The
// fleet's default lattice holds about 1e4 values a body, the bound 2e7 (160 MB an array).
void checkLatticeSize(std::size_t nodes, std::size_t per_node, double h, const char* what) {
  constexpr double kMaxValues = 2e7;
  if (double(nodes) * double(per_node) > kMaxValues)
    throw Error(std::string("wave lattice: the spacing ") + std::to_string(h) + " m gives " + std::to_string(nodes) +
                " " + what + " nodes x " + std::to_string(per_node) +
                " values, more than 2e7: a larger lattice spacing (forces.lattice_spacing), or the exact path");
}

}  // namespace

WaveLatticeBound waveLatticeBound(const WaveField& waves, double spacing) {
  const ComponentSums s = componentSums(waves);
  const double h4 = spacing * spacing * spacing * spacing;
  WaveLatticeBound b;
  b.elevation = (1.0 + kLebesgue) * kRemainder * h4 * s.fourth;
  // The stretched depth's sensitivity to eta: |dz'/deta| = d (d + z) / (d + eta)^2 <= d / (d + eta)
  // for wet points; eta >= -sum A, taken as -d/2 where the amplitudes sum to more than that.
  const double depth = waves.settings().depth;
  const double sensitivity = std::isinf(depth) ? 1.0 : depth / std::max(depth - s.amplitude, 0.5 * depth);
  b.pressure_head = (1.0 + kLebesgue + kLebesgue * kLebesgue) * kRemainder * h4 *
                        (s.fourth + s.quadratic4 / (2.0 * waves.settings().gravity)) +
                    sensitivity * s.slope * b.elevation;
  return b;
}

double waveLatticeSpacing(const WaveField& waves, const WaveLatticeDef& def) {
  if (def.spacing > 0.0 && std::isfinite(def.spacing)) return def.spacing;
  if (def.spacing != 0.0)
    throw Error("wave lattice spacing must be positive and finite (or 0: automatic), got " + std::to_string(def.spacing) +
                " m");
  if (!(def.nodes_per_wavelength >= 1.0) || !std::isfinite(def.nodes_per_wavelength))
    throw Error("wave lattice nodes per wavelength must be >= 1 and finite, got " +
                std::to_string(def.nodes_per_wavelength));
  double k_max = 0.0;
  for (const WaveComponent& c : waves.components())
    if (c.amplitude > 0.0) k_max = std::max(k_max, c.wavenumber);
  // Every amplitude zero: any spacing is exact.
  if (!(k_max > 0.0)) return 1.0;
  return 2.0 * kPi / k_max / def.nodes_per_wavelength;
}

bool WaveLattice::supports(const WaveField& waves) {
  return !waves.isCalm() && waves.settings().above_water == AboveWaterModel::kWheeler;
}

double WaveLattice::stretchedDepth(double z, double eta) const {
  // Wheeler (1970): z' = d (z - eta) / (d + eta), z' = z - eta in deep water; 0 at and above
  // the surface (wave_kernels.cpp does the same).
  const double zp = deep_ ? z - eta : depth_ * (z - eta) / (depth_ + eta);
  return std::min(zp, 0.0);
}

void WaveLattice::build(const WaveField& waves, double t, const WaveLatticeDef& def, const double* x,
                        const double* y, const double* z, std::size_t n, const PressureTerms& terms,
                        double* eta_out, double* pressure_out) {
  if (!supports(waves)) throw Error("wave lattice: needs a wave field with Wheeler stretching (not calm)");
  if (n == 0) return;
  const double h = waveLatticeSpacing(waves, def);
  LatticeConstants& k = tls_constants;
  if (!k.matches(waves, h)) k.reset(waves, h);
  h_ = h;
  const WaveFieldSettings& settings = waves.settings();
  deep_ = deepWater(settings);
  depth_ = deep_ ? 0.0 : settings.depth;
  rho_g_ = settings.density * settings.gravity;
  const double ramp = waves.ramp(t);

  // The horizontal lattice, centred on the points' bounding box.
  double xmin = x[0], xmax = x[0], ymin = y[0], ymax = y[0];
  for (std::size_t i = 1; i < n; ++i) {
    xmin = std::min(xmin, x[i]);
    xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]);
    ymax = std::max(ymax, y[i]);
  }
  nx_ = nodesCovering(xmax - xmin, h);
  ny_ = nodesCovering(ymax - ymin, h);
  x0_ = 0.5 * (xmin + xmax) - 0.5 * h * (nx_ - 1);
  y0_ = 0.5 * (ymin + ymax) - 0.5 * h * (ny_ - 1);
  const std::size_t nxy = static_cast<std::size_t>(nx_) * ny_;
  // Rows of node values padded to whole blocks of levelSums().
  const std::size_t stride = (nxy + kNodeBlock - 1) / kNodeBlock * kNodeBlock;
  const std::size_t m = k.source.size();
  checkLatticeSize(nxy, m, h, "horizontal");

  // Node phasors, component major: cos and sin of theta_j at node (a, b), at j * stride + b nx + a.
  std::vector<double>& nc = tls_node_cos;
  std::vector<double>& ns = tls_node_sin;
  std::vector<double>& axis = tls_axis;
  nc.resize(m * stride);
  ns.resize(m * stride);
  // The axes' phasors, node major and component minor (x node a of component j at a m + j), so
  // that each recurrence step runs over all components at once: the first lattice stepped one
  // component at a time, a chain of dependent multiplies through memory (the largest part of
  // build() once the sums were blocked).
  const std::size_t axis_nodes = static_cast<std::size_t>(nx_ + ny_);
  axis.resize(2 * axis_nodes * m + 2 * axis_nodes);
  double* AXc = axis.data();
  double* AXs = AXc + static_cast<std::size_t>(nx_) * m;
  double* AYc = AXs + static_cast<std::size_t>(nx_) * m;
  double* AYs = AYc + static_cast<std::size_t>(ny_) * m;
  double* ax_c = AYs + static_cast<std::size_t>(ny_) * m;  // one component's, contiguous
  double* ax_s = ax_c + nx_;
  double* ay_c = ax_s + nx_;
  double* ay_s = ay_c + ny_;
  for (std::size_t j = 0; j < m; ++j) {
    sinCosAnyPhase(k.kx[j] * x0_ - k.omega[j] * t + k.phase[j], AXs[j], AXc[j]);
    sinCosAnyPhase(k.ky[j] * y0_, AYs[j], AYc[j]);
  }
  // exp(i k (x + h)) = exp(i k x) exp(i k h), angle addition.
  auto step = [m](double* c, double* s, int nodes, const double* __restrict step_c, const double* __restrict step_s) {
    for (int a = 1; a < nodes; ++a) {
      const double* __restrict pc = c + static_cast<std::size_t>(a - 1) * m;
      const double* __restrict ps = s + static_cast<std::size_t>(a - 1) * m;
      double* __restrict qc = c + static_cast<std::size_t>(a) * m;
      double* __restrict qs = s + static_cast<std::size_t>(a) * m;
#pragma omp simd
      for (std::size_t j = 0; j < m; ++j) {
        qc[j] = pc[j] * step_c[j] - ps[j] * step_s[j];
        qs[j] = ps[j] * step_c[j] + pc[j] * step_s[j];
      }
    }
  };
  step(AXc, AXs, nx_, k.step_cx.data(), k.step_sx.data());
  step(AYc, AYs, ny_, k.step_cy.data(), k.step_sy.data());
  for (std::size_t j = 0; j < m; ++j) {
    for (int a = 0; a < nx_; ++a) {
      ax_c[a] = AXc[static_cast<std::size_t>(a) * m + j];
      ax_s[a] = AXs[static_cast<std::size_t>(a) * m + j];
    }
    for (int b = 0; b < ny_; ++b) {
      ay_c[b] = AYc[static_cast<std::size_t>(b) * m + j];
      ay_s[b] = AYs[static_cast<std::size_t>(b) * m + j];
    }
    double* __restrict cj = nc.data() + j * stride;
    double* __restrict sj = ns.data() + j * stride;
    for (std::size_t q = nxy; q < stride; ++q) cj[q] = sj[q] = 0.0;
    for (int b = 0; b < ny_; ++b) {
      const double cb = ay_c[b], sb = ay_s[b];
      double* __restrict crow = cj + static_cast<std::size_t>(b) * nx_;
      double* __restrict srow = sj + static_cast<std::size_t>(b) * nx_;
#pragma omp simd
      for (int a = 0; a < nx_; ++a) {
        crow[a] = ax_c[a] * cb - ax_s[a] * sb;
        srow[a] = ax_s[a] * cb + ax_c[a] * sb;
      }
    }
  }
  // eta = sum_j r A_j cos(theta_j) at the nodes, eight nodes at a time over the components (the
  // accumulators in registers, as in levelSums()).
  eta_.resize(nxy);
  for (std::size_t q0 = 0; q0 < stride; q0 += kNodeBlock) {
    Lanes8 e = splat8(0.0);
    for (std::size_t j = 0; j < m; ++j) e += splat8(k.amp[j] * ramp) * load8(nc.data() + j * stride + q0);
    double block[kNodeBlock];
    store8(block, e);
    for (std::size_t q = q0; q < std::min(q0 + kNodeBlock, nxy); ++q) eta_[q] = block[q - q0];
  }
  elevations(x, y, n, eta_out);

  // The pressure lattice, from z' = 0 down to the deepest wet point.
  const bool wave_terms = terms.dynamic || terms.quadratic;
  double deepest = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (z[i] <= eta_out[i]) deepest = std::min(deepest, stretchedDepth(z[i], eta_out[i]));
  nz_ = wave_terms ? nodesCovering(-deepest, h) : 0;
  checkLatticeSize(static_cast<std::size_t>(nz_) * nxy, 4, h, "pressure");
  wave_pressure_.assign(static_cast<std::size_t>(nz_) * nxy, 0.0);
  if (wave_terms) {
    k.ensureLevels(nz_);
    // Sums P = sum A f cos, U, V = sum (A g kx,y / w) f cos, W = sum (A g k / w) fz sin at every
    // node, level major (rows of `stride`), four levels at a time.
    std::vector<double>& sums = tls_sums;
    sums.resize(4 * static_cast<std::size_t>(nz_) * stride);
    const std::size_t level_block = static_cast<std::size_t>(nz_) * stride;
    double* __restrict P = sums.data();
    double* __restrict U = P + level_block;
    double* __restrict V = U + level_block;
    double* __restrict W = V + level_block;
    for (std::size_t q0 = 0; q0 < stride; q0 += kNodeBlock)
      for (int first = 0; first < nz_; first += 4) {
        switch (std::min(4, nz_ - first)) {
          case 4: levelSums<4>(nc.data(), ns.data(), stride, m, q0, k.coef.data(), first, P, U, V, W); break;
          case 3: levelSums<3>(nc.data(), ns.data(), stride, m, q0, k.coef.data(), first, P, U, V, W); break;
          case 2: levelSums<2>(nc.data(), ns.data(), stride, m, q0, k.coef.data(), first, P, U, V, W); break;
          default: levelSums<1>(nc.data(), ns.data(), stride, m, q0, k.coef.data(), first, P, U, V, W); break;
        }
      }
    // Seed paper eq. (3) without -rho g z: D = -rho dPhi/dt - 1/2 rho |grad Phi|^2,
    // dPhi/dt = -g r P, grad Phi = r (U, V, W). Stored node major, the nz levels of a node
    // together (wave_pressure_[q nz + level]), so that pressures() interpolates all four levels
    // of its stencil in one vector.
    const double rho = settings.density, g = settings.gravity;
    for (int level = 0; level < nz_; ++level)
      for (std::size_t q = 0; q < nxy; ++q) {
        const std::size_t o = static_cast<std::size_t>(level) * stride + q;
        double d = 0.0;
        if (terms.dynamic) d += rho * g * ramp * P[o];
        if (terms.quadratic) d -= 0.5 * rho * ramp * ramp * (U[o] * U[o] + V[o] * V[o] + W[o] * W[o]);
        wave_pressure_[q * static_cast<std::size_t>(nz_) + static_cast<std::size_t>(level)] = d;
      }
  }
  if (pressure_out) pressures(x, y, z, n, terms, eta_out, pressure_out);
}

void WaveLattice::elevations(const double* x, const double* y, std::size_t n, double* eta_out) const {
  const double inv_h = 1.0 / h_;
  for (std::size_t i = 0; i < n; ++i) {
    double wx[4], wy[4];
    const int a = cubicStencil((x[i] - x0_) * inv_h, nx_, wx);
    const int b = cubicStencil((y[i] - y0_) * inv_h, ny_, wy);
    eta_out[i] = bicubic(eta_.data(), nx_, a, b, wx, wy);
  }
}

void WaveLattice::sample(const double* x, const double* y, const double* z, std::size_t n,
                         const PressureTerms& terms, double* eta_out, double* pressure_out) const {
  // The elevations by elevations() itself, so that a point gets the same elevation to the last
  // bit from both: the wetted surface samples a crossing at z = the elevation its iterations
  // found, which must not come out 1 ulp above the surface (dry, pressure 0).
  elevations(x, y, n, eta_out);
  if (pressure_out) pressures(x, y, z, n, terms, eta_out, pressure_out);
}

void WaveLattice::pressures(const double* x, const double* y, const double* z, std::size_t n,
                            const PressureTerms& terms, const double* eta_at, double* pressure_out) const {
  const double inv_h = 1.0 / h_;
  const std::size_t nz = static_cast<std::size_t>(nz_);
  for (std::size_t i = 0; i < n; ++i) {
    const double eta = eta_at[i];
    const double zi = z[i];
    if (zi > eta) {
      pressure_out[i] = 0.0;
      continue;
    }
    double p = terms.hydrostatic ? -rho_g_ * zi : 0.0;
    if (nz_ > 0) {
      double wx[4], wy[4], wz[4];
      const int a = cubicStencil((x[i] - x0_) * inv_h, nx_, wx);
      const int b = cubicStencil((y[i] - y0_) * inv_h, ny_, wy);
      const int c = cubicStencil(-stretchedDepth(zi, eta) * inv_h, nz_, wz);
      // The four levels c .. c+3 of each of the 16 nodes lie together: one 4-lane multiply-add
      // per node, then the levels' weights.
      Lanes4 sum = splat4(0.0);
      for (int r = 0; r < 4; ++r) {
        const double* row = wave_pressure_.data() + (static_cast<std::size_t>(b + r) * nx_ + a) * nz + c;
        const Lanes4 in_row = splat4(wx[0]) * load4(row) + splat4(wx[1]) * load4(row + nz) +
                              splat4(wx[2]) * load4(row + 2 * nz) + splat4(wx[3]) * load4(row + 3 * nz);
        sum += splat4(wy[r]) * in_row;
      }
      p += wz[0] * sum[0] + wz[1] * sum[1] + wz[2] * sum[2] + wz[3] * sum[3];
    }
    pressure_out[i] = p;
  }
}

}  // namespace bhydro
