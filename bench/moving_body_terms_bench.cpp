// Cost per body per substep of the moving body's second-order disturbance terms
// (MovingBodyTermsModel, quadratic_velocity "complete"; issue 12 target: <= 15 us with 1000
// panels and 100 wave components), beside the quadratic velocity model of "total" on the same
// table for the ratio.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bhydro/moving_body_terms_model.h"
#include "bhydro/quadratic_velocity_model.h"

namespace {

using namespace bhydro;

// A synthetic panel table: n panels on a hemisphere of radius 5 m, smooth velocities and
// potentials, 8 frequencies and 24 headings, one waterline edge per 10 panels.
PanelVelocityTable syntheticTable(int n) {
  PanelVelocityTable t;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n * 7.0, b = 0.5 * kPi * (i + 0.5) / n;
    const Vec3 normal(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), -std::sin(b));
    t.normal.push_back(normal);
    t.centroid.push_back(5.0 * normal);
    t.area.push_back(2 * kPi * 25.0 / n);
  }
  for (int w = 1; w <= 8; ++w) t.omega.push_back(0.3 * w);
  for (int h = 0; h < 24; ++h) t.heading.push_back(-kPi + 2 * kPi * h / 24);
  const Eigen::Index N = n;
  for (std::size_t w = 0; w < t.omega.size(); ++w) {
    std::vector<Eigen::MatrixXcd> d, r;
    std::vector<Eigen::VectorXcd> p;
    for (std::size_t h = 0; h < t.heading.size(); ++h) {
      d.push_back(Eigen::MatrixXcd::Constant(N, 3, std::polar(0.3, 0.1 * double(h))));
      p.push_back(Eigen::VectorXcd::Constant(N, std::polar(0.5, 0.2 * double(w))));
    }
    for (int k = 0; k < 6; ++k) r.push_back(Eigen::MatrixXcd::Constant(N, 3, std::polar(0.2, 0.3 * k)));
    t.diffraction.push_back(d);
    t.radiation.push_back(r);
    t.diffraction_potential.push_back(p);
    t.radiation_potential.push_back(Eigen::MatrixXcd::Constant(N, 6, std::polar(0.4, 0.5)));
  }
  for (int e = 0; e < n / 10; ++e) {
    const double a0 = 2 * kPi * e / (n / 10), a1 = 2 * kPi * (e + 1) / (n / 10);
    t.waterline.push_back({std::size_t(e), Vec3(5 * std::cos(a0), 5 * std::sin(a0), 0.0),
                           Vec3(5 * std::cos(a1), 5 * std::sin(a1), 0.0), Vec3(std::cos(a0), std::sin(a0), 0.0)});
  }
  return t;
}

WaveField sea(int components) {
  IrregularSeaDef def;
  def.components = components;
  def.spreading_s = 5.0;
  return WaveField(WaveFieldSettings{}, discretiseIrregularSea(def, kInfiniteDepth));
}

ForceContext movingState(const WaveField& waves) {
  ForceContext c;
  c.waves = &waves;
  c.state.pose.position = Vec3(3.0, 1.0, -0.5);
  c.state.pose.orientation = quaternionFromRollPitchYaw(0.02, 0.01, 0.4);
  c.state.linear_velocity = Vec3(0.3, 0.1, 0.2);
  c.state.angular_velocity = Vec3(0.01, 0.02, 0.0);
  c.dt = 0.01;
  return c;
}

// compute() and endStep() of one substep: what HydroWorld calls per body.
template <class Model>
void runSubsteps(benchmark::State& state, Model& model, const WaveField& waves) {
  ForceContext c = movingState(waves);
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.compute(c));
    c.time += c.dt;
    model.endStep(c);
  }
}

void BM_MovingBodyTermsSubstep(benchmark::State& state) {
  const WaveField waves = sea(int(state.range(1)));
  MovingBodyTermsOptions o;
  o.radiation_omega = 1.2;
  o.added_mass_inf = Mat6::Identity() * 1000.0;
  MovingBodyTermsModel model(syntheticTable(int(state.range(0))), waves, o);
  runSubsteps(state, model, waves);
}
BENCHMARK(BM_MovingBodyTermsSubstep)->Args({1000, 100})->Args({1000, 1})->Unit(benchmark::kMicrosecond);

// The "total" model's velocity and waterline terms on the same table, for the ratio.
void BM_QuadraticVelocitySubstep(benchmark::State& state) {
  const WaveField waves = sea(int(state.range(1)));
  QuadraticVelocityModel model(syntheticTable(int(state.range(0))), waves, kDefaultDensity, 1.2);
  runSubsteps(state, model, waves);
}
BENCHMARK(BM_QuadraticVelocitySubstep)->Args({1000, 100})->Unit(benchmark::kMicrosecond);

}  // namespace
