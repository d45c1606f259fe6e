#include "bhydro_render_capture/frame_capture.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bhydro/froude_krylov_model.h"

namespace bhydro::render {

std::shared_ptr<const SceneLook> captureLook(const Simulation& sim) {
  auto look = std::make_shared<SceneLook>();
  const SceneDef& scene = sim.scene();
  look->title = !scene.render.title.empty() ? scene.render.title : std::filesystem::path(scene.source).stem().string();
  const auto& bodies = sim.hydro().bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodyLook b;
    b.name = bodies[i]->name();
    b.hull = std::make_shared<const TriangleMesh>(bodies[i]->hull());
    b.mesh_to_body = bodies[i]->meshToBody();
    if (i < scene.bodies.size()) b.color = sim.bodyDef(i).color;
    look->bodies.push_back(std::move(b));
  }
  for (const auto& s : sim.staticBodies()) {
    StaticLook l;
    l.name = s.def->name;
    l.mesh = std::make_shared<const TriangleMesh>(s.mesh);
    l.pose = s.pose;
    l.color = s.def->color;
    l.plane = s.def->shape == "plane";
    look->statics.push_back(std::move(l));
  }
  look->waves = std::make_shared<const WaveField>(sim.hydro().waves());
  look->water_depth = scene.water.depth;
  return look;
}

std::vector<BodyState> bodyStates(const Simulation& sim) {
  std::vector<BodyState> states;
  for (const auto& b : sim.hydro().bodies()) states.push_back(b->state());
  return states;
}

namespace {

HoleMarker holeAt(const Frame& frame, std::size_t body, const Vec3& point_mesh, double area) {
  // A disc of the hole's area.
  return {frame.meshPose(body).toWorld(point_mesh), std::sqrt(std::max(area, 0.0) / kPi)};
}

}  // namespace

Frame frameFromStates(const std::shared_ptr<const SceneLook>& look, const SceneDef& scene, double t,
                      std::vector<BodyState> states) {
  Frame frame;
  frame.scene = look;
  frame.time = t;
  frame.bodies = std::move(states);
  const std::size_t n = std::min({frame.bodies.size(), look->bodies.size(), scene.bodies.size()});
  for (std::size_t i = 0; i < n; ++i) {
    const Pose mesh_pose = frame.meshPose(i);
    // Mooring lines: taut when longer than the rest length (no rest length: the initial length,
    // so always drawn taut).
    for (const auto& sp : scene.bodies[i].springs) {
      if (!sp.point_to_point) continue;
      MooringLine line;
      line.anchor = sp.anchor;
      line.attach = mesh_pose.toWorld(sp.attach);
      line.taut = !sp.rest_length || (line.attach - sp.anchor).norm() > *sp.rest_length;
      frame.moorings.push_back(line);
    }
    for (const OpeningDef& o : scene.bodies[i].flooding.openings)
      if (o.to == "sea" && o.opens_at <= t && t < o.closes_at) frame.holes.push_back(holeAt(frame, i, o.position, o.area));
  }
  return frame;
}

void addSimulationState(const Simulation& sim, Frame& frame) {
  const auto& bodies = sim.hydro().bodies();
  const std::size_t n = std::min(bodies.size(), frame.bodies.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (const auto* flooding = bodies[i]->findForceModel<FloodingModel>())
      appendCompartmentWater(*flooding, frame.bodies[i].pose, frame.compartment_water);
  }
  for (const DamageHole& h : sim.damageHoles())
    if (h.body < n) frame.holes.push_back(holeAt(frame, h.body, h.point_mesh, h.area));
  bool recorded = false;
  std::vector<PressureLook> pressure(frame.bodies.size());
  for (std::size_t i = 0; i < n; ++i)
    if (auto* fk = bodies[i]->findForceModel<FroudeKrylovModel>()) {
      if (!fk->options().record_triangle_pressure && !fk->options().record_waterline) continue;
      recorded = true;
      pressure[i].triangle_pressure = fk->integrator().trianglePressure();
      pressure[i].waterline = fk->integrator().waterline();
    }
  if (recorded) {
    frame.has_pressure = true;
    frame.pressure = std::move(pressure);
  }
}

void appendCompartmentWater(const FloodingModel& flooding, const Pose& body_pose, TriangleMesh& all) {
  for (std::size_t c = 0; c < flooding.compartmentCount(); ++c) {
    if (!(flooding.compartment(c).volume > 0.0)) continue;
    const TriangleMesh w = flooding.waterMesh(c, body_pose);
    const int base = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), w.vertices.begin(), w.vertices.end());
    for (const auto& t : w.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
}

std::vector<std::vector<std::string>> compartmentVolumeColumns(const Simulation& sim) {
  std::vector<std::vector<std::string>> columns;
  const auto& bodies = sim.hydro().bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    columns.emplace_back();
    if (!bodies[i]->findForceModel<FloodingModel>() || i >= sim.scene().bodies.size()) continue;
    for (const auto& c : sim.bodyDef(i).flooding.compartments)
      columns.back().push_back(bodies[i]->name() + "." + c.name + ".volume");
  }
  return columns;
}

Frame captureFrame(const Simulation& sim, const std::shared_ptr<const SceneLook>& look) {
  Frame frame = frameFromStates(look, sim.scene(), sim.time(), bodyStates(sim));
  addSimulationState(sim, frame);
  return frame;
}

void enablePressureRecording(Simulation& sim) {
  for (auto& body : sim.hydro().bodies())
    if (auto* fk = body->findForceModel<FroudeKrylovModel>()) {
      fk->options().record_triangle_pressure = true;
      fk->options().record_waterline = true;
    }
}

}  // namespace bhydro::render
