// FloodingModel: the water in a body's compartments and the flows through its openings
// (bhydro/flooding.h; docs/theory-flooding.md has the equations, their sources and limits).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/compartment_geometry.h"
#include "bhydro/error.h"
#include "bhydro/flooding.h"
#include "bhydro/flooding_flows.h"

namespace bhydro {
namespace {

constexpr double kAtmosphericPressure = 101325.0;  // Pa, absolute, of vented compartments and the sea surface
constexpr int kSea = -1;

// 6-point Gauss-Legendre rule on [-1, 1] (Abramowitz & Stegun, table 25.4).
constexpr double kGaussX[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                               0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
constexpr double kGaussW[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                               0.4679139345726910, 0.3607615730481386, 0.1713244923791704};

enum class OpeningKind { kOrifice, kDoor, kEdge };

struct Opening {
  std::string name;
  OpeningKind kind = OpeningKind::kOrifice;
  int from = 0;
  int to = kSea;
  Vec3 a = Vec3::Zero();   // body axes: the orifice or door centre, or the crest's first end
  Vec3 b = Vec3::Zero();   // body axes: the crest's second end
  double area = 0.0;
  double discharge_coefficient = 0.6;
  double height = 0.0;
  double opens_at = -std::numeric_limits<double>::infinity();
  double closes_at = std::numeric_limits<double>::infinity();
  bool hole = false;       // opened at run time
  double flow = 0.0;       // m^3/s, applied over the last substep, positive into `from`
};

struct Compartment {
  TriangleMesh body_mesh;                  // body axes
  double total_volume = 0.0;               // m^3, geometric
  double permeability = 1.0;
  double capacity = 0.0;                   // m^3 of water that fits: permeability * total_volume
  bool vented = true;
  double air_p0_v0 = 0.0;                  // Pa m^3: Boyle's constant p V of the trapped air (unvented)
  Vec3 body_centre = Vec3::Zero();         // body axes, reference point of the moments
  std::vector<Vec3> world;                 // vertices at the last solved pose
  CompartmentWaterState state;
  double free_surface_area = 0.0;          // m^2
  double z_min = 0.0, z_max = 0.0;
  // The pose and volume the geometry was last solved at (solved once per pose and volume).
  Pose solved_pose;
  double solved_volume = -1.0;
};

bool samePose(const Pose& a, const Pose& b) {
  return a.position == b.position && a.orientation.coeffs() == b.orientation.coeffs();
}

}  // namespace

struct FloodingModel::Impl {
  FloodingDef def;
  Pose mesh_to_body;
  double density = kDefaultDensity;
  double gravity = kDefaultGravity;
  std::vector<Compartment> compartments;
  std::vector<Opening> openings;
  std::size_t declared_openings = 0;       // orifices and edges of the definition (holes follow)
  double pending_dt = 0.0;                 // the substep the pending flows were computed for
  double sea_inflow = 0.0;                 // m^3 that came in from the sea since the start
  Vec3 door_axis_body = Vec3::UnitZ();     // the mesh z axis in body axes (doors are vertical in the body)

  void solveGeometry(Compartment& c, const Pose& pose);
  double airGauge(const Compartment& c) const;
  double insidePressure(int compartment, double z) const;
  double seaPressure(const Vec3& p, double t, const WaveField& waves, double* eta = nullptr) const;
  double sidePressure(int side, const Vec3& p, double t, const WaveField& waves) const;
  double rawFlow(const Opening& o, const Pose& pose, double t, const WaveField& waves, double& target_level) const;
  double equalisingVolume(const Opening& o, double target_level);
  void computeFlows(const ForceContext& context);
};

void FloodingModel::Impl::solveGeometry(Compartment& c, const Pose& pose) {
  if (c.solved_volume == c.state.volume && samePose(c.solved_pose, pose)) return;
  const std::size_t n = c.body_mesh.vertices.size();
  c.world.resize(n);
  const Mat3 r = pose.orientation.normalized().toRotationMatrix();
  c.z_min = std::numeric_limits<double>::infinity();
  c.z_max = -c.z_min;
  for (std::size_t i = 0; i < n; ++i) {
    c.world[i] = pose.position + r * c.body_mesh.vertices[i];
    c.z_min = std::min(c.z_min, c.world[i].z());
    c.z_max = std::max(c.z_max, c.world[i].z());
  }
  const Vec3 reference = pose.position + r * c.body_centre;
  const double guess = c.solved_volume >= 0.0 ? c.state.level : c.z_min;
  const LevelSolution s = solveLevelForVolume(c.world, c.body_mesh.triangles, c.state.volume, c.permeability,
                                              c.total_volume, guess, reference);
  c.state.level = s.level;
  c.free_surface_area = s.water.free_surface_area;
  if (s.water.volume > 0.0) {
    c.state.centroid = reference + s.water.first_moment / s.water.volume;
  } else {  // empty: the lowest point
    c.state.centroid = c.world.empty() ? reference : c.world[0];
    for (const auto& v : c.world)
      if (v.z() < c.state.centroid.z()) c.state.centroid = v;
  }
  c.state.air_pressure = airGauge(c);
  c.solved_pose = pose;
  c.solved_volume = c.state.volume;
}

// Trapped air, compressed isothermally (Boyle: p V = const; Ruponen 2007).
double FloodingModel::Impl::airGauge(const Compartment& c) const {
  if (c.vented) return 0.0;
  const double air_volume = std::max(c.capacity - c.state.volume, 1e-9 * c.capacity);
  return c.air_p0_v0 / air_volume - kAtmosphericPressure;
}

// Hydrostatic pressure under the compartment's horizontal free surface, plus its air's.
double FloodingModel::Impl::insidePressure(int i, double z) const {
  const Compartment& c = compartments[i];
  const double depth = c.state.volume > 0.0 ? std::max(c.state.level - z, 0.0) : 0.0;
  return density * gravity * depth + c.state.air_pressure;
}

// The incident wave's pressure at p (hydrostatic, dynamic and quadratic terms; zero above the
// wave surface).
double FloodingModel::Impl::seaPressure(const Vec3& p, double t, const WaveField& waves, double* eta) const {
  double e = 0.0, pressure = 0.0;
  waves.sample(&p.x(), &p.y(), &p.z(), 1, t, PressureTerms{}, &e, &pressure);
  if (eta) *eta = e;
  return pressure;
}

double FloodingModel::Impl::sidePressure(int side, const Vec3& p, double t, const WaveField& waves) const {
  return side == kSea ? seaPressure(p, t, waves) : insidePressure(side, p.z());
}

// The flow through one opening at the current levels (before limiting), m^3/s into `from`, and
// the level of `from` at which it would stop (for the limiter).
double FloodingModel::Impl::rawFlow(const Opening& o, const Pose& pose, double t, const WaveField& waves,
                                    double& target_level) const {
  const double rho_g = density * gravity;
  const Compartment& from = compartments[o.from];
  const auto level_of = [&](int side, const Vec3& p) {  // the "to" side's free-surface height near p
    if (side != kSea) return compartments[side].state.volume > 0.0 ? compartments[side].state.level : -1e300;
    double eta = 0.0;
    seaPressure(p, t, waves, &eta);
    return eta;
  };
  if (o.kind == OpeningKind::kOrifice) {
    const Vec3 p = pose.toWorld(o.a);
    const double p_to = sidePressure(o.to, p, t, waves);
    const double p_from = insidePressure(o.from, p.z());
    // Flow stops when the pressure inside at the opening equals p_to: the level z + (p_to - p_air) / rho g,
    // or the opening itself when that is lower (water above it drains down to it).
    target_level = p.z() + std::max(p_to - from.state.air_pressure, 0.0) / rho_g;
    return orificeFlow(o.discharge_coefficient, o.area, p_to - p_from, density);
  }
  Vec3 a, b;
  if (o.kind == OpeningKind::kDoor) {
    const Vec3 axis = pose.orientation * door_axis_body;
    const Vec3 centre = pose.toWorld(o.a);
    a = centre - 0.5 * o.height * axis;
    b = centre + 0.5 * o.height * axis;
  } else {
    a = pose.toWorld(o.a);
    b = pose.toWorld(o.b);
  }
  const Vec3 mid = 0.5 * (a + b);
  const double level_to = level_of(o.to, mid);
  const double level_from = from.state.volume > 0.0 ? from.state.level : -1e300;
  const double z_low = std::min(a.z(), b.z());
  target_level = std::max(level_to - from.state.air_pressure / rho_g, z_low);
  // Split [0, 1] along a -> b where either free surface crosses it (the integrand has a kink
  // there), then 6-point Gauss on each piece.
  double cuts[4] = {0.0, 1.0, 1.0, 1.0};
  int n_cuts = 1;
  const double dz = b.z() - a.z();
  for (double level : {level_from, level_to}) {
    if (std::abs(dz) > 0.0) {
      const double s = (level - a.z()) / dz;
      if (s > 0.0 && s < 1.0) cuts[n_cuts++] = s;
    }
  }
  cuts[n_cuts++] = 1.0;
  std::sort(cuts, cuts + n_cuts);
  const double length = (b - a).norm();
  // All quadrature points first, then the sea once for all of them (one batch of the wave kernels).
  constexpr int kMaxPoints = 3 * 6;
  double px[kMaxPoints], py[kMaxPoints], pz[kMaxPoints], weight[kMaxPoints], eta[kMaxPoints], p_sea[kMaxPoints];
  int n = 0;
  for (int k = 0; k + 1 < n_cuts; ++k) {
    const double s0 = cuts[k], s1 = cuts[k + 1];
    if (!(s1 > s0)) continue;
    for (int gp = 0; gp < 6; ++gp) {
      const double s = 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * kGaussX[gp];
      const Vec3 p = a + s * (b - a);
      px[n] = p.x(), py[n] = p.y(), pz[n] = p.z();
      weight[n++] = 0.5 * (s1 - s0) * kGaussW[gp] * length;  // m along the opening
    }
  }
  if (o.to == kSea) waves.sample(px, py, pz, static_cast<std::size_t>(n), t, PressureTerms{}, eta, p_sea);
  double q = 0.0;
  for (int i = 0; i < n; ++i) {
    if (o.kind == OpeningKind::kDoor) {
      // A strip of the door, width area / height: Bernoulli on its own pressure difference.
      const double p_to = o.to == kSea ? p_sea[i] : insidePressure(o.to, pz[i]);
      q += orificeFlow(o.discharge_coefficient, o.area / o.height * weight[i], p_to - insidePressure(o.from, pz[i]), density);
    } else {
      const double head_to = (o.to == kSea ? eta[i] : level_to) - pz[i];
      q += weight[i] * weirFlowPerLength(o.discharge_coefficient, head_to, level_from - pz[i], gravity);
    }
  }
  return q;
}

// The volume (m^3, into `from`) that would bring `from` to `target_level`: for openings to the
// sea exact (one clip of the compartment), or A_fs dh near the target; for openings between compartments the linear estimate
// dh A_from A_to / (A_from + A_to) with both levels moving.
double FloodingModel::Impl::equalisingVolume(const Opening& o, double target_level) {
  Compartment& from = compartments[o.from];
  const double level_from = from.state.volume > 0.0 ? from.state.level : from.z_min;
  if (o.to == kSea) {
    // Close to the target (within 5 % of the compartment's height) the free surface's area at
    // the current level gives it to second order in the head; further away, one exact clip.
    const double head = target_level - level_from;
    if (from.free_surface_area > 0.0 && std::abs(head) < 0.05 * (from.z_max - from.z_min) &&
        level_from + head < from.z_max && level_from + head > from.z_min)
      return from.permeability * from.free_surface_area * head;
    const double target = std::clamp(target_level, from.z_min, from.z_max + 1e-9);
    const double v = from.permeability * clipBelowLevel(from.world, from.body_mesh.triangles, target).volume;
    return v - from.state.volume;
  }
  const Compartment& to = compartments[o.to];
  const double a_from = from.permeability * from.free_surface_area, a_to = to.permeability * to.free_surface_area;
  double a_eff = std::numeric_limits<double>::infinity();
  if (a_from > 0.0 && a_to > 0.0) a_eff = a_from * a_to / (a_from + a_to);
  else if (a_from > 0.0 || a_to > 0.0) a_eff = std::max(a_from, a_to);
  return a_eff * (target_level - level_from);
}

void FloodingModel::Impl::computeFlows(const ForceContext& context) {
  const double t = context.time, dt = context.dt;
  pending_dt = dt;
  const Pose& pose = context.state.pose;
  const WaveField calm;
  const WaveField& waves = context.waves ? *context.waves : calm;
  for (Opening& o : openings) {
    o.flow = 0.0;
    if (!(t >= o.opens_at && t < o.closes_at)) continue;
    double target_level = 0.0;
    double q = rawFlow(o, pose, t, waves, target_level);
    // Stability limit: no more volume in one substep than brings `from` to the level where the
    // flow through this opening stops (the level cannot overshoot the driving head).
    if (dt > 0.0 && q != 0.0) {
      const Compartment& from = compartments[o.from];
      const double level_from = from.state.volume > 0.0 ? from.state.level : from.z_min;
      const double cheap = 0.5 * from.permeability * from.free_surface_area * std::abs(target_level - level_from);
      if (std::abs(q) * dt > cheap) {
        const double v_eq = equalisingVolume(o, target_level);
        if (v_eq * q >= 0.0 && std::abs(q) * dt > std::abs(v_eq)) q = v_eq / dt;
      }
    }
    o.flow = q;
  }
  // Empty and full: scale down the flows that would drain a compartment below empty or fill it
  // beyond its capacity (never create or delete water). Scaling a flow between two
  // compartments can only help the other, so a few passes settle it.
  if (!(dt > 0.0)) return;
  for (std::size_t pass = 0; pass <= compartments.size() + 1; ++pass) {
    bool changed = false;
    for (std::size_t ci = 0; ci < compartments.size(); ++ci) {
      const int c = static_cast<int>(ci);
      double in = 0.0, out = 0.0;
      for (const Opening& o : openings) {
        const double into_c = o.from == c ? o.flow : (o.to == c ? -o.flow : 0.0);
        (into_c > 0.0 ? in : out) += std::abs(into_c) * dt;
      }
      const double v = compartments[ci].state.volume, cap = compartments[ci].capacity;
      double scale_out = 1.0, scale_in = 1.0;
      if (v + in - out < 0.0 && out > 0.0) scale_out = std::max(v + in, 0.0) / out;
      if (v + in - out > cap && in > 0.0) scale_in = std::max(cap - v + out, 0.0) / in;
      if (scale_out >= 1.0 && scale_in >= 1.0) continue;
      for (Opening& o : openings) {
        const double into_c = o.from == c ? o.flow : (o.to == c ? -o.flow : 0.0);
        if (into_c < 0.0 && scale_out < 1.0) o.flow *= scale_out, changed = true;
        if (into_c > 0.0 && scale_in < 1.0) o.flow *= scale_in, changed = true;
      }
    }
    if (!changed) break;
  }
}

FloodingModel::FloodingModel(FloodingDef def, const Pose& mesh_to_body, double density, double gravity)
    : impl_(new Impl) {
  Impl& m = *impl_;
  m.def = std::move(def);
  m.mesh_to_body = mesh_to_body;
  m.density = density;
  m.gravity = gravity;
  m.door_axis_body = mesh_to_body.orientation * Vec3::UnitZ();
  const auto index_of = [&](const std::string& name) {
    if (name == "sea") return kSea;
    for (std::size_t i = 0; i < m.def.compartments.size(); ++i)
      if (m.def.compartments[i].name == name) return static_cast<int>(i);
    throw Error("flooding: no compartment named '" + name + "'");
  };
  for (const CompartmentDef& d : m.def.compartments) {
    Compartment c;
    c.body_mesh = d.mesh;
    c.body_mesh.transform(mesh_to_body);
    c.total_volume = c.body_mesh.signedVolume();
    c.permeability = d.permeability;
    c.capacity = c.permeability * c.total_volume;
    c.vented = d.vented;
    c.air_p0_v0 = d.air_pressure * std::max(c.capacity - d.water_volume, 0.0);
    Vec3 lo, hi;
    c.body_mesh.boundingBox(lo, hi);
    c.body_centre = 0.5 * (lo + hi);
    c.state.volume = d.water_volume;
    m.compartments.push_back(std::move(c));
  }
  for (const OpeningDef& d : m.def.openings) {
    Opening o;
    o.name = d.name;
    o.kind = d.height > 0.0 ? OpeningKind::kDoor : OpeningKind::kOrifice;
    o.from = index_of(d.from);
    o.to = index_of(d.to);
    o.a = mesh_to_body.toWorld(d.position);
    o.area = d.area;
    o.discharge_coefficient = d.discharge_coefficient;
    o.height = d.height;
    o.opens_at = d.opens_at;
    o.closes_at = d.closes_at;
    m.openings.push_back(o);
  }
  for (const WeirEdgeDef& d : m.def.edges) {
    Opening o;
    o.name = d.name;
    o.kind = OpeningKind::kEdge;
    o.from = index_of(d.from);
    o.to = index_of(d.to);
    o.a = mesh_to_body.toWorld(d.a);
    o.b = mesh_to_body.toWorld(d.b);
    o.discharge_coefficient = d.discharge_coefficient;
    m.openings.push_back(o);
  }
  m.declared_openings = m.openings.size();
}

FloodingModel::~FloodingModel() { delete impl_; }

// Weight of the water, rho g V at the centroid of each compartment's water (world axes, moment
// about the CG): the quasi-static model of Spanos 2002 (docs/theory-flooding.md).
Wrench FloodingModel::compute(const ForceContext& context) {
  Impl& m = *impl_;
  Wrench w;
  for (Compartment& c : m.compartments) {
    m.solveGeometry(c, context.state.pose);
    if (!(c.state.volume > 0.0)) continue;
    const Vec3 weight(0.0, 0.0, -m.density * m.gravity * c.state.volume);
    w.force += weight;
    w.moment += (c.state.centroid - context.state.pose.position).cross(weight);
  }
  m.computeFlows(context);
  return w;
}

// Volumes advance by the flows of the substep: each opening's flow leaves one side and enters
// the other, so sum(flows) dt = sum(volume changes) to round-off.
void FloodingModel::endStep(const ForceContext& context_at_end) {
  Impl& m = *impl_;
  const double dt = m.pending_dt;
  for (const Opening& o : m.openings) {
    const double dv = o.flow * dt;
    m.compartments[o.from].state.volume += dv;
    if (o.to == kSea) m.sea_inflow += dv;
    else m.compartments[o.to].state.volume -= dv;
  }
  m.pending_dt = 0.0;
  for (Compartment& c : m.compartments) m.solveGeometry(c, context_at_end.state.pose);
}

const FloodingDef& FloodingModel::definition() const { return impl_->def; }
std::size_t FloodingModel::compartmentCount() const { return impl_->compartments.size(); }
const CompartmentWaterState& FloodingModel::compartment(std::size_t i) const { return impl_->compartments.at(i).state; }
std::size_t FloodingModel::openingCount() const { return impl_->openings.size(); }
const std::string& FloodingModel::openingName(std::size_t i) const { return impl_->openings.at(i).name; }
double FloodingModel::openingFlow(std::size_t i) const { return impl_->openings.at(i).flow; }
double FloodingModel::seaInflowVolume() const { return impl_->sea_inflow; }
double FloodingModel::waterVolume() const {
  double v = 0.0;
  for (const auto& c : impl_->compartments) v += c.state.volume;
  return v;
}
double FloodingModel::compartmentCapacity(std::size_t i) const { return impl_->compartments.at(i).capacity; }
double FloodingModel::freeSurfaceArea(std::size_t i) const { return impl_->compartments.at(i).free_surface_area; }
void FloodingModel::setWaterVolume(std::size_t i, double volume) {
  impl_->compartments.at(i).state.volume = volume;
  impl_->compartments.at(i).solved_volume = -1.0;
}

int FloodingModel::openHole(const Vec3& point_mesh, double area, double time, double discharge_coefficient) {
  Impl& m = *impl_;
  const Vec3 p = m.mesh_to_body.toWorld(point_mesh);
  // The compartment that contains the point, else the nearest whose surface is within 1 % of its
  // size (contact points lie on the hull, a compartment's wall may be the hull's).
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m.compartments.size(); ++i) {
    const TriangleMesh& mesh = m.compartments[i].body_mesh;
    if (windingNumber(mesh, p) > 0.5) return addHole(static_cast<int>(i), p, area, time, discharge_coefficient);
    Vec3 lo, hi;
    mesh.boundingBox(lo, hi);
    const double d = distanceToSurface(mesh, p);
    if (d <= 0.01 * (hi - lo).norm() && d < best_distance) best = static_cast<int>(i), best_distance = d;
  }
  return best < 0 ? -1 : addHole(best, p, area, time, discharge_coefficient);
}

int FloodingModel::addHole(int compartment, const Vec3& point_body, double area, double time, double discharge_coefficient) {
  Impl& m = *impl_;
  Opening o;
  o.name = "hole" + std::to_string(m.openings.size() - m.declared_openings + 1);
  o.from = compartment;
  o.to = kSea;
  o.a = point_body;
  o.area = area;
  o.discharge_coefficient = discharge_coefficient;
  o.opens_at = time;
  o.hole = true;
  m.openings.push_back(o);
  return static_cast<int>(m.openings.size() - 1);
}

std::vector<std::string> FloodingModel::channelNames() const {
  std::vector<std::string> names;
  for (const CompartmentDef& d : impl_->def.compartments) {
    names.push_back(d.name + ".volume");
    names.push_back(d.name + ".level");
  }
  for (std::size_t i = 0; i < impl_->declared_openings; ++i) names.push_back(impl_->openings[i].name + ".flow");
  if (impl_->def.damage.enabled) {
    names.push_back("damage.holes");
    names.push_back("damage.flow");
  }
  return names;
}

void FloodingModel::channelValues(std::vector<double>& out) const {
  for (const Compartment& c : impl_->compartments) {
    out.push_back(c.state.volume);
    out.push_back(c.state.level);
  }
  for (std::size_t i = 0; i < impl_->declared_openings; ++i) out.push_back(impl_->openings[i].flow);
  if (impl_->def.damage.enabled) {
    double flow = 0.0;
    for (std::size_t i = impl_->declared_openings; i < impl_->openings.size(); ++i) flow += impl_->openings[i].flow;
    out.push_back(static_cast<double>(impl_->openings.size() - impl_->declared_openings));
    out.push_back(flow);
  }
}

TriangleMesh FloodingModel::waterMesh(std::size_t i, const Pose& body_pose) const {
  const Compartment& c = impl_->compartments.at(i);
  TriangleMesh out;
  out.name = impl_->def.compartments[i].name + " water";
  if (!(c.state.volume > 0.0)) return out;
  const double level = c.state.level;
  std::vector<Vec3> cut_points;  // the free surface's boundary, pairs of points
  const auto add = [&](const Vec3& a, const Vec3& b, const Vec3& d) {
    const int base = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), {a, b, d});
    out.triangles.push_back({base, base + 1, base + 2});
  };
  for (const auto& t : c.body_mesh.triangles) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = body_pose.toWorld(c.body_mesh.vertices[t[k]]);
    const bool below[3] = {p[0].z() < level, p[1].z() < level, p[2].z() < level};
    Vec3 q[4], cuts[2];
    int n = 0, m = 0;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      if (below[k]) q[n++] = p[k];
      if (below[k] != below[j]) {
        const double s = (level - p[k].z()) / (p[j].z() - p[k].z());
        q[n] = p[k] + s * (p[j] - p[k]);
        q[n].z() = level;
        cuts[m++] = q[n++];
      }
    }
    if (n >= 3) add(q[0], q[1], q[2]);
    if (n == 4) add(q[0], q[2], q[3]);
    if (m == 2) cut_points.insert(cut_points.end(), {cuts[0], cuts[1]});
  }
  if (cut_points.size() >= 4) {
    Vec3 centre = Vec3::Zero();
    for (const auto& v : cut_points) centre += v;
    centre /= static_cast<double>(cut_points.size());
    for (std::size_t k = 0; k + 1 < cut_points.size(); k += 2) {
      Vec3 a = cut_points[k], b = cut_points[k + 1];
      if ((a - centre).cross(b - centre).z() < 0.0) std::swap(a, b);  // free surface faces up
      add(centre, a, b);
    }
  }
  return out;
}

}  // namespace bhydro
