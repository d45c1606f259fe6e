// Large-angle stability: GZ curves free to sink and trim, damaged equilibrium, GM, downflooding
// and the IS Code 2008 general criteria. Equations and sources: docs/theory-stability.md.
#include "bhydro/stability.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "bhydro/compartment_geometry.h"
#include "bhydro/error.h"
#include "bhydro/wetted_surface.h"

namespace bhydro {
namespace {

constexpr double kDeg = kPi / 180.0;

TriangleMesh relativeTo(const TriangleMesh& mesh, const Vec3& origin) {
  TriangleMesh m = mesh;
  m.translate(-origin);
  return m;
}

std::string degrees(double rad) {
  std::ostringstream s;
  s << rad / kDeg << " deg";
  return s.str();
}

// The part of a closed mesh below a horizontal world plane z = level: the calm-water integrals of
// the mesh lowered by `level` (so that the plane is z = 0), moved back up.
WettedSurfaceIntegrator::CalmWaterIntegrals integralsBelow(WettedSurfaceIntegrator& integrator, const Pose& pose,
                                                           double level) {
  Pose lowered = pose;
  lowered.position.z() -= level;
  auto I = integrator.calmWaterIntegrals(lowered);
  I.volume_moment.z() += level * I.volume;
  return I;
}

void worldHeightRange(const TriangleMesh& body_mesh, const Pose& pose, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Vec3& v : body_mesh.vertices) {
    const double z = pose.toWorld(v).z();
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
}

// Centroidal second moments of a plane figure from its area A, first moments S and second
// moments J about the origin (parallel-axis theorem): J - S S^T / A.
Eigen::Matrix2d centroidalSecond(double area, const Eigen::Vector2d& first, const Eigen::Matrix2d& second) {
  if (!(area > 0.0)) return Eigen::Matrix2d::Zero();
  return second - first * first.transpose() / area;
}

// Cubic Hermite interpolant through (x_i, y_i) with three-point finite-difference slopes
// (one-sided at the ends): continuous slope, exact for quadratics.
struct HermiteCurve {
  const std::vector<double>& x;
  const std::vector<double>& y;
  std::vector<double> slope;

  HermiteCurve(const std::vector<double>& xs, const std::vector<double>& ys) : x(xs), y(ys), slope(xs.size(), 0.0) {
    const std::size_t n = x.size();
    if (n == 2) slope[0] = slope[1] = (y[1] - y[0]) / (x[1] - x[0]);
    if (n < 3) return;
    auto three = [&](std::size_t i0, double at) {
      // Derivative at `at` of the parabola through points i0, i0+1, i0+2.
      const double a = x[i0], b = x[i0 + 1], c = x[i0 + 2];
      return y[i0] * ((at - b) + (at - c)) / ((a - b) * (a - c)) +
             y[i0 + 1] * ((at - a) + (at - c)) / ((b - a) * (b - c)) +
             y[i0 + 2] * ((at - a) + (at - b)) / ((c - a) * (c - b));
    };
    slope[0] = three(0, x[0]);
    for (std::size_t i = 1; i + 1 < n; ++i) slope[i] = three(i - 1, x[i]);
    slope[n - 1] = three(n - 3, x[n - 1]);
  }

  std::size_t interval(double at) const {
    const auto it = std::upper_bound(x.begin(), x.end(), at);
    std::size_t i = it == x.begin() ? 0 : static_cast<std::size_t>(it - x.begin()) - 1;
    return std::min(i, x.size() - 2);
  }

  double operator()(double at) const {
    const std::size_t i = interval(at);
    const double h = x[i + 1] - x[i];
    const double t = (at - x[i]) / h;
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y[i] + (t3 - 2 * t2 + t) * h * slope[i] + (-2 * t3 + 3 * t2) * y[i + 1] +
           (t3 - t2) * h * slope[i + 1];
  }
};

}  // namespace

double areaUnderCurve(const std::vector<double>& x, const std::vector<double>& y, double a, double b) {
  if (x.size() != y.size() || x.size() < 2) throw Error("areaUnderCurve: need at least two points");
  if (a < x.front() - 1e-12 || b > x.back() + 1e-12 || b < a) throw Error("areaUnderCurve: limits outside the curve");
  const HermiteCurve f(x, y);
  // 3-point Gauss-Legendre on each piece: exact for the cubic interpolant.
  const double gauss_t[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gauss_w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double lo = std::max(a, x[i]), hi = std::min(b, x[i + 1]);
    if (!(hi > lo)) continue;
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (int k = 0; k < 3; ++k) area += half * gauss_w[k] * f(mid + half * gauss_t[k]);
  }
  return area;
}

std::vector<StabilityCriterion> intactStabilityCriteria(const std::vector<double>& heel, const std::vector<double>& gz,
                                                        double gm, double downflooding_angle) {
  if (heel.size() != gz.size()) throw Error("intactStabilityCriteria: heel and gz differ in length");
  // The curve from 0 deg on.
  std::vector<double> x, y;
  for (std::size_t i = 0; i < heel.size(); ++i)
    if (heel[i] >= -1e-12) {
      x.push_back(std::max(0.0, heel[i]));
      y.push_back(gz[i]);
    }
  const bool from_zero = x.size() >= 2 && x.front() <= 1e-9;
  const double reach = from_zero ? x.back() : -1.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto area = [&](double a, double b) { return reach >= b - 1e-9 ? areaUnderCurve(x, y, a, std::min(b, reach)) : nan; };
  const double forty = std::min(40.0 * kDeg, downflooding_angle);
  std::vector<StabilityCriterion> c;
  auto add = [&](std::string name, std::string unit, double value, double required, std::string source) {
    StabilityCriterion k;
    k.name = std::move(name);
    k.unit = std::move(unit);
    k.value = value;
    k.required = required;
    k.pass = std::isfinite(value) && value >= required;
    k.source = std::move(source);
    c.push_back(k);
  };
  // IS Code 2008, Part A, 2.2.1: areas under the GZ curve.
  add("area 0-30 deg", "m rad", area(0.0, 30.0 * kDeg), 0.055, "IS Code 2008 A 2.2.1");
  add(downflooding_angle < 40.0 * kDeg ? "area 0-downflooding angle" : "area 0-40 deg", "m rad", area(0.0, forty), 0.09,
      "IS Code 2008 A 2.2.1");
  add(downflooding_angle < 40.0 * kDeg ? "area 30 deg-downflooding angle" : "area 30-40 deg", "m rad",
      forty <= 30.0 * kDeg ? (reach >= 30.0 * kDeg - 1e-9 ? 0.0 : nan) : area(30.0 * kDeg, forty), 0.03,
      "IS Code 2008 A 2.2.1");
  // 2.2.2: GZ of at least 0.20 m at an angle >= 30 deg (the largest GZ from 30 deg on).
  double gz30 = nan;
  double angle_of_max = nan;
  if (from_zero) {
    const HermiteCurve f(x, y);
    if (reach >= 30.0 * kDeg - 1e-9) {
      gz30 = f(std::min(30.0 * kDeg, reach));
      for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] >= 30.0 * kDeg) gz30 = std::max(gz30, y[i]);
    }
    // 2.2.3: angle of maximum GZ, the largest sample refined by the parabola through its neighbours.
    const std::size_t i = static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
    angle_of_max = x[i];
    if (i > 0 && i + 1 < x.size()) {
      const double x0 = x[i - 1], x1 = x[i], x2 = x[i + 1], y0 = y[i - 1], y1 = y[i], y2 = y[i + 1];
      const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
      const double curvature = (d12 - d01) / (x2 - x0);  // half the second derivative
      // p(x) = y0 + d01 (x - x0) + c (x - x0)(x - x1): p' = 0 at (x0 + x1) / 2 - d01 / (2 c).
      if (curvature < 0.0) angle_of_max = std::clamp(0.5 * (x0 + x1) - d01 / (2.0 * curvature), x0, x2);
    }
  }
  add("GZ at >= 30 deg", "m", gz30, 0.20, "IS Code 2008 A 2.2.2");
  add("angle of maximum GZ", "deg", std::isfinite(angle_of_max) ? angle_of_max / kDeg : nan, 25.0,
      "IS Code 2008 A 2.2.3");
  // 2.2.4: initial metacentric height, corrected for free surfaces.
  add("initial GM", "m", gm, 0.15, "IS Code 2008 A 2.2.4");
  return c;
}

struct StabilityAnalysis::Impl {
  StabilityDef def;
  double axis_angle = 0.0;
  double length = 1.0;  // m, hull bounding-box diagonal: the scale of the residuals
  std::unique_ptr<WettedSurfaceIntegrator> hull;
  struct Compartment {
    std::unique_ptr<WettedSurfaceIntegrator> integrator;  // mesh relative to the CG
    double permeability = 1.0;
    double volume = 0.0;        // m^3, geometric
    bool lost = false;          // open to the sea (lost buoyancy)
    double water = 0.0;         // m^3 held (added weight)
    double level = 0.0;         // m, world, last free-surface level
  };
  std::vector<Compartment> compartments;
  double total_mass = 0.0;

  // The floating position: heave of the CG from its reference height, heel and trim.
  using Position = Eigen::Vector3d;

  Pose poseOf(const Position& q) const {
    Pose p;
    p.position = def.cg + Vec3(0, 0, q[0]);
    p.orientation = quaternionFromRollPitchYaw(q[1], q[2], 0.0);
    return p;
  }

  // The water of compartment c at `pose`: the level that holds its volume and the water's
  // centroid (world), by flooding's level solve (compartment_geometry.h: the compartment mesh
  // clipped by the horizontal plane, Newton's method in the level).
  struct HeldWater {
    double level = 0.0;   // m, world z of the free surface
    Vec3 centroid = Vec3::Zero();  // m, world
  };
  HeldWater water(Compartment& c, const Pose& pose) {
    const auto& mesh = c.integrator->hull();
    world_scratch.resize(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) world_scratch[i] = pose.toWorld(mesh.vertices[i]);
    const LevelSolution s =
        solveLevelForVolume(world_scratch, mesh.triangles, c.water, c.permeability, c.volume, c.level, pose.position);
    c.level = s.level;
    return {s.level, pose.position + s.water.first_moment / s.water.volume};
  }
  std::vector<Vec3> world_scratch;

  // Net vertical force / total weight, and the moments about the CG's world x and y axes /
  // (total weight * length), at floating position q; `righting` receives the moment about x (N m).
  Eigen::Vector3d residual(const Position& q, double* righting = nullptr) {
    const Pose pose = poseOf(q);
    const double rho = def.density, g = def.gravity;
    const auto I = hull->calmWaterIntegrals(pose);
    double volume = I.volume;
    Vec3 moment = I.volume_moment;
    double water_force = 0.0;
    Vec3 water_moment = Vec3::Zero();   // sum of V_w x_w
    for (auto& c : compartments) {
      if (c.lost) {
        // Lost buoyancy: the compartment's part below the outside waterplane z = 0, times mu.
        const auto C = c.integrator->calmWaterIntegrals(pose);
        volume -= c.permeability * C.volume;
        moment -= c.permeability * C.volume_moment;
      } else if (c.water > 0.0) {
        // Added weight: rho g V_w at the centroid of the water below its horizontal free surface.
        water_force += c.water;
        water_moment += c.water * water(c, pose).centroid;
      }
    }
    const Vec3& G = pose.position;
    const double W = total_mass * g;
    const double Fz = rho * g * volume - g * (def.mass + rho * water_force);
    // Moments about the CG of vertical forces F_z at r: (r_y - G_y) F_z about x, -(r_x - G_x) F_z about y.
    const double Mx = rho * g * (moment.y() - volume * G.y()) - rho * g * (water_moment.y() - water_force * G.y());
    const double My = -(rho * g * (moment.x() - volume * G.x()) - rho * g * (water_moment.x() - water_force * G.x()));
    if (righting) *righting = -Mx;
    return Eigen::Vector3d(Fz / W, Mx / (W * length), My / (W * length));
  }

  // Heave at which the vertical forces balance for the given heel and trim (bisection: the net
  // force decreases monotonically as the hull rises).
  double balanceHeave(double heel, double trim) {
    Position q(0.0, heel, trim);
    double lo, hi;
    worldHeightRange(hull->hull(), poseOf(q), lo, hi);
    double h_deep = -hi - 1e-6 * length, h_high = -lo + 1e-6 * length;  // fully immersed / clear of the water
    for (int it = 0; it < 200 && h_high - h_deep > 1e-13 * length; ++it) {
      q[0] = 0.5 * (h_deep + h_high);
      if (residual(q)[0] > 0.0) h_deep = q[0]; else h_high = q[0];
    }
    return 0.5 * (h_deep + h_high);
  }

  // Newton's method on the components `free` of q (residual rows of the same indices), with
  // finite-difference Jacobian and a halving line search, as solveEquilibrium (hydrostatics.cpp).
  bool solve(Position& q, const std::vector<int>& free) {
    const int n = static_cast<int>(free.size());
    auto sub = [&](const Eigen::Vector3d& r) {
      Eigen::VectorXd s(n);
      for (int i = 0; i < n; ++i) s[i] = r[free[i]];
      return s;
    };
    Eigen::VectorXd r = sub(residual(q));
    for (int it = 0; it < 100 && r.norm() >= 1e-13; ++it) {
      Eigen::MatrixXd J(n, n);
      for (int j = 0; j < n; ++j) {
        const double step = free[j] == 0 ? 1e-6 * length : 1e-6;
        Position qp = q, qm = q;
        qp[free[j]] += step;
        qm[free[j]] -= step;
        J.col(j) = (sub(residual(qp)) - sub(residual(qm))) / (2.0 * step);
      }
      Eigen::VectorXd d = J.colPivHouseholderQr().solve(-r);
      if (!d.allFinite()) return false;
      double scale = 1.0;
      for (int j = 0; j < n; ++j) scale = std::max(scale, std::abs(d[j]) / (free[j] == 0 ? 0.1 * length : 0.1));
      d /= scale;
      double lambda = 1.0;
      auto trial = [&](double l) {
        Position t = q;
        for (int j = 0; j < n; ++j) t[free[j]] += l * d[j];
        return t;
      };
      Eigen::VectorXd rn = sub(residual(trial(lambda)));
      while (rn.norm() > r.norm() && lambda > 1e-4) {
        lambda *= 0.5;
        rn = sub(residual(trial(lambda)));
      }
      if (!(rn.norm() < r.norm())) break;  // at the round-off floor
      q = trial(lambda);
      r = rn;
    }
    return r.norm() < 1e-9;
  }

  HeeledFloatation floatation(const Position& q) {
    HeeledFloatation f;
    double righting = 0.0;
    residual(q, &righting);
    f.heel = q[1];
    f.trim = q[2];
    f.righting_moment = righting;
    f.gz = righting / (total_mass * def.gravity);
    const Pose pose = poseOf(q);
    f.sinkage = def.reference_point.z() - pose.toWorld(def.reference_point - def.cg).z();
    return f;
  }

  Position last{0.0, 0.0, 0.0};   // the last solution: the start of the next

  Position heeled(double heel) {
    Position q(0.0, heel, last[2]);
    q[0] = balanceHeave(heel, q[2]);
    if (!solve(q, {0, 2})) {
      // Restart from zero trim before giving up.
      q = Position(balanceHeave(heel, 0.0), heel, 0.0);
      if (!solve(q, {0, 2})) throw Error("stability: no floating position found at a heel of " + degrees(heel));
    }
    last = q;
    return q;
  }

  Position free() {
    Position q = heeled(0.0);
    if (!solve(q, {0, 1, 2})) {
      std::ostringstream s;
      s << "stability: no free-floating equilibrium found (residual " << residual(q).norm()
        << "): the body may capsize or float on a side outside the heel-trim search";
      throw Error(s.str());
    }
    return q;
  }
};

StabilityAnalysis::StabilityAnalysis(StabilityDef def) : impl_(new Impl) {
  std::unique_ptr<Impl> guard(impl_);
  Impl& m = *impl_;
  if (!(def.mass > 0.0) || !std::isfinite(def.mass)) {
    std::ostringstream s;
    s << "stability: mass must be positive, got " << def.mass << " kg";
    throw Error(s.str());
  }
  const double hull_volume = def.hull.signedVolume();
  if (!(hull_volume > 0.0)) throw Error("stability: hull '" + def.hull.name + "' encloses no volume (open or inverted mesh?)");
  for (const std::string& name : def.flooded) {
    const bool known = std::any_of(def.compartments.begin(), def.compartments.end(),
                                   [&](const CompartmentDef& c) { return c.name == name; });
    if (!known) {
      std::string names;
      for (const auto& c : def.compartments) names += (names.empty() ? "" : ", ") + c.name;
      throw Error("stability: unknown flooded compartment '" + name + "' (the body has: " +
                  (names.empty() ? std::string("none") : names) + ")");
    }
  }
  Vec3 lo, hi;
  def.hull.boundingBox(lo, hi);
  m.length = (hi - lo).norm();

  // Added weight of flooded compartments given no water: the water they hold at the lost-buoyancy
  // equilibrium (inside level = sea level there).
  std::vector<double> flooded_water(def.compartments.size(), -1.0);
  if (def.method == FloodingMethod::AddedWeight && !def.flooded.empty()) {
    StabilityDef lost = def;
    lost.method = FloodingMethod::LostBuoyancy;
    lost.axis = HeelAxis::Roll;
    StabilityAnalysis lost_analysis(lost);
    auto& L = *lost_analysis.impl_;
    const Impl::Position eq = L.free();
    const Pose pose = L.poseOf(eq);
    for (std::size_t i = 0; i < def.compartments.size(); ++i)
      if (L.compartments[i].lost)
        flooded_water[i] = L.compartments[i].permeability * L.compartments[i].integrator->calmWaterIntegrals(pose).volume;
  }

  double water_mass = 0.0;
  double lost_volume = 0.0;
  for (std::size_t i = 0; i < def.compartments.size(); ++i) {
    const CompartmentDef& cd = def.compartments[i];
    const std::string field = "stability: compartment '" + cd.name + "'";
    if (!(cd.permeability >= 0.0 && cd.permeability <= 1.0)) {
      std::ostringstream s;
      s << field << ": permeability must lie in [0, 1], got " << cd.permeability;
      throw Error(s.str());
    }
    Impl::Compartment c;
    c.volume = cd.mesh.signedVolume();
    if (!(c.volume > 0.0)) throw Error(field + ": its mesh encloses no volume (open or inverted?)");
    c.permeability = cd.permeability;
    c.integrator = std::make_unique<WettedSurfaceIntegrator>(relativeTo(cd.mesh, def.cg));
    const bool flooded = std::find(def.flooded.begin(), def.flooded.end(), cd.name) != def.flooded.end();
    c.lost = flooded && def.method == FloodingMethod::LostBuoyancy;
    if (!c.lost) {
      c.water = flooded && cd.water_volume <= 0.0 ? flooded_water[i] : cd.water_volume;
      c.water = std::max(0.0, c.water);
      if (c.water > c.permeability * c.volume * (1.0 + 1e-12)) {
        std::ostringstream s;
        s << field << ": water_volume " << c.water << " m^3 does not fit its " << c.permeability * c.volume
          << " m^3 (volume times permeability)";
        throw Error(s.str());
      }
      if (c.water > 0.0 && c.permeability == 0.0) throw Error(field + ": holds water with a permeability of 0");
      water_mass += def.density * c.water;
    } else {
      lost_volume += c.permeability * c.volume;
    }
    c.level = 0.0;
    m.compartments.push_back(std::move(c));
  }
  m.total_mass = def.mass + water_mass;
  // The hull fully immersed is the most buoyancy it has (with every lost compartment full).
  const double available = def.density * (hull_volume - lost_volume);
  if (available <= m.total_mass) {
    std::ostringstream s;
    s << "stability: hull '" << def.hull.name << "' sinks: its weight of " << m.total_mass << " kg (body "
      << def.mass << " kg + water " << water_mass << " kg) exceeds the buoyancy of the whole hull, " << available
      << " kg";
    if (lost_volume > 0.0) s << " (after losing " << def.density * lost_volume << " kg to the flooded compartments)";
    s << ": " << m.total_mass - available << " kg of buoyancy missing";
    throw Error(s.str());
  }
  m.def = std::move(def);
  m.hull = std::make_unique<WettedSurfaceIntegrator>(relativeTo(m.def.hull, m.def.cg));

  if (m.def.axis == HeelAxis::Auto) {
    // The axis of least initial stability: at the upright floating position, the matrix
    //   K = (I_wp - sum mu I_lost - sum mu i_fs) / V + (z_B - z_G) 1
    // (centroidal second moments of the effective waterplane and of the free surfaces) gives
    // GM n^T K n for an inclination whose waterline moves along n; heel about the axis normal to
    // the eigenvector of the smaller eigenvalue.
    Impl::Position q = m.heeled(0.0);
    const Pose pose = m.poseOf(q);
    const auto I = m.hull->calmWaterIntegrals(pose);
    double area = I.waterplane_area, volume = I.volume;
    Eigen::Vector2d first = I.waterplane_first;
    Eigen::Matrix2d second = I.waterplane_second;
    double zb = I.volume_moment.z();
    Eigen::Matrix2d free_surfaces = Eigen::Matrix2d::Zero();
    double water_z = 0.0;
    for (auto& c : m.compartments) {
      if (c.lost) {
        const auto C = c.integrator->calmWaterIntegrals(pose);
        area -= c.permeability * C.waterplane_area;
        first -= c.permeability * C.waterplane_first;
        second -= c.permeability * C.waterplane_second;
        volume -= c.permeability * C.volume;
        zb -= c.permeability * C.volume_moment.z();
      } else if (c.water > 0.0) {
        const auto held = m.water(c, pose);
        const auto C = integralsBelow(*c.integrator, pose, held.level);  // its free surface's moments
        free_surfaces += c.permeability * centroidalSecond(C.waterplane_area, C.waterplane_first, C.waterplane_second);
        water_z += c.water * held.centroid.z();
      }
    }
    zb /= volume;
    const double zg = (m.def.mass * pose.position.z() + m.def.density * water_z) / m.total_mass;
    const Eigen::Matrix2d K =
        (centroidalSecond(area, first, second) - free_surfaces) / volume + (zb - zg) * Eigen::Matrix2d::Identity();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(K);
    const Eigen::Vector2d n = eig.eigenvectors().col(0);  // smaller eigenvalue first
    const double spread = std::abs(eig.eigenvalues()[1] - eig.eigenvalues()[0]);
    if (spread > 1e-9 * std::max(std::abs(eig.eigenvalues()[1]), 1e-12)) {
      double psi = std::atan2(-n.x(), n.y());  // the axis u = (n_y, -n_x)
      if (psi > 0.5 * kPi + 1e-12) psi -= kPi;
      if (psi <= -0.5 * kPi + 1e-12) psi += kPi;
      m.axis_angle = std::abs(psi) < 1e-12 ? 0.0 : psi;
    }
    if (m.axis_angle != 0.0) {
      // Turn everything by -psi about the vertical through the CG: the heel axis becomes x.
      Pose turn;
      turn.orientation = Quat(Eigen::AngleAxisd(-m.axis_angle, Vec3::UnitZ()));
      turn.position = m.def.cg - turn.orientation * m.def.cg;
      TriangleMesh h = m.def.hull;
      h.transform(turn);
      m.hull = std::make_unique<WettedSurfaceIntegrator>(relativeTo(h, m.def.cg));
      for (std::size_t i = 0; i < m.compartments.size(); ++i) {
        TriangleMesh cm = m.def.compartments[i].mesh;
        cm.transform(turn);
        m.compartments[i].integrator = std::make_unique<WettedSurfaceIntegrator>(relativeTo(cm, m.def.cg));
      }
      for (auto& o : m.def.openings) o.position = turn.toWorld(o.position);
      m.def.reference_point = turn.toWorld(m.def.reference_point);
    }
    m.last = Impl::Position::Zero();
  }
  guard.release();
}

StabilityAnalysis::~StabilityAnalysis() { delete impl_; }

double StabilityAnalysis::axisAngle() const { return impl_->axis_angle; }
double StabilityAnalysis::totalMass() const { return impl_->total_mass; }

HeeledFloatation StabilityAnalysis::atHeel(double heel) { return impl_->floatation(impl_->heeled(heel)); }

HeeledFloatation StabilityAnalysis::equilibrium() { return impl_->floatation(impl_->free()); }

StabilityResult StabilityAnalysis::run(const std::vector<double>& heels) {
  Impl& m = *impl_;
  if (heels.size() < 2) throw Error("stability: the heel range needs at least two angles");
  for (std::size_t i = 0; i < heels.size(); ++i) {
    if (!std::isfinite(heels[i]) || std::abs(heels[i]) > 0.5 * kPi + 1e-12)
      throw Error("stability: heel " + degrees(heels[i]) + " outside [-90, 90] deg");
    if (i > 0 && !(heels[i] > heels[i - 1])) throw Error("stability: heel angles must increase");
  }
  StabilityResult r;
  r.axis_angle = m.axis_angle;
  r.total_mass = m.total_mass;

  // Equilibrium and GM = dGZ/dphi there (central difference, free sinkage and trim).
  const Impl::Position eq = m.free();
  r.equilibrium = m.floatation(eq);
  r.equilibrium.gz = 0.0;
  // Small: a faceted hull whose flare changes at the waterline has GZ = GM phi + a phi |phi| + ...,
  // so the central difference errs by a dphi.
  const double dphi = 1e-5;
  const double gz_plus = m.floatation(m.heeled(eq[1] + dphi)).gz;
  const double gz_minus = m.floatation(m.heeled(eq[1] - dphi)).gz;
  r.gm = (gz_plus - gz_minus) / (2.0 * dphi);
  {
    const Pose pose = m.poseOf(eq);
    for (auto& c : m.compartments)
      r.water_volume.push_back(c.lost ? c.permeability * c.integrator->calmWaterIntegrals(pose).volume : c.water);
  }

  // The curve, continued from the equilibrium's trim, in two sweeps away from the heel nearest it.
  r.curve.resize(heels.size());
  std::vector<Impl::Position> positions(heels.size());
  std::size_t start = 0;
  for (std::size_t i = 0; i < heels.size(); ++i)
    if (std::abs(heels[i] - eq[1]) < std::abs(heels[start] - eq[1])) start = i;
  m.last = eq;
  for (std::size_t i = start; i < heels.size(); ++i) positions[i] = m.heeled(heels[i]);
  m.last = eq;
  for (std::size_t i = start; i-- > 0;) positions[i] = m.heeled(heels[i]);
  for (std::size_t i = 0; i < heels.size(); ++i) r.curve[i] = m.floatation(positions[i]);

  // Downflooding: openings to the sea from compartments that are not flooded, above the water at
  // the equilibrium; the first heel (from 0 or the equilibrium on, increasing) at which one immerses,
  // linearly interpolated between the curve's angles.
  const double from = std::max(0.0, eq[1]);
  for (const OpeningDef& o : m.def.openings) {
    if (o.to != "sea") continue;
    if (std::find(m.def.flooded.begin(), m.def.flooded.end(), o.from) != m.def.flooded.end()) continue;
    auto height = [&](const Impl::Position& q) { return m.poseOf(q).toWorld(o.position - m.def.cg).z(); };
    if (!(height(eq) > 0.0)) continue;
    double prev_heel = from, prev_z = height(eq);
    for (std::size_t i = 0; i < heels.size(); ++i) {
      if (heels[i] < from) continue;
      const double z = height(positions[i]);
      if (z <= 0.0) {
        const double angle = prev_z > 0.0 ? prev_heel + (heels[i] - prev_heel) * prev_z / (prev_z - z) : heels[i];
        if (angle < r.downflooding_angle) {
          r.downflooding_angle = angle;
          r.downflooding_opening = o.name;
        }
        break;
      }
      prev_heel = heels[i];
      prev_z = z;
    }
  }

  std::vector<double> heel, gz;
  for (const auto& p : r.curve) {
    heel.push_back(p.heel);
    gz.push_back(p.gz);
  }
  r.criteria = intactStabilityCriteria(heel, gz, r.gm, r.downflooding_angle);
  return r;
}

}  // namespace bhydro
