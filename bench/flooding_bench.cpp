// Cost of flooding per compartment per substep (issue 10 target: <= 5 us for a 200-triangle
// compartment mesh with two openings, one core): the level solve at a new pose, the weight, two
// orifice/door flows with the sea's pressure, the limiter and the volume update.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bhydro/compartment_geometry.h"
#include "bhydro/flooding.h"
#include "bhydro/mesh_generators.h"

namespace {

using namespace bhydro;

// A 4 x 6 x 3 m box compartment of 188 triangles (5 x 4 x 2 panels per side).
TriangleMesh compartmentMesh() {
  TriangleMesh m = makeBox(4.0, 6.0, 1.5, 1.5, 5, 4, 2);
  m.translate(Vec3(0, 0, -0.5));
  return m;
}

FloodingDef definition() {
  FloodingDef def;
  CompartmentDef c;
  c.name = "hold";
  c.mesh = compartmentMesh();
  c.water_volume = 20.0;
  def.compartments.push_back(c);
  OpeningDef hole;
  hole.name = "hole";
  hole.from = "hold";
  hole.position = Vec3(0, -3, -1.5);
  hole.area = 0.2;
  def.openings.push_back(hole);
  OpeningDef door;
  door.name = "door";
  door.from = "hold";
  door.position = Vec3(2, 0, 0);
  door.area = 1.0;
  door.height = 1.0;
  def.openings.push_back(door);
  return def;
}

// One substep: compute() at a new pose (rolling and heaving in a regular beam wave), endStep().
void BM_FloodingSubstep(benchmark::State& state) {
  FloodingDef def = definition();
  def.openings.resize(static_cast<std::size_t>(state.range(0)));  // 2: the target case; 0: the water alone
  FloodingModel model(def, Pose{}, kDefaultDensity, kDefaultGravity);
  const WaveField waves = WaveField::regular({}, 1.0, 0.8, 0.5 * kPi);
  ForceContext c;
  c.waves = &waves;
  c.dt = 0.01;
  // As HydroWorld does: compute() at the substep's start, endStep() with the state at its end,
  // which is the next substep's start.
  const auto pose_at = [](double t) {
    Pose p;
    p.position = Vec3(0, 0, 0.3 * std::sin(0.7 * t));
    p.orientation = Quat(Eigen::AngleAxisd(0.2 * std::sin(0.5 * t), Vec3::UnitX()));
    return p;
  };
  long i = 0;
  c.state.pose = pose_at(0.0);
  for (auto _ : state) {
    const double t = 0.01 * static_cast<double>(i++);
    c.time = t;
    benchmark::DoNotOptimize(model.compute(c));
    c.time = t + c.dt;
    c.state.pose = pose_at(c.time);
    model.endStep(c);
  }
  state.counters["triangles"] = static_cast<double>(compartmentMesh().triangleCount());
  state.counters["volume"] = model.compartment(0).volume;
}
BENCHMARK(BM_FloodingSubstep)->Arg(2)->Arg(0)->Unit(benchmark::kMicrosecond);

// The clip pass alone (volume and free-surface area), the unit of the level solve.
void BM_ClipBelowLevel(benchmark::State& state) {
  const TriangleMesh mesh = compartmentMesh();
  double level = -0.3;
  for (auto _ : state) {
    level = level > 0.5 ? -0.3 : level + 1e-4;
    benchmark::DoNotOptimize(clipBelowLevel(mesh.vertices, mesh.triangles, level, state.range(0) != 0));
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangleCount());
}
BENCHMARK(BM_ClipBelowLevel)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
