#include "bhydro/wetted_surface.h"

#include <cmath>
#include <map>

#include "../waves/wave_kernels.h"
#include "bhydro/error.h"

namespace bhydro {

struct WettedSurfaceIntegrator::CarriedSample {
  detail::CarriedWaveSample state;
  // The crossing search (prepare()): z of the open estimates, the pressure where one is on the
  // surface, and which crossings have their pressure from the search already.
  std::vector<double> qz, qp;
  std::vector<char> has_pressure;
  // The Hermite start: the elevation's gradient at the vertices (where needed: the ends of cut
  // edges), and which those are.
  std::vector<double> grad_x, grad_y, qgx, qgy;
  std::vector<char> needed;
};

namespace {

// The root in [0, 1] of the cubic Hermite interpolant of g along an edge (s in [0, 1]) from its
// end values g0, g1 (opposite signs) and slopes d0, d1 (Burden & Faires, Numerical Analysis,
// sec. 3.5):  H(s) = g0 + d0 s + (3 (g1 - g0) - 2 d0 - d1) s^2 + (2 (g0 - g1) + d0 + d1) s^3.
// Newton's method from the secant root, kept inside the bracket by bisection (any root of H in
// the bracket will do: the search that follows narrows the bracket on the true g).
double hermiteRoot(double g0, double g1, double d0, double d1) {
  const double c2 = 3.0 * (g1 - g0) - 2.0 * d0 - d1, c3 = 2.0 * (g0 - g1) + d0 + d1;
  double lo = 0.0, hi = 1.0;  // H(lo) has the sign of g0, H(hi) that of g1
  double s = g0 / (g0 - g1);
  for (int it = 0; it < 30; ++it) {
    const double h = g0 + s * (d0 + s * (c2 + s * c3));
    if (h == 0.0) return s;
    if ((h > 0.0) == (g0 > 0.0)) lo = s;
    else hi = s;
    const double dh = d0 + s * (2.0 * c2 + 3.0 * s * c3);
    double next = s - h / dh;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) <= 1e-13) return next;
    s = next;
  }
  return s;
}

}  // namespace

WettedSurfaceIntegrator::CarriedPhasesOwner::CarriedPhasesOwner() = default;
WettedSurfaceIntegrator::CarriedPhasesOwner::~CarriedPhasesOwner() = default;
WettedSurfaceIntegrator::CarriedPhasesOwner::CarriedPhasesOwner(const CarriedPhasesOwner&) {}
WettedSurfaceIntegrator::CarriedPhasesOwner& WettedSurfaceIntegrator::CarriedPhasesOwner::operator=(
    const CarriedPhasesOwner&) {
  sample.reset();
  return *this;
}
WettedSurfaceIntegrator::CarriedPhasesOwner::CarriedPhasesOwner(CarriedPhasesOwner&&) noexcept = default;
WettedSurfaceIntegrator::CarriedPhasesOwner& WettedSurfaceIntegrator::CarriedPhasesOwner::operator=(
    CarriedPhasesOwner&&) noexcept = default;

WettedSurfaceIntegrator::WettedSurfaceIntegrator(TriangleMesh hull) : hull_(std::move(hull)) {
  if (hull_.triangles.empty()) throw Error("mesh '" + hull_.name + "' has no triangles to integrate over");
  std::map<std::pair<int, int>, int> index;
  triangle_edges_.resize(hull_.triangles.size());
  for (std::size_t t = 0; t < hull_.triangles.size(); ++t) {
    for (int e = 0; e < 3; ++e) {
      const int a = hull_.triangles[t][e], b = hull_.triangles[t][(e + 1) % 3];
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = index.find(key);
      if (it == index.end()) {
        it = index.emplace(key, static_cast<int>(edges_.size())).first;
        edges_.push_back({key.first, key.second});
      }
      triangle_edges_[t][e] = it->second;
    }
  }
  const std::size_t n = hull_.vertices.size();
  world_.resize(n);
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  eta_.resize(n);
  p_.resize(n);
  depth_below_surface_.resize(n);
  edge_crossing_.assign(edges_.size(), -1);
}

void WettedSurfaceIntegrator::prepare(const Pose& pose, const WaveField& waves, double t,
                                      const WettedSurfaceOptions& options, WettedSurfaceStats* stats) {
  const std::size_t n = hull_.vertices.size();
  const Mat3 R = pose.orientation.normalized().toRotationMatrix();
  for (std::size_t i = 0; i < n; ++i) {
    world_[i] = pose.position + R * hull_.vertices[i];
    x_[i] = world_[i].x();
    y_[i] = world_[i].y();
    z_[i] = world_[i].z();
  }
  if (!carried_.sample) carried_.sample = std::make_unique<CarriedSample>();
  CarriedSample& scratch = *carried_.sample;
  const bool calm = waves.isCalm();
  // The lattice (WettedSurfaceOptions::wave_sampling) stands in for every exact evaluation below:
  // no carried phases, no Hermite start, no pressure from the search.
  const bool lattice = options.wave_sampling == WaveSampling::kLattice && WaveLattice::supports(waves);
  const bool carry = options.carry_phases && !calm && !lattice;
  const bool hermite = detail::substepLevers().hermite_crossing_start && !calm && !lattice;
  bool gradients_everywhere = false;  // the Hermite start's slopes at every vertex already
  if (hermite) {
    scratch.grad_x.resize(n);
    scratch.grad_y.resize(n);
  }
  if (lattice) {
    lattice_.build(waves, t, options.lattice, x_.data(), y_.data(), z_.data(), n, options.terms, eta_.data(),
                   p_.data());
  } else if (carry) {
    detail::sampleCarried(waves, x_.data(), y_.data(), z_.data(), n, t, options.terms, eta_.data(), p_.data(),
                          scratch.state);
  } else if (hermite) {
    gradients_everywhere = detail::kernelSampleWithGradients(
        detail::cachedInput(waves, t, scratch.state), x_.data(), y_.data(), z_.data(), n, t, options.terms,
        eta_.data(), p_.data(), scratch.grad_x.data(), scratch.grad_y.data());
    if (!gradients_everywhere) waves.sample(x_.data(), y_.data(), z_.data(), n, t, options.terms, eta_.data(), p_.data());
  } else {
    waves.sample(x_.data(), y_.data(), z_.data(), n, t, options.terms, eta_.data(), p_.data());
  }
  for (std::size_t i = 0; i < n; ++i) depth_below_surface_[i] = z_[i] - eta_[i];
  int evaluations = static_cast<int>(n);
  // The points of `list` into the batch arrays qx_, qy_ (and scratch.qz from zs, if given).
  auto gather = [&](const std::vector<std::size_t>& list, const std::vector<double>& xs, const std::vector<double>& ys,
                    const std::vector<double>* zs) {
    qx_.resize(list.size());
    qy_.resize(list.size());
    qeta_.resize(list.size());
    scratch.qz.resize(list.size());
    scratch.qp.resize(list.size());
    for (std::size_t k = 0; k < list.size(); ++k) {
      qx_[k] = xs[list[k]];
      qy_[k] = ys[list[k]];
      if (zs) scratch.qz[k] = (*zs)[list[k]];
    }
  };

  // Edge crossings, one per cut edge, shared by its two triangles so the wetted surface stays
  // watertight. Solve g(s) = z(s) - eta(x(s), y(s), t) = 0 on each straight cut edge, s in
  // [0, 1], by the Illinois variant of regular falsi (Dowell & Jarratt 1971), all cut edges
  // together so that each iteration is one batch evaluation of the wave field.
  crossing_point_.clear();
  cx_.clear();
  cy_.clear();
  cz_.clear();
  ceta_.clear();
  cut_edges_.clear();
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const int a = edges_[e][0], b = edges_[e][1];
    const double ga = depth_below_surface_[a], gb = depth_below_surface_[b];
    if ((ga <= 0.0) == (gb <= 0.0)) {
      edge_crossing_[e] = -1;
      continue;
    }
    edge_crossing_[e] = static_cast<int>(cut_edges_.size());
    CutEdge c;
    c.a = a;
    c.b = b;
    c.g0 = ga;
    c.g1 = gb;
    c.s = ga / (ga - gb);
    cut_edges_.push_back(c);
  }
  const std::size_t nc = cut_edges_.size();
  // The crossing search's start on each cut edge: the root of the cubic Hermite interpolant of
  // g(s) = z(s) - eta(x(s), y(s)) from g and dg/ds = dz - grad eta . (dx, dy) at the two vertices
  // (substepLevers().hermite_crossing_start). Its error is O(h^4 max |d^4 eta / ds^4|) against the
  // secant root's O(h^2 max |eta''|) (h the edge length): for 0.2 m edges in a sea of a few
  // metres' wavelength most starts are on the surface to the micron tolerance. The gradients come
  // from the phases just evaluated at the vertices (carried or every vertex's), or, on other kernel
  // paths, from an evaluation at the cut edges' vertices.
  if (hermite && nc > 0) {
    if (!gradients_everywhere) {
      scratch.needed.assign(n, 0);
      for (const CutEdge& c : cut_edges_) scratch.needed[c.a] = scratch.needed[c.b] = 1;
      const detail::WaveKernelInput in = detail::cachedInput(waves, t, scratch.state);
      const bool from_carried = carry && detail::carriedGradients(in, scratch.state.phases, scratch.needed.data(), n,
                                                                  scratch.grad_x.data(), scratch.grad_y.data());
      if (!from_carried) {
        std::vector<std::size_t>& list = open_edges_;
        list.clear();
        for (std::size_t i = 0; i < n; ++i)
          if (scratch.needed[i]) list.push_back(i);
        gather(list, x_, y_, nullptr);
        scratch.qgx.resize(list.size());
        scratch.qgy.resize(list.size());
        detail::kernelGradients(in, qx_.data(), qy_.data(), list.size(), t, scratch.qgx.data(), scratch.qgy.data(),
                                scratch.state.scratch.data());
        for (std::size_t k = 0; k < list.size(); ++k) {
          scratch.grad_x[list[k]] = scratch.qgx[k];
          scratch.grad_y[list[k]] = scratch.qgy[k];
        }
      }
    }
    for (CutEdge& c : cut_edges_) {
      const Vec3 d = world_[c.b] - world_[c.a];
      const double slope_a = d.z() - (scratch.grad_x[c.a] * d.x() + scratch.grad_y[c.a] * d.y());
      const double slope_b = d.z() - (scratch.grad_x[c.b] * d.x() + scratch.grad_y[c.b] * d.y());
      c.s = hermiteRoot(c.g0, c.g1, slope_a, slope_b);
    }
  }
  cx_.resize(nc);
  cy_.resize(nc);
  cz_.resize(nc);
  ceta_.assign(nc, 0.0);
  crossing_point_.resize(nc);
  auto place = [&](std::size_t i) {
    const CutEdge& c = cut_edges_[i];
    const Vec3 p = world_[c.a] + c.s * (world_[c.b] - world_[c.a]);
    crossing_point_[i] = p;
    cx_[i] = p.x();
    cy_[i] = p.y();
    cz_[i] = p.z();
  };
  for (std::size_t i = 0; i < nc; ++i) place(i);
  crossing_pressure_.resize(nc);
  scratch.has_pressure.assign(nc, 0);
  if (!waves.isCalm()) {
    // Calm water: the first regula falsi step is exact (the surface is a plane).
    // Each pass of the search evaluates the phases at the open estimates; where an estimate is
    // on the surface to the tolerance the same pass gives its pressure (kernelSampleOnSurface),
    // so a crossing is not evaluated again for it.
    const bool pressure_from_search = detail::substepLevers().crossing_pressure_from_search;
    // The lattice interpolates every elevation: the exact kernels' per-component constants (1.6 %
    // of a fleet substep when taken anyway, docs/performance.md) are not needed then.
    const detail::WaveKernelInput in = lattice ? detail::WaveKernelInput{} : detail::cachedInput(waves, t, scratch.state);
    std::vector<std::size_t>& open = open_edges_;
    open.resize(nc);
    for (std::size_t i = 0; i < nc; ++i) open[i] = i;
    for (int it = 0; it < options.max_crossing_iterations && !open.empty(); ++it) {
      // Evaluate eta at the current estimates of the edges still open.
      gather(open, cx_, cy_, &cz_);
      const bool with_pressure =
          pressure_from_search && !lattice &&
          detail::kernelSampleOnSurface(in, qx_.data(), qy_.data(), scratch.qz.data(), open.size(), t, options.terms,
                                        options.crossing_tolerance, qeta_.data(), scratch.qp.data());
      if (lattice) lattice_.elevations(qx_.data(), qy_.data(), open.size(), qeta_.data());
      else if (!with_pressure) waves.elevations(qx_.data(), qy_.data(), open.size(), t, qeta_.data());
      evaluations += static_cast<int>(open.size());
      std::size_t still_open = 0;
      for (std::size_t k = 0; k < open.size(); ++k) {
        const std::size_t i = open[k];
        CutEdge& c = cut_edges_[i];
        ceta_[i] = qeta_[k];
        const double g = cz_[i] - qeta_[k];
        if (std::abs(g) <= options.crossing_tolerance) {
          if (with_pressure) {
            crossing_pressure_[i] = scratch.qp[k];
            scratch.has_pressure[i] = 1;
          }
          continue;
        }
        if ((g > 0.0) == (c.g1 > 0.0)) {
          c.s1 = c.s;
          c.g1 = g;
          if (c.side == 1) c.g0 *= 0.5;
          c.side = 1;
        } else {
          c.s0 = c.s;
          c.g0 = g;
          if (c.side == -1) c.g1 *= 0.5;
          c.side = -1;
        }
        c.s = c.s0 - c.g0 * (c.s1 - c.s0) / (c.g1 - c.g0);
        place(i);
        open[still_open++] = i;
      }
      open.resize(still_open);
    }
  }
  // The pressure is taken on the wave surface itself (the crossing is there to the tolerance),
  // at the crossings whose search did not give it: all of them in calm water or with the lever
  // off, those still open after max_crossing_iterations otherwise.
  for (std::size_t i = 0; i < nc; ++i) cz_[i] = std::min(cz_[i], ceta_[i]);
  std::vector<std::size_t>& rest = open_edges_;
  rest.clear();
  for (std::size_t i = 0; i < nc; ++i)
    if (!scratch.has_pressure[i]) rest.push_back(i);
  if (!rest.empty()) {
    gather(rest, cx_, cy_, &cz_);
    if (lattice)
      lattice_.sample(qx_.data(), qy_.data(), scratch.qz.data(), rest.size(), options.terms, qeta_.data(),
                      scratch.qp.data());
    else
      waves.sample(qx_.data(), qy_.data(), scratch.qz.data(), rest.size(), t, options.terms, qeta_.data(),
                   scratch.qp.data());
    for (std::size_t k = 0; k < rest.size(); ++k) {
      ceta_[rest[k]] = qeta_[k];
      crossing_pressure_[rest[k]] = scratch.qp[k];
    }
    evaluations += static_cast<int>(rest.size());
  }
  if (stats) stats->wave_evaluations = evaluations;
}

bool WettedSurfaceIntegrator::wetPolygon(std::size_t tri, WetPolygon& out) const {
  // Sutherland-Hodgman clip of the triangle against the wave surface, keeping orientation.
  const auto& t = hull_.triangles[tri];
  out.count = 0;
  out.crossings = 0;
  for (int e = 0; e < 3; ++e) {
    const int i = t[e], j = t[(e + 1) % 3];
    const bool wi = depth_below_surface_[i] <= 0.0, wj = depth_below_surface_[j] <= 0.0;
    if (wi) {
      out.p[out.count] = world_[i];
      out.pressure[out.count] = p_[i];
      out.source[out.count] = i;
      ++out.count;
    }
    if (wi != wj) {
      const int c = edge_crossing_[triangle_edges_[tri][e]];
      out.p[out.count] = crossing_point_[c];
      out.pressure[out.count] = crossing_pressure_[c];
      out.source[out.count] = -(c + 1);
      ++out.count;
      ++out.crossings;
    }
  }
  return out.count >= 3;
}

Wrench WettedSurfaceIntegrator::integrate(const Pose& pose, const WaveField& waves, double t,
                                          const WettedSurfaceOptions& options, WettedSurfaceStats* stats) {
  WettedSurfaceStats local;
  prepare(pose, waves, t, options, &local);
  Wrench w;
  const Vec3& o = pose.position;
  if (options.record_waterline) waterline_.clear();
  if (options.record_triangle_pressure) triangle_pressure_.assign(hull_.triangles.size(), 0.0);
  // Areas (a square root per piece) only when someone reads them.
  const bool want_areas = stats != nullptr || options.record_triangle_pressure;
  WetPolygon poly;
  for (std::size_t tri = 0; tri < hull_.triangles.size(); ++tri) {
    if (!wetPolygon(tri, poly)) continue;
    const bool cut = poly.crossings > 0;
    if (cut) ++local.cut_triangles;
    else ++local.wet_triangles;
    double area_sum = 0.0, pressure_area = 0.0;
    // Fan of flat triangles with linearly interpolated pressure; the quadrature is exact for a
    // pressure linear over each piece:  int p dA = A (p1 + p2 + p3) / 3,
    // int p r dA = A/12 (sum p_i r_i + (sum p_i)(sum r_i))  (from int l_i l_j dA = A (1 + d_ij) / 12).
    for (int k = 1; k + 1 < poly.count; ++k) {
      const Vec3 r0 = poly.p[0] - o, r1 = poly.p[k] - o, r2 = poly.p[k + 1] - o;
      const Vec3 s = 0.5 * (r1 - r0).cross(r2 - r0);
      const double p0 = poly.pressure[0], p1 = poly.pressure[k], p2 = poly.pressure[k + 1];
      const double psum = p0 + p1 + p2;
      w.force -= (psum / 3.0) * s;
      const Vec3 q = (p0 * r0 + p1 * r1 + p2 * r2 + psum * (r0 + r1 + r2)) / 12.0;
      w.moment -= q.cross(s);
      if (want_areas) {
        const double a = s.norm();
        local.wetted_area += a;
        local.sum_area_normal += s;
        area_sum += a;
        pressure_area += a * psum / 3.0;
      }
    }
    if (options.record_triangle_pressure && area_sum > 0.0) triangle_pressure_[tri] = pressure_area / area_sum;
    if (options.record_waterline && cut) {
      // The two crossing points of the clipped polygon, in its order.
      WaterlineSegment seg;
      int found = 0;
      for (int k = 0; k < poly.count; ++k)
        if (poly.source[k] < 0) (found++ == 0 ? seg.a : seg.b) = poly.p[k];
      if (found == 2) waterline_.push_back(seg);
    }
  }
  if (stats) *stats = local;
  return w;
}

TriangleMesh WettedSurfaceIntegrator::wettedMesh() const {
  TriangleMesh out;
  out.name = hull_.name + " (wetted part)";
  // Vertices: the hull's wet vertices and the crossings, each once, so the result stays welded.
  std::vector<int> vertex_index(world_.size(), -1);
  std::vector<int> crossing_index(crossing_point_.size(), -1);
  WetPolygon poly;
  for (std::size_t tri = 0; tri < hull_.triangles.size(); ++tri) {
    if (!wetPolygon(tri, poly)) continue;
    int ids[4];
    const int count = poly.count;
    for (int k = 0; k < count; ++k) {
      const int src = poly.source[k];
      int& index = src >= 0 ? vertex_index[src] : crossing_index[-src - 1];
      if (index < 0) {
        index = static_cast<int>(out.vertices.size());
        out.vertices.push_back(poly.p[k]);
      }
      ids[k] = index;
    }
    for (int k = 1; k + 1 < count; ++k) {
      if (ids[0] == ids[k] || ids[k] == ids[k + 1] || ids[0] == ids[k + 1]) continue;
      const Vec3 s = 0.5 * (out.vertices[ids[k]] - out.vertices[ids[0]]).cross(out.vertices[ids[k + 1]] - out.vertices[ids[0]]);
      if (s.norm() <= 0.0) continue;  // a sliver where a vertex lies on the surface
      out.triangles.push_back({ids[0], ids[k], ids[k + 1]});
    }
  }
  return out;
}

WettedSurfaceIntegrator::CalmWaterIntegrals WettedSurfaceIntegrator::calmWaterIntegrals(const Pose& pose) {
  WettedSurfaceOptions options;
  const WaveField calm;
  prepare(pose, calm, 0.0, options, nullptr);
  CalmWaterIntegrals m;
  WetPolygon poly;
  for (std::size_t tri = 0; tri < hull_.triangles.size(); ++tri) {
    if (!wetPolygon(tri, poly)) continue;
    for (int k = 1; k + 1 < poly.count; ++k) {
      const Vec3& r0 = poly.p[0];
      const Vec3& r1 = poly.p[k];
      const Vec3& r2 = poly.p[k + 1];
      const Vec3 s = 0.5 * (r1 - r0).cross(r2 - r0);
      const double nz_area = s.z();
      m.area_normal += s;
      // Linear integrands: A * mean of the vertex values; quadratic: A/12 (sum a_i b_i + A B).
      const Vec3 sum = r0 + r1 + r2;
      auto quad = [&](int i, int j) {
        return (r0[i] * r0[j] + r1[i] * r1[j] + r2[i] * r2[j] + sum[i] * sum[j]) / 12.0;
      };
      m.volume += nz_area * sum.z() / 3.0;
      m.volume_moment += nz_area * Vec3(quad(0, 2), quad(1, 2), 0.5 * quad(2, 2));
      m.waterplane_area -= nz_area;
      m.waterplane_first -= nz_area * Eigen::Vector2d(sum.x(), sum.y()) / 3.0;
      Eigen::Matrix2d second;
      second << quad(0, 0), quad(0, 1), quad(1, 0), quad(1, 1);
      m.waterplane_second -= nz_area * second;
    }
  }
  return m;
}

TriangleMesh immersedMesh(const TriangleMesh& mesh, std::vector<WaterlineSegment>* waterline) {
  WettedSurfaceIntegrator integrator(mesh);
  WettedSurfaceOptions options;
  options.record_waterline = waterline != nullptr;
  const WaveField calm;
  integrator.integrate(Pose{}, calm, 0.0, options);
  if (waterline) *waterline = integrator.waterline();
  TriangleMesh wet = integrator.wettedMesh();
  if (wet.triangles.empty()) throw Error("mesh '" + mesh.name + "' has no part below the calm waterline z = 0");
  // Weld crossings that fell on hull vertices lying exactly on z = 0; the result is open at the
  // waterline by design.
  MeshValidationOptions v;
  v.fix_orientation = false;
  validateMesh(wet, v);
  return wet;
}

}  // namespace bhydro
