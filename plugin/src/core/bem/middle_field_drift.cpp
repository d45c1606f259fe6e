// Middle-field (control-surface) mean drift: the panel solution's potential and velocity at
// field points by Green's representation, and the momentum flux through a closed control surface
// (Chen 2007, J. Eng. Math. 59; Ferreira & Lee 1995; docs/theory-bem.md, sec. 8.3). Complex
// amplitudes a, b (time factor exp(-i w t)) have mean(Re(a e^{-iwt}) Re(b e^{-iwt})) = Re(a conj b) / 2.
#include "bhydro/bem_middle_field_drift.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "bhydro/bem_green_function.h"
#include "bhydro/bem_green_function_finite_depth.h"
#include "bhydro/error.h"
#include "bhydro/waves.h"
#include "quadrature.h"
#include "triangle_rules.h"

namespace bhydro::bem {
namespace {

using detail::kCentroid;
using detail::kDunavant6;
using detail::kTri3;
using detail::TriPoint;
using CVec3 = Eigen::Vector3cd;

// The kernels of Green's representation for one field point x and one source point xi with the
// normal n at xi: G, grad_x G, dG/dn_xi and grad_x dG/dn_xi, for
//   G = 1/r + 1/r1 + Gw(R, w),  w = z + zeta,  r1 = sqrt(R^2 + w^2)   (docs/theory-bem.md, sec. 2).
// The wave part's second derivatives follow from its first ones: dGw/dw = K Gw + 2K / r1
// (differentiate sec. 2 under the integral, int_0^inf e^{wKt} J0(KRt) K dt = 1/r1), so
//   Gw_ww = K Gw_w - 2K w / r1^3,  Gw_Rw = K Gw_R - 2K R / r1^3,  Gw_RR = -Gw_R / R - Gw_ww (Laplace).
struct Kernels {
  Complex g, dgdn;
  CVec3 grad_g, grad_dgdn;
};
Kernels kernels(const Vec3& x, const Vec3& xi, const Vec3& n, double K) {
  Kernels k;
  const Vec3 d = x - xi;
  const double r = d.norm(), r3 = r * r * r, r5 = r3 * r * r;
  const Vec3 d1(d.x(), d.y(), x.z() + xi.z());
  const double r1 = d1.norm(), r13 = r1 * r1 * r1, r15 = r13 * r1 * r1;
  // grad_xi of a function of (x - xi horizontally, z + zeta) is (-f_x, -f_y, f_w): n'' below.
  const Vec3 n_image(n.x(), n.y(), -n.z());  // d/dn_xi (1/r1) = n_image . d1 / r1^3
  const Vec3 n_wave(-n.x(), -n.y(), n.z());
  double g = 1.0 / r + 1.0 / r1;
  Vec3 grad = -d / r3 - d1 / r13;
  double dgdn = n.dot(d) / r3 + n_image.dot(d1) / r13;
  Vec3 grad_dgdn = n / r3 - 3.0 * n.dot(d) * d / r5 + n_image / r13 - 3.0 * n_image.dot(d1) * d1 / r15;
  const WaveGreen w = waveGreen(x, xi, K);
  const double R = std::hypot(d.x(), d.y()), wz = d1.z();
  const Complex gw_w = w.grad[2];
  const Complex gw_ww = K * gw_w - 2.0 * K * wz / r13;
  Complex gw_r(0.0), gw_rw(0.0), gw_rr, gw_r_over_r;
  double ex = 0.0, ey = 0.0;
  if (R > 1e-9 * (r1 + 1e-300)) {
    ex = d.x() / R;
    ey = d.y() / R;
    gw_r = w.grad[0] * ex + w.grad[1] * ey;
    gw_rw = K * gw_r - 2.0 * K * R / r13;
    gw_r_over_r = gw_r / R;
    gw_rr = -gw_r_over_r - gw_ww;
  } else {
    // On the vertical through xi: Gw_R / R -> Gw_RR = -Gw_ww / 2 (axisymmetric Laplacian).
    gw_rr = gw_r_over_r = -0.5 * gw_ww;
  }
  // Hessian of Gw in (x, y, z): horizontal block Gw_RR e e^T + (Gw_R / R)(I - e e^T).
  Eigen::Matrix3cd H;
  H(0, 0) = gw_rr * ex * ex + gw_r_over_r * (1.0 - ex * ex);
  H(1, 1) = gw_rr * ey * ey + gw_r_over_r * (1.0 - ey * ey);
  H(0, 1) = H(1, 0) = (gw_rr - gw_r_over_r) * ex * ey;
  H(0, 2) = H(2, 0) = gw_rw * ex;
  H(1, 2) = H(2, 1) = gw_rw * ey;
  H(2, 2) = gw_ww;
  const CVec3 grad_w(w.grad[0], w.grad[1], w.grad[2]);
  k.g = g + w.g;
  k.grad_g = grad.cast<Complex>() + grad_w;
  k.dgdn = dgdn + n_wave.cast<Complex>().dot(grad_w);  // .dot conjugates its left side: real here
  k.grad_dgdn = grad_dgdn.cast<Complex>() + H * n_wave.cast<Complex>();
  return k;
}

// The same kernels in water of depth h, G = 1/r + 1/r1 + 1/r2 + W (bem_green_function_finite_depth.h;
// Chen 2007 works with the finite-depth Green function alike). The Rankine terms and their
// derivatives are analytic (1/r2 the image in the bed, seen from xi through the same mirrored
// normal as 1/r1). W's gradients in x and its source-depth derivative W_zeta come from the
// table; the second derivatives that grad_x dG/dn_xi needs,
//   grad_x dW/dn_xi = -n_x grad_x W_x - n_y grad_x W_y + n_z grad_x W_zeta,
// by forward differences of those first derivatives into the water (step 1e-7 h: truncation
// ~1e-7, round-off ~1e-9 of W's scale; W is smooth off the source).
Kernels kernelsFiniteDepth(const Vec3& x, const Vec3& xi, const Vec3& n, const FiniteDepthGreenFunction& fd) {
  Kernels k;
  const double h = fd.depth();
  const Vec3 d = x - xi;
  const double r = d.norm(), r3 = r * r * r, r5 = r3 * r * r;
  const Vec3 d1(d.x(), d.y(), x.z() + xi.z()), d2(d.x(), d.y(), x.z() + xi.z() + 2.0 * h);
  const double r1 = d1.norm(), r13 = r1 * r1 * r1, r15 = r13 * r1 * r1;
  const double r2 = d2.norm(), r23 = r2 * r2 * r2, r25 = r23 * r2 * r2;
  const Vec3 n_image(n.x(), n.y(), -n.z());
  k.g = 1.0 / r + 1.0 / r1 + 1.0 / r2;
  k.grad_g = (-d / r3 - d1 / r13 - d2 / r23).cast<Complex>();
  k.dgdn = n.dot(d) / r3 + n_image.dot(d1) / r13 + n_image.dot(d2) / r23;
  k.grad_dgdn = (n / r3 - 3.0 * n.dot(d) * d / r5 + n_image / r13 - 3.0 * n_image.dot(d1) * d1 / r15 + n_image / r23 -
                 3.0 * n_image.dot(d2) * d2 / r25)
                    .cast<Complex>();
  const FiniteDepthWaveGreen w = fd.waveGreen(x, xi);
  const CVec3 grad_w(w.grad[0], w.grad[1], w.grad[2]);
  const CVec3 n_wave(-n.x(), -n.y(), n.z());  // grad_xi W = (-W_x, -W_y, W_zeta)
  k.g += w.g;
  k.grad_g += grad_w;
  k.dgdn += n_wave[0] * w.grad[0] + n_wave[1] * w.grad[1] + n_wave[2] * w.dzeta;
  // The x-derivatives of q = n_wave . (W_x, W_y, W_zeta) by forward differences, direction by
  // direction (downwards in z, upwards on the bed): four evaluations of W in all.
  const double step = 1e-7 * h;
  auto q = [&](const FiniteDepthWaveGreen& v) { return n_wave[0] * v.grad[0] + n_wave[1] * v.grad[1] + n_wave[2] * v.dzeta; };
  const Complex q0 = q(w);
  for (int c = 0; c < 3; ++c) {
    const double s = c < 2 || x.z() - step < -h ? step : -step;
    Vec3 e = Vec3::Zero();
    e[c] = s;
    k.grad_dgdn[c] += (q(fd.waveGreen(x + e, xi)) - q0) / s;
  }
  return k;
}

// The triangle rule for panel j seen from x: 6 points within 4 panel sizes, 3 within 10, else
// the centroid (the kernels are smooth there; the error falls as (size / distance)^2 or faster).
template <class F>
void forEachQuadraturePoint(const PanelMesh& m, std::size_t j, const Vec3& x, F&& f) {
  const double d = (x - m.centroid[j]).norm();
  const TriPoint* rule = kCentroid;
  int count = 1;
  if (d < 4.0 * m.size[j]) {
    rule = kDunavant6;
    count = 6;
  } else if (d < 10.0 * m.size[j]) {
    rule = kTri3;
    count = 3;
  }
  const auto& v = m.vertices[j];
  for (int q = 0; q < count; ++q)
    f(rule[q].l0 * v[0] + rule[q].l1 * v[1] + rule[q].l2 * v[2], rule[q].w * m.area[j]);
}

// The incident wave's potential and velocity at x (unit amplitude): in deep water
// phi_I = -(i g / w) e^{Kz} e^{iK(x cos b + y sin b)}, grad phi_I = phi_I (iK cos b, iK sin b, K);
// in depth h (k tanh kh = K) phi_I = -(i g / w) cosh k(z+h) / cosh kh e^{ik(x cos b + y sin b)},
// grad phi_I = phi_I (ik cos b, ik sin b, k tanh k(z+h)) (docs/conventions.md; the profile written
// without overflow for large kh, as BemSolver::incidentPotential).
void incident(const Vec3& x, double omega, double k, double depth, double g, double beta, Complex& phi, CVec3& u) {
  const double cb = std::cos(beta), sb = std::sin(beta);
  const bool finite = std::isfinite(depth);
  const double profile = finite ? std::exp(k * x.z()) * (1.0 + std::exp(-2.0 * k * (x.z() + depth))) /
                                      (1.0 + std::exp(-2.0 * k * depth))
                                : std::exp(k * x.z());
  const double kz = finite ? k * std::tanh(k * (x.z() + depth)) : k;
  phi = Complex(0.0, -g / omega) * profile * std::exp(Complex(0.0, k * (x.x() * cb + x.y() * sb)));
  u = CVec3(Complex(0.0, k * cb) * phi, Complex(0.0, k * sb) * phi, kz * phi);
}

}  // namespace

FieldValues fieldValues(const BemSolver& solver, double omega, const std::vector<Vec3>& points,
                        const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& vn) {
  const PanelMesh& m = solver.panels();
  const std::size_t n = m.count(), np = points.size();
  if (std::size_t(phi.rows()) != n || std::size_t(vn.rows()) != n || phi.cols() != vn.cols())
    throw Error("bem: field values: phi and vn must be N x C with N the panel count");
  const double K = omega * omega / solver.options().gravity, depth = solver.options().depth;
  // Finite depth: the Green function's table of this frequency, once for all points.
  std::optional<FiniteDepthGreenFunction> finite;
  if (std::isfinite(depth)) finite.emplace(K, depth);
  const Eigen::Index nc = phi.cols();
  FieldValues out;
  out.potential = Eigen::MatrixXcd::Zero(Eigen::Index(np), nc);
  out.velocity.assign(std::size_t(nc), Eigen::MatrixXcd::Zero(Eigen::Index(np), 3));
  // Per point: rows of coefficients (potential, then the three velocity components) of phi_j and
  // of vn_j, applied to all columns at once.
#pragma omp parallel for schedule(dynamic, 4)
  for (long p = 0; p < long(np); ++p) {
    const Vec3& x = points[std::size_t(p)];
    Eigen::Matrix<Complex, 4, Eigen::Dynamic> dip(4, Eigen::Index(n)), src(4, Eigen::Index(n));
    for (std::size_t j = 0; j < n; ++j) {
      Eigen::Matrix<Complex, 4, 1> a = Eigen::Matrix<Complex, 4, 1>::Zero(), b = a;
      forEachQuadraturePoint(m, j, x, [&](const Vec3& xi, double w) {
        const Kernels k = finite ? kernelsFiniteDepth(x, xi, m.normal[j], *finite) : kernels(x, xi, m.normal[j], K);
        a[0] += w * k.dgdn;
        a.tail<3>() += w * k.grad_dgdn;
        b[0] += w * k.g;
        b.tail<3>() += w * k.grad_g;
      });
      dip.col(Eigen::Index(j)) = a;
      src.col(Eigen::Index(j)) = b;
    }
    // 4 pi phi(x) = sum_j (phi_j dG/dn_j - vn_j G_j) (docs/theory-bem.md, eq. (8.1)).
    const Eigen::Matrix<Complex, 4, Eigen::Dynamic> f = (dip * phi - src * vn) / (4.0 * kPi);
    out.potential.row(p) = f.row(0);
    for (Eigen::Index c = 0; c < nc; ++c) out.velocity[std::size_t(c)].row(p) = f.col(c).tail<3>().transpose();
  }
  return out;
}

MiddleFieldDrift::MiddleFieldDrift(const BemSolver& solver, const ControlSurfaceDef& def) : solver_(&solver) {
  const PanelMesh& m = solver.panels();
  const double sea_depth = solver.options().depth;  // infinite, or the bed at z = -h
  const Vec3 c = solver.options().reference_point;
  double r_max = 0.0, draft = 0.0;
  for (const auto& tri : m.vertices)
    for (const Vec3& v : tri) {
      r_max = std::max(r_max, std::hypot(v.x() - c.x(), v.y() - c.y()));
      draft = std::max(draft, -v.z());
    }
  radius_ = def.radius > 0.0 ? def.radius : 1.5 * r_max;
  // In finite depth the side reaches at most the bed. There the disc is the bed itself, where
  // u . n = 0 and n_h = 0: it carries no horizontal momentum or yaw moment and is left out (the
  // control surface may then stop at the bed even when the hull stands on it).
  depth_ = def.depth > 0.0 ? def.depth : std::min(draft + (radius_ - r_max), sea_depth);
  const bool to_bed = std::isfinite(sea_depth) && depth_ >= sea_depth * (1.0 - 1e-12);
  if (!(radius_ > r_max) || !(depth_ > draft || to_bed) || depth_ > sea_depth * (1.0 + 1e-12) || def.azimuthal < 8 ||
      def.vertical < 2 || def.radial < 2) {
    std::ostringstream s;
    s << "bem: middle-field drift: the control surface (radius " << radius_ << " m, depth " << depth_
      << " m, " << def.azimuthal << " x " << def.vertical << " x " << def.radial
      << " points) must enclose the hull (largest horizontal distance from the reference point " << r_max
      << " m, draft " << draft << " m) within the water (depth " << sea_depth << " m) with at least 8 x 2 x 2 points";
    throw Error(s.str());
  }
  if (to_bed) depth_ = sea_depth;
  const detail::GaussRule gz = detail::gaussLegendre(def.vertical), gr = detail::gaussLegendre(def.radial);
  const double dtheta = 2.0 * kPi / def.azimuthal;
  for (int t = 0; t < def.azimuthal; ++t) {
    const double th = (t + 0.5) * dtheta, ct = std::cos(th), st = std::sin(th);
    // Side r = R_c: n = e_r, dS = R_c dtheta dz, z = -D (1 - s) / 2 for the Gauss node s.
    for (int q = 0; q < def.vertical; ++q) {
      points_.push_back(Vec3(c.x() + radius_ * ct, c.y() + radius_ * st, -0.5 * depth_ * (1.0 - gz.x[q])));
      normals_.push_back(Vec3(ct, st, 0.0));
      weights_.push_back(radius_ * dtheta * 0.5 * depth_ * gz.w[q]);
    }
    // Disc z = -D: n = -e_z, dS = r dr dtheta (none on the bed).
    for (int q = 0; q < (to_bed ? 0 : def.radial); ++q) {
      const double r = 0.5 * radius_ * (1.0 + gr.x[q]);
      points_.push_back(Vec3(c.x() + r * ct, c.y() + r * st, -depth_));
      normals_.push_back(Vec3(0.0, 0.0, -1.0));
      weights_.push_back(r * dtheta * 0.5 * radius_ * gr.w[q]);
    }
  }
  surface_count_ = points_.size();
  for (int t = 0; t < def.azimuthal; ++t) {
    const double th = (t + 0.5) * dtheta;
    points_.push_back(Vec3(c.x() + radius_ * std::cos(th), c.y() + radius_ * std::sin(th), 0.0));
    normals_.push_back(Vec3(std::cos(th), std::sin(th), 0.0));
    weights_.push_back(radius_ * dtheta);
  }
}

MiddleFieldDrift::Field MiddleFieldDrift::field(const FrequencyResult& r) const {
  const std::size_t nh = r.headings.size(), n = solver_->panels().count();
  const double w = r.omega;
  // Columns: the 6 radiation modes (per unit velocity) and the diffraction of each heading.
  Eigen::MatrixXcd phi(Eigen::Index(n), Eigen::Index(6 + nh)), vn(Eigen::Index(n), Eigen::Index(6 + nh));
  phi.leftCols(6) = r.radiation_potential;
  vn.leftCols(6) = solver_->generalisedNormals().cast<Complex>();
  for (std::size_t h = 0; h < nh; ++h) {
    phi.col(Eigen::Index(6 + h)) = r.diffraction_potential.col(Eigen::Index(h));
    vn.col(Eigen::Index(6 + h)) = -solver_->incidentNormalVelocity(w, r.headings[h]);
  }
  return {w, r.headings, fieldValues(*solver_, w, points_, phi, vn)};
}

std::vector<Vec3> MiddleFieldDrift::drift(const Field& field, const std::vector<CVec6>& xi) const {
  const std::size_t nh = field.headings.size();
  if (xi.size() != nh) throw Error("bem: middle-field drift: one motion vector per heading is needed");
  const BemOptions& o = solver_->options();
  const double w = field.omega, rho = o.density, g = o.gravity;
  const double k = std::isfinite(o.depth) ? solveDispersion(w, o.depth, g) : w * w / g;  // the incident wavenumber
  const Vec3 ref = o.reference_point;
  const FieldValues& f = field.values;
  std::vector<Vec3> out(nh, Vec3::Zero());
  for (std::size_t h = 0; h < nh; ++h) {
    // Disturbance: diffraction plus radiation at the body velocities u = -i w xi.
    const CVec6 u = Complex(0.0, -w) * xi[h];
    Eigen::MatrixXcd vel = f.velocity[6 + h];
    Eigen::VectorXcd pot = f.potential.col(Eigen::Index(6 + h));
    for (int j = 0; j < 6; ++j) {
      vel += u[j] * f.velocity[std::size_t(j)];
      pot += u[j] * f.potential.col(j);
    }
    Vec3 sum = Vec3::Zero();
    for (std::size_t p = 0; p < points_.size(); ++p) {
      const Vec3& x = points_[p];
      const Vec3& nn = normals_[p];
      Complex phi_i;
      CVec3 u_i;
      incident(x, w, k, o.depth, g, field.headings[h], phi_i, u_i);
      const CVec3 u_d = vel.row(Eigen::Index(p)).transpose();
      const double rx = x.x() - ref.x(), ry = x.y() - ref.y();
      const double r_cross_n = rx * nn.y() - ry * nn.x();
      // The incident wave alone carries no net mean momentum into a closed surface: its own
      // flux (which integrates to zero) is subtracted point by point, leaving I-d, d-I and d-d.
      auto flux = [&](const CVec3& a) {
        Vec3 q;
        if (p < surface_count_) {
          // mean(u (u . n)) - 1/2 mean(|u|^2) n, and its moment (r x .)_z.
          const Complex un_conj = a.dot(nn.cast<Complex>());  // Eigen's dot conjugates a: conj(u . n)
          const double u2 = a.squaredNorm();
          const Complex r_cross_u = rx * a[1] - ry * a[0];
          q.x() = 0.5 * (a[0] * un_conj).real() - 0.25 * u2 * nn.x();
          q.y() = 0.5 * (a[1] * un_conj).real() - 0.25 * u2 * nn.y();
          q.z() = 0.5 * (r_cross_u * un_conj).real() - 0.25 * u2 * r_cross_n;
          return Vec3(rho * q);
        }
        return q;
      };
      if (p < surface_count_) {
        sum -= weights_[p] * (flux(u_i + u_d) - flux(u_i));
      } else {
        // Waterline of S_C: -1/2 rho g mean(zeta^2) n, zeta = (i w / g) phi at z = 0.
        const double z2 = std::norm(Complex(0.0, w / g) * (phi_i + pot[Eigen::Index(p)])) -
                          std::norm(Complex(0.0, w / g) * phi_i);
        const double a = -0.25 * rho * g * z2 * weights_[p];
        sum += a * Vec3(nn.x(), nn.y(), r_cross_n);
      }
    }
    out[h] = sum;
  }
  return out;
}

}  // namespace bhydro::bem
