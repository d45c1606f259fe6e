// Cost per substep of the slow-drift force (issue 12 target: Newman's approximation <= 5 us per
// body with 100 components), beside the diffraction force of the same sea and database size (an
// existing per-step cost measured in the same run, for the ratio under load), and the full QTF's
// O(N^2) double sum.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bhydro/diffraction_model.h"
#include "bhydro/second_order_model.h"

namespace {

using namespace bhydro;

// 24 headings round the circle, 60 frequencies, mean drift and diffraction on every entry.
HydroDatabase syntheticDatabase() {
  HydroDatabase db;
  db.source = "synthetic";
  for (int i = 1; i <= 60; ++i) db.omega.push_back(0.05 * i);
  for (int h = 0; h <= 24; ++h) db.heading.push_back(-kPi + 2 * kPi * h / 24);
  db.added_mass.assign(db.omega.size(), Mat6::Zero());
  db.damping.assign(db.omega.size(), Mat6::Zero());
  for (std::size_t h = 0; h < db.heading.size(); ++h) {
    std::vector<CVec6> row;
    std::vector<Vec6> drift;
    for (double w : db.omega) {
      row.push_back(CVec6::Constant(std::polar(1000.0 * w, 0.1 * double(h))));
      drift.push_back(Vec6::Constant(500.0 * w * w * std::cos(db.heading[h])));
    }
    db.diffraction.push_back(row);
    db.drift_near_field.push_back(drift);
  }
  return db;
}

WaveField sea(int components, double spreading) {
  IrregularSeaDef s;
  s.components = components;
  s.spreading_s = spreading;
  return WaveField(WaveFieldSettings{}, discretiseIrregularSea(s, kInfiniteDepth));
}

ForceContext context(const WaveField& waves) {
  ForceContext c;
  c.waves = &waves;
  c.state.pose.position = Vec3(3.0, 1.0, -0.5);
  c.state.pose.orientation = quaternionFromRollPitchYaw(0.02, 0.01, 0.4);
  return c;
}

void BM_NewmanSubstep(benchmark::State& state) {
  const WaveField waves = sea(int(state.range(0)), 5.0);
  SecondOrderModel model = SecondOrderModel::newman(syntheticDatabase(), waves);
  ForceContext c = context(waves);
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.compute(c));
    c.time += 0.01;
  }
}
BENCHMARK(BM_NewmanSubstep)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_DiffractionSubstepSameSea(benchmark::State& state) {
  const WaveField waves = sea(int(state.range(0)), 5.0);
  DiffractionModel model(syntheticDatabase(), waves);
  ForceContext c = context(waves);
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.compute(c));
    c.time += 0.01;
  }
}
BENCHMARK(BM_DiffractionSubstepSameSea)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_QtfSubstep(benchmark::State& state) {
  const WaveField waves = sea(int(state.range(0)), 0.0);  // long-crested: the QTF's unidirectional pairs
  std::vector<double> omega;
  for (int i = 1; i <= 50; ++i) omega.push_back(0.06 * i);
  DifferenceQtf qtf = emptyDifferenceQtf(omega, {0.0, kPi / 4, kPi / 2});
  for (auto& per_heading : qtf.values)
    for (std::size_t i = 0; i < omega.size(); ++i)
      for (std::size_t j = 0; j < omega.size(); ++j)
        per_heading[i][j] = CVec6::Constant(std::polar(100.0 * (omega[i] + omega[j]), omega[i] - omega[j]));
  SecondOrderModel model = SecondOrderModel::fromQtf(qtf, waves);
  ForceContext c = context(waves);
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.compute(c));
    c.time += 0.01;
  }
}
BENCHMARK(BM_QtfSubstep)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace
