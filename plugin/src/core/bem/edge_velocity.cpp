// Velocity and second-order quadrature on the panels next to a sharp convex edge
// (bem_edge_velocity.h; docs/theory-bem.md, sec. 8.2, "Sharp edges").
#include "bhydro/bem_edge_velocity.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace bhydro::bem {
namespace {

// A sharp convex edge segment of the hull and its corner exponent lambda = pi / alpha.
struct SharpSegment {
  Vec3 a, b;
  double lambda;
};

// Distance of x from the segment [a, b].
double distanceFromSegment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (x - a - s * ab).norm();
}

// 3-point Gauss-Legendre rule on [-1, 1] (A&S 25.4.30): exact to degree 5 in u = r^(1/3), which
// covers r^(-2/3), r^(-1/3) and 1 times a width linear in r (degrees 3, 4 and 5 in u), i.e.
// |a r^(-1/3) + b|^2 over the panel.
constexpr int kGaussPoints = 3;
constexpr double kGaussNode[kGaussPoints] = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr double kGaussWeight[kGaussPoints] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};

}  // namespace

EdgeVelocity::EdgeVelocity(const PanelMesh& panels, const std::vector<std::array<std::size_t, 3>>& tri,
                           const std::vector<std::vector<std::size_t>>& at_vertex, double max_normal_angle) {
  const std::size_t n = panels.count();
  const double cos_max = std::cos(max_normal_angle);
  edge_panel_.assign(n, 0);
  // Sharp convex edges: a side shared by two panels whose normals differ by more than the
  // threshold, each panel behind the other's plane (convex: the fluid angle exceeds pi).
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> sides;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = tri[i][std::size_t(k)], b = tri[i][std::size_t((k + 1) % 3)];
      sides[{std::min(a, b), std::max(a, b)}].push_back(i);
    }
  std::vector<SharpSegment> sharp;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> sharp_side;
  std::vector<std::vector<std::size_t>> sharp_at_vertex(at_vertex.size());
  for (const auto& [key, owners] : sides) {
    if (owners.size() != 2) continue;
    const std::size_t i = owners[0], k = owners[1];
    const double c = panels.normal[i].dot(panels.normal[k]);
    if (c >= cos_max) continue;
    const bool convex = (panels.centroid[k] - panels.centroid[i]).dot(panels.normal[i]) < 0 &&
                        (panels.centroid[i] - panels.centroid[k]).dot(panels.normal[k]) < 0;
    if (!convex) continue;
    // Find the side's positions from panel i's vertices.
    Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();
    for (int m = 0; m < 3; ++m) {
      if (tri[i][std::size_t(m)] == key.first) pa = panels.vertices[i][m];
      if (tri[i][std::size_t(m)] == key.second) pb = panels.vertices[i][m];
    }
    // Fluid angle alpha = pi + (angle between the normals); phi ~ r^(pi / alpha).
    const double alpha = kPi + std::acos(std::clamp(c, -1.0, 1.0));
    sharp_side[key] = sharp.size();
    sharp_at_vertex[key.first].push_back(sharp.size());
    sharp_at_vertex[key.second].push_back(sharp.size());
    sharp.push_back({pa, pb, kPi / alpha});
  }
  if (sharp.empty()) return;

  for (std::size_t i = 0; i < n; ++i) {
    // The edge the panel touches: one of its sides, else the line through one of its vertices
    // along the mean direction of the sharp segments meeting there.
    Vec3 p0 = Vec3::Zero(), dir = Vec3::Zero();
    double lambda = 0.0;
    bool found = false;
    for (int k = 0; k < 3 && !found; ++k) {
      const std::size_t a = tri[i][std::size_t(k)], b = tri[i][std::size_t((k + 1) % 3)];
      const auto it = sharp_side.find({std::min(a, b), std::max(a, b)});
      if (it == sharp_side.end()) continue;
      const SharpSegment& s = sharp[it->second];
      p0 = s.a;
      dir = (s.b - s.a).normalized();
      lambda = s.lambda;
      found = true;
    }
    for (int k = 0; k < 3 && !found; ++k) {
      const std::size_t v = tri[i][std::size_t(k)];
      if (sharp_at_vertex[v].empty()) continue;
      Vec3 d = Vec3::Zero();
      double l = 0.0;
      for (std::size_t s : sharp_at_vertex[v]) {
        Vec3 e = (sharp[s].b - sharp[s].a).normalized();
        if (d.squaredNorm() > 0 && e.dot(d) < 0) e = -e;
        d += e;
        l += sharp[s].lambda;
      }
      if (!(d.norm() > 1e-12)) continue;
      p0 = panels.vertices[i][k];
      dir = d.normalized();
      lambda = l / double(sharp_at_vertex[v].size());
      found = true;
    }
    if (!found) continue;
    const Vec3& ni = panels.normal[i];
    const Vec3& xi = panels.centroid[i];
    Vec3 t = dir - dir.dot(ni) * ni;
    if (!(t.norm() > 1e-6)) continue;  // edge normal to the panel: not a side of its face
    t.normalize();
    Vec3 m = ni.cross(t);
    if ((xi - p0).dot(m) < 0) m = -m;
    // Stencil as PanelGradient's: panels on the same face sharing a vertex with panel i.
    std::vector<std::size_t> nb;
    for (std::size_t v : tri[i])
      for (std::size_t j : at_vertex[v])
        if (j != i && panels.normal[j].dot(ni) >= cos_max) nb.push_back(j);
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    // r: the distance from the nearest sharp segment met by the stencil's vertices (not from
    // the line of panel i's segment: on a polygonal bilge the neighbouring columns' centroids
    // are off that line by the polygon's turn, more than their height above the edge).
    std::vector<std::size_t> near_segments;
    for (std::size_t v : tri[i]) near_segments.insert(near_segments.end(), sharp_at_vertex[v].begin(), sharp_at_vertex[v].end());
    for (std::size_t j : nb)
      for (std::size_t v : tri[j]) near_segments.insert(near_segments.end(), sharp_at_vertex[v].begin(), sharp_at_vertex[v].end());
    std::sort(near_segments.begin(), near_segments.end());
    near_segments.erase(std::unique(near_segments.begin(), near_segments.end()), near_segments.end());
    auto distanceFromEdge = [&](const Vec3& x) {
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t sg : near_segments) d = std::min(d, distanceFromSegment(x, sharp[sg].a, sharp[sg].b));
      return d;
    };
    const Eigen::Index rows = Eigen::Index(nb.size());
    const int unknowns = rows >= 5 ? 4 : 3;
    if (rows < unknowns) continue;
    const double ri = distanceFromEdge(xi);
    // Rows sqrt(w_j) [a, r^lambda - r_i^lambda, r - r_i, a^2 / 2], w_j = 1 / |d_j|^2 (PanelGradient's weights).
    Eigen::MatrixXd A(rows, unknowns);
    Eigen::VectorXd sw(rows);
    for (Eigen::Index r = 0; r < rows; ++r) {
      const Vec3& xj = panels.centroid[nb[std::size_t(r)]];
      const Vec3 d = xj - xi;
      const double a = d.dot(t), rj = distanceFromEdge(xj);
      sw[r] = 1.0 / std::sqrt(std::max((d - d.dot(ni) * ni).squaredNorm(), 1e-300));
      A(r, 0) = sw[r] * a;
      A(r, 1) = sw[r] * (std::pow(rj, lambda) - std::pow(ri, lambda));
      A(r, 2) = sw[r] * (rj - ri);
      if (unknowns == 4) A(r, 3) = sw[r] * 0.5 * a * a;
    }
    Eigen::VectorXd scale = A.colwise().norm().transpose();
    bool ok = true;
    for (int c = 0; c < unknowns; ++c) {
      if (!(scale[c] > 0)) ok = false;
      else A.col(c) /= scale[c];
    }
    if (!ok) continue;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd s = svd.singularValues();
    if (s[unknowns - 1] < 1e-3 * s[0]) continue;  // the stencil does not see across the panel
    Eigen::MatrixXd pinv = svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
    for (int c = 0; c < unknowns; ++c) pinv.row(c) /= scale[c];
    for (Eigen::Index r = 0; r < rows; ++r) pinv.col(r) *= sw[r];

    // Quadrature: r linear over the triangle from its vertex values (0 on the edge), the level
    // sets r = const segments across it; pieces between the sorted vertex values, Gauss in
    // u = r^(1/3) on each, the point at the level segment's midpoint, weight = its length dr.
    std::array<std::pair<double, Vec3>, 3> v;
    for (int k = 0; k < 3; ++k) {
      const double r = distanceFromEdge(panels.vertices[i][k]);
      v[std::size_t(k)] = {r < 1e-9 * panels.size[i] ? 0.0 : r, panels.vertices[i][k]};
    }
    std::sort(v.begin(), v.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    const double r0 = v[0].first, r1 = v[1].first, r2 = v[2].first;
    if (!(r2 > r0)) continue;
    auto along = [](const std::pair<double, Vec3>& p, const std::pair<double, Vec3>& q, double r) {
      return Vec3(p.second + (q.second - p.second) * ((r - p.first) / (q.first - p.first)));
    };
    const std::size_t first_point = points_.size();
    double sum = 0.0;
    const double piece[3] = {r0, r1, r2};
    for (int pc = 0; pc < 2; ++pc) {
      const double ra = piece[pc], rb = piece[pc + 1];
      if (!(rb - ra > 1e-12 * panels.size[i])) continue;
      const double ua = std::cbrt(ra), ub = std::cbrt(rb);
      for (int g = 0; g < kGaussPoints; ++g) {
        const double u = 0.5 * (ua + ub) + 0.5 * (ub - ua) * kGaussNode[g];
        const double r = u * u * u;
        const Vec3 p02 = along(v[0], v[2], r);
        const Vec3 other = pc == 0 ? along(v[0], v[1], r) : along(v[1], v[2], r);
        const double w = 0.5 * (ub - ua) * kGaussWeight[g] * 3.0 * u * u * (p02 - other).norm();
        const Vec3 x = 0.5 * (p02 + other);
        points_.push_back({i, x, ni, w});
        sum += w;
        // v(x) = V_i n_i + sum_j (phi_j - phi_i - V_i dn_j) [(pinv_0j + a pinv_3j) t + (lambda r^(lambda-1) pinv_1j + pinv_2j) m].
        const double a = (x - xi).dot(t);
        const double dsing = lambda * std::pow(r, lambda - 1.0);
        std::vector<Term> terms;
        for (Eigen::Index rr = 0; rr < rows; ++rr) {
          const std::size_t j = nb[std::size_t(rr)];
          const double ct = pinv(0, rr) + (unknowns == 4 ? a * pinv(3, rr) : 0.0);
          const double cm = dsing * pinv(1, rr) + pinv(2, rr);
          terms.push_back({j, ct * t + cm * m, (panels.centroid[j] - xi).dot(ni)});
        }
        stencil_.push_back(std::move(terms));
      }
    }
    // The weights are length dr, which is the area element divided by |grad r| (constant over
    // the triangle): scaled to the panel's area.
    for (std::size_t q = first_point; q < points_.size(); ++q) points_[q].weight *= panels.area[i] / sum;
    edge_panel_[i] = 1;
  }
}

std::size_t EdgeVelocity::edgePanelCount() const {
  return std::size_t(std::count(edge_panel_.begin(), edge_panel_.end(), char(1)));
}

std::vector<Eigen::MatrixXcd> EdgeVelocity::velocity(const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& vn) const {
  const Eigen::Index cols = phi.cols();
  std::vector<Eigen::MatrixXcd> out(std::size_t(cols), Eigen::MatrixXcd::Zero(Eigen::Index(points_.size()), 3));
  for (Eigen::Index k = 0; k < cols; ++k) {
    Eigen::MatrixXcd& v = out[std::size_t(k)];
    for (std::size_t q = 0; q < points_.size(); ++q) {
      const Eigen::Index i = Eigen::Index(points_[q].panel);
      const Complex pi = phi(i, k), vi = vn(i, k);
      Eigen::Vector3cd g = vi * points_[q].normal.cast<Complex>();
      for (const Term& t : stencil_[q]) g += (phi(Eigen::Index(t.panel), k) - pi - vi * t.dn) * t.c.cast<Complex>();
      v.row(Eigen::Index(q)) = g.transpose();
    }
  }
  return out;
}

}  // namespace bhydro::bem
