// The difference-frequency QTF's cost against the first-order solves it is built from
// (issue 12's target: the QTF for 50 x 50 frequency pairs in at most 2x the cost of the 50
// first-order solves; docs/performance-bem.md, "QTF"). A freely floating vertical cylinder R = T = 1
// (32 around, 5 side rows, 3 keel rings: 480 immersed panels), 50 frequencies kR 0.1 to 2.5, one
// heading, irregular-frequency removal and the symmetries on (bhydro bem's defaults). Argument:
//   0  solveHydroDatabase: the 50 first-order solves, RAOs, far- and near-field drift (bhydro bem)
//   1  solveHydroDatabaseWithQtf: the same and the QTF from the same solves (bhydro bem --qtf)
//   2  solveDifferenceQtf alone: its own 50 solves and the pairs (the RAOs given)
//   3  solveHydroDatabase without the drift (BemOptions::drift off): the 50 first-order solves
//      and RAOs alone, the target's baseline
// Counter `qtf_pairs_s`: the pair sums alone (DifferenceQtfBuilder::finish). Threads: set
// OMP_NUM_THREADS (the figures in docs/performance-bem.md use 2).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "bhydro/bem_green_function.h"
#include "bhydro/bem_qtf.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/mesh_generators.h"
#include "bhydro/wetted_surface.h"

using namespace bhydro;

namespace {

TriangleMesh qtfCylinder() {
  CylinderSpec c;  // R = T = 1
  c.bottom_rings = 3;
  return makeVerticalCylinder(c);  // 32 around, 5 side rows
}

bem::BemOptions qtfOptions(const TriangleMesh& hull) {
  bem::BemOptions o;
  o.compute_limits = false;
  o.progress = false;
  for (int i = 0; i < 50; ++i) o.omega.push_back(std::sqrt((0.1 + 2.4 * i / 49.0) * 9.81));
  o.heading = {0.0};
  o.reference_point = Vec3(0.0, 0.0, -0.3);
  const double m = 1025.0 * computeHydrostatics(hull, o.reference_point).volume;
  o.mass.diagonal() << m, m, m, 0.25 * m, 0.25 * m, 0.25 * m;
  o.extra_stiffness(0, 0) = 100.0;  // a soft surge spring, N/m
  return o;
}

void BM_QtfCost(benchmark::State& state) {
  const TriangleMesh hull = qtfCylinder();
  bem::BemOptions o = qtfOptions(hull);
  (void)bem::waveTerms(1.0, 1.0);  // tables built outside the timing
  const int mode = int(state.range(0));
  const HydroDatabase raos = mode == 2 ? bem::solveHydroDatabase(hull, o) : HydroDatabase{};
  double pairs = 0.0;
  if (mode == 3) o.drift = false;
  for (auto _ : state) {
    if (mode == 0 || mode == 3) {
      const HydroDatabase db = bem::solveHydroDatabase(hull, o);
      benchmark::DoNotOptimize(db.added_mass[0](0, 0));
    } else if (mode == 1) {
      DifferenceQtf q;
      const HydroDatabase db = bem::solveHydroDatabaseWithQtf(hull, o, q);
      benchmark::DoNotOptimize(q.values[0][0][1][0]);
    } else {
      const DifferenceQtf q = bem::solveDifferenceQtf(hull, o, raos.rao);
      benchmark::DoNotOptimize(q.values[0][0][1][0]);
    }
  }
  // The pair sums alone, from one set of first-order solutions.
  {
    std::vector<WaterlineSegment> waterline;
    bem::BemSolver solver(bem::PanelMesh::fromTriangles(immersedMesh(hull, &waterline)), o);
    bem::DifferenceQtfBuilder builder(solver, o.omega, o.heading);
    const bem::FrequencyResult r = solver.solveFrequency(o.omega[0], o.heading);
    const bem::PanelVelocities v = bem::panelVelocities(solver, builder.gradient(), r);
    for (std::size_t w = 0; w < o.omega.size(); ++w) builder.add(w, r, v, {CVec6::Constant(Complex(0.1, 0.2))});
    const auto t0 = std::chrono::steady_clock::now();
    const DifferenceQtf q = builder.finish();
    pairs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(q.values[0][0][1][0]);
    state.counters["panels"] = double(solver.panels().count());
  }
  state.counters["qtf_pairs_s"] = pairs;
  state.counters["frequencies"] = double(o.omega.size());
}
BENCHMARK(BM_QtfCost)->Arg(3)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
