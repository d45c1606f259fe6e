// Validation cases of the flooding model (plugin/src/core/flooding, through the Simulation) with
// analytic answers (issue 10, docs/theory-flooding.md): Torricelli filling of a compartment in a
// body held fixed, and the lost-buoyancy draft of the 20 x 6 x 3 m box barge holed at the keel.
// The scenes are built in C++ (SceneDef), the same set-ups as tests/flooding_scene_test.cpp.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/ferry_compartments.h"
#include "bhydro/flooding.h"
#include "bhydro/hydro_world.h"
#include "bhydro/scene.h"
#include "reference/torricelli_filling.h"
#include "validation_case.h"

namespace bhydro::validation {
namespace {

// A box body from the "box" generator (length x beam, draft below and freeboard above the mesh
// origin, which is placed on calm water) holding one box compartment between lo and hi (mesh
// coordinates) with one orifice to the sea at `hole` (area m^2, C_d 0.6).
BodySceneDef holedBox(const std::string& name, double length, double beam, double draft, double freeboard,
                      double mass, const Vec3& lo, const Vec3& hi, const Vec3& hole, double area) {
  BodySceneDef b;
  b.name = name;
  b.mesh.generator = "box";
  b.mesh.params = {{"length", length}, {"beam", beam}, {"draft", draft}, {"freeboard", freeboard}};
  b.mass = mass;
  CompartmentDef c;
  c.name = "compartment";
  c.mesh = makeBoxBetween(lo, hi);
  b.flooding.compartments.push_back(c);
  OpeningDef o;
  o.name = "hole";
  o.from = c.name;
  o.position = hole;
  o.area = area;
  b.flooding.openings.push_back(o);
  b.flooding.validate(buildMesh(b.mesh), "validate case '" + name + "'");
  return b;
}

// A 6 x 6 x 4 m box held fixed (no free DOF) at 2 m draft, a 2 x 2 m compartment (A_c = 4 m^2)
// from the keel to 1 m above the sea, a hole a = 0.04 m^2 in its bottom at h_out = 2 m below calm
// water: its level against Torricelli (validation/reference/torricelli_filling.h).
Figure torricelli(const Options&) {
  Figure f;
  f.id = "flood_torricelli";
  f.title = "Torricelli filling of a compartment in a fixed body";
  const double a_c = 4.0, a = 0.04, cd = 0.6, h_out = 2.0;
  SceneDef scene;
  scene.source = "flood_torricelli";
  scene.dt = 0.01;
  scene.duration = 100.0;
  BodySceneDef body = holedBox("box", 6, 6, 2, 2, kDefaultDensity * 72, Vec3(-1, -1, -2), Vec3(1, 1, 1),
                               Vec3(0, 0, -2), a);
  body.free_dofs.fill(false);
  scene.bodies.push_back(body);
  Simulation sim(scene);
  reference::TorricelliFillingDef def;
  def.compartment_area = a_c, def.hole_area = a, def.discharge_coefficient = cd, def.hole_depth = h_out;
  def.sample_every = 50;
  const reference::TorricelliFilling r = reference::runTorricelliFilling(sim, def);
  Curve computed{"simulated level above the hole", {0.0}, {0.0}, "-"};
  Curve analytic{"Torricelli: h_out - (sqrt(h_out) - C_d a sqrt(2g) t / (2 A_c))^2", {0.0}, {0.0}, "--"};
  computed.x.insert(computed.x.end(), r.t.begin(), r.t.end());
  computed.y.insert(computed.y.end(), r.h.begin(), r.h.end());
  analytic.x.insert(analytic.x.end(), r.t.begin(), r.t.end());
  analytic.y.insert(analytic.y.end(), r.h_exact.begin(), r.h_exact.end());
  const double worst = r.worst_relative_error;
  const double conservation = std::abs(r.summed_flow_volume - r.volume) / r.volume;
  Panel p;
  p.title = "A_c = 4 m^2, a = 0.04 m^2, C_d = 0.6, h_out = 2 m, dt = 0.01 s";
  p.xlabel = "t (s)";
  p.ylabel = "water height above the hole h (m)";
  p.curves = {computed, analytic};
  f.panels.push_back(p);
  f.checks.push_back({"level h(t) vs Torricelli until 95 % full, max relative error", worst, 0.005});
  f.checks.push_back({"water conservation: sum of flow x dt vs the volume on board, relative", conservation, 1e-9});
  std::ostringstream c;
  c << "The level in the compartment follows Torricelli's law to within " << worst * 100
    << " % over the " << r.steps << " substeps until 95 % full (t = " << r.time
    << " s). The flows summed over the substeps equal the water on board "
       "to a relative "
    << conservation << " (the flooding model integrates each substep's volume exactly; docs/theory-flooding.md).";
  f.commentary = c.str();
  return f;
}

// The box barge 20 x 6 x 3 m at 1 m draft, a full-breadth midship compartment 4 m long open to
// the sea at the keel, released free in heave, roll and pitch: lost buoyancy (the intact
// waterplane less the compartment's carries the weight) gives the draft 1 x 20 / 16 = 1.25 m.
// Linear drag damps the motion (as in tests/flooding_scene_test.cpp: Bullet's velocity damping
// would bias the equilibrium).
Figure lostBuoyancy(const Options&) {
  Figure f;
  f.id = "flood_lost_buoyancy";
  f.title = "Lost buoyancy of a holed box barge 20 x 6 x 3 m";
  const double expected = 1.0 * 20.0 / 16.0, settle = 60.0;
  SceneDef scene;
  scene.source = "flood_lost_buoyancy";
  scene.dt = 0.02;
  scene.duration = settle;
  BodySceneDef body = holedBox("barge", 20, 6, 1, 2, kDefaultDensity * 120, Vec3(-2, -3, -1), Vec3(2, 3, 2),
                               Vec3(0, 0, -1), 1.0);
  body.cg = Vec3(0, 0, 0.5);
  body.free_dofs = {false, false, true, true, true, false};
  body.forces.drag = true;
  body.forces.drag_linear << 0, 0, 3e5, 1e6, 1e7, 0;
  scene.bodies.push_back(body);
  Simulation sim(scene);
  Curve draft{"simulated draft", {0.0}, {1.0}, "-"};
  int steps = 0;
  while (sim.time() < settle) {
    sim.step();
    if (++steps % 10 == 0) {
      draft.x.push_back(sim.time());
      draft.y.push_back(1.0 - sim.hydro().bodies()[0]->meshPose().position.z());
    }
  }
  const double settled = 1.0 - sim.hydro().bodies()[0]->meshPose().position.z();
  const double error = std::abs(settled - expected) / expected;
  Panel p;
  p.title = "intact draft 1 m, compartment 4 x 6 m open at the keel (hole 1 m^2)";
  p.xlabel = "t (s)";
  p.ylabel = "draft (m)";
  p.curves = {draft, Curve{"lost buoyancy: 1 x 20 / 16 = 1.25 m", {0.0, settle}, {expected, expected}, "--"}};
  f.panels.push_back(p);
  f.checks.push_back({"settled draft at t = 60 s vs 1.25 m, relative error", error, 0.005});
  std::ostringstream c;
  c << "The barge floods through the keel hole and sinks until the sea level inside the compartment "
       "equals the outside one; it settles to a draft of "
    << settled << " m against the lost-buoyancy answer 1.25 m (relative error " << error * 100
    << " %). The same damage computed statically by `bhydro stability` is in the GZ figure stab_gz_barge.";
  f.commentary = c.str();
  return f;
}

const bool registered_torricelli =
    registerCase({"flood_torricelli", "Torricelli filling of a compartment in a fixed body", torricelli});
const bool registered_lost_buoyancy =
    registerCase({"flood_lost_buoyancy", "lost-buoyancy draft of a holed box barge", lostBuoyancy});

}  // namespace
}  // namespace bhydro::validation
