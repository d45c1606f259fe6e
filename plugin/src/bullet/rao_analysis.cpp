#include "bhydro/rao_analysis.h"

#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "bhydro/error.h"
#include "bhydro/spectral_analysis.h"

namespace bhydro {
namespace {

struct CaseResult {
  std::vector<HarmonicTable> motion;                        // per body, one row
  std::vector<Dof6> mean_acceleration;                      // per body
  std::vector<std::map<std::string, HarmonicTable>> forces;  // per body
  std::vector<std::string> joints;                           // with a power take-off
  std::vector<double> mean_power;                            // W, per joint
  std::vector<std::complex<double>> x_rel;                   // per joint, first harmonic
};

void appendRow(HarmonicTable& t, const std::array<Harmonics, 6>& h) {
  Dof6 mean, a1, p1, a2, p2;
  for (int i = 0; i < 6; ++i) {
    mean[i] = h[i].mean;
    a1[i] = std::abs(h[i].first);
    p1[i] = std::arg(h[i].first) * 180.0 / kPi;
    a2[i] = std::abs(h[i].second);
    p2[i] = std::arg(h[i].second) * 180.0 / kPi;
  }
  t.mean.push_back(mean);
  t.first_amplitude.push_back(a1);
  t.first_phase_deg.push_back(p1);
  t.second_amplitude.push_back(a2);
  t.second_phase_deg.push_back(p2);
}

// Harmonics at the encounter frequency w_e over the record (`cycles` of it); complex amplitudes
// measured with t = 0 at time t0 are shifted to the world clock.
std::array<Harmonics, 6> analyse(const std::array<std::vector<double>, 6>& series, double cycles, double omega_e,
                                 double t0) {
  std::array<Harmonics, 6> out;
  const std::complex<double> shift1 = std::polar(1.0, omega_e * t0), shift2 = std::polar(1.0, 2.0 * omega_e * t0);
  for (int i = 0; i < 6; ++i) {
    out[i] = analyseHarmonicsAt(series[i], cycles);
    out[i].first *= shift1;
    out[i].second *= shift2;
  }
  return out;
}

// A body drifting with mean velocity U meets the wave at w_e = w - k U . (cos b, sin b) (the
// Doppler shift): fitted from the CG's mean velocity over the record.
double encounterFrequency(const std::array<std::vector<double>, 6>& motion, double dt, double omega, double k,
                          double heading) {
  const std::size_t n = motion[0].size();
  if (n < 2) return omega;
  const double duration = dt * static_cast<double>(n - 1);
  const double ux = (motion[0].back() - motion[0].front()) / duration;
  const double uy = (motion[1].back() - motion[1].front()) / duration;
  return omega - k * (ux * std::cos(heading) + uy * std::sin(heading));
}

CaseResult runCase(const SceneDef& base, const RaoSettings& s, double omega, double amplitude, double heading) {
  SceneDef scene = base;
  const double T = 2.0 * kPi / omega;
  const int n = std::max(s.min_samples_per_period, static_cast<int>(std::ceil(T / base.dt - 1e-9)));
  scene.dt = T / n;
  scene.waves = WavesDef{};
  scene.waves.type = "regular";
  scene.waves.amplitude = amplitude;
  scene.waves.omega = omega;
  scene.waves.heading_deg = heading * 180.0 / kPi;
  scene.waves.ramp_s = s.ramp_periods * T;
  scene.waves.above_water = base.waves.above_water;
  Simulation sim(scene);
  auto& bodies = sim.hydro().bodies();
  const std::size_t nb = bodies.size();
  std::vector<Vec3> start(nb);
  for (std::size_t b = 0; b < nb; ++b) start[b] = bodies[b]->state().pose.position;
  const long lead = static_cast<long>(s.ramp_periods + s.settle_periods) * n;
  const long window = static_cast<long>(s.periods) * n;
  for (long i = 0; i < lead; ++i) sim.step();
  const double t_start = sim.time();
  auto velocities = [&](std::size_t b) {
    const BodyState st = bodies[b]->state();
    Dof6 v;
    for (int k = 0; k < 3; ++k) {
      v[k] = st.linear_velocity[k];
      v[3 + k] = st.angular_velocity[k];
    }
    return v;
  };
  std::vector<Dof6> v_start(nb);
  for (std::size_t b = 0; b < nb; ++b) v_start[b] = velocities(b);
  std::vector<std::array<std::vector<double>, 6>> motion(nb);
  std::vector<std::map<std::string, std::array<std::vector<double>, 6>>> forces(nb);
  std::vector<const BodyCoupling*> ptos;
  for (const auto& c : sim.hydro().couplings())
    if (std::isfinite(c->channel("power"))) ptos.push_back(c.get());
  std::vector<double> power_sum(ptos.size(), 0.0);
  std::vector<std::vector<double>> x_rel(ptos.size());
  for (long i = 0; i < window; ++i) {
    sim.step();
    for (std::size_t j = 0; j < ptos.size(); ++j) {
      power_sum[j] += ptos[j]->channel("power");
      x_rel[j].push_back(ptos[j]->channel("x_rel"));
    }
    for (std::size_t b = 0; b < nb; ++b) {
      const FloatingBody& body = *bodies[b];
      const BodyState st = body.state();
      const Vec3 d = st.pose.position - start[b];
      const Vec3 rpy = rollPitchYawFromQuaternion(body.meshPose().orientation);
      for (int k = 0; k < 3; ++k) {
        motion[b][k].push_back(d[k]);
        motion[b][3 + k].push_back(rpy[k]);
      }
      for (const auto& [name, w] : body.lastWrenches()) {
        auto& f = forces[b][name];
        for (int k = 0; k < 3; ++k) {
          f[k].push_back(w.force[k]);
          f[3 + k].push_back(w.moment[k]);
        }
      }
    }
  }
  CaseResult r;
  r.motion.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const Dof6 v_end = velocities(b);
    Dof6 a;
    for (int k = 0; k < 6; ++k) a[k] = (v_end[k] - v_start[b][k]) / (sim.time() - t_start);
    r.mean_acceleration.push_back(a);
  }
  r.forces.resize(nb);
  const double dt = scene.dt;
  const double k = solveDispersion(omega, scene.water.depth, scene.water.gravity);
  for (std::size_t b = 0; b < nb; ++b) {
    // A body that drifts (free in surge) responds at the encounter frequency.
    const double we = s.encounter_frequency ? encounterFrequency(motion[b], dt, omega, k, heading) : omega;
    const double cycles = s.periods * we / omega;
    // Motion sample j is at t_start + (j + 1) dt; a force sample is the force of the substep that
    // led to it, evaluated at its start, t_start + j dt.
    appendRow(r.motion[b], analyse(motion[b], cycles, we, t_start + dt));
    for (const auto& [name, series] : forces[b]) appendRow(r.forces[b][name], analyse(series, cycles, we, t_start));
  }
  // The PTO's power and x_rel of sample j are those of the substep's start, t_start + j dt.
  for (std::size_t j = 0; j < ptos.size(); ++j) {
    r.joints.push_back(ptos[j]->name());
    r.mean_power.push_back(power_sum[j] / static_cast<double>(window));
    r.x_rel.push_back(analyseHarmonicsAt(x_rel[j], s.periods).first * std::polar(1.0, omega * t_start));
  }
  return r;
}

void appendTable(HarmonicTable& into, const HarmonicTable& row) {
  into.mean.push_back(row.mean.at(0));
  into.first_amplitude.push_back(row.first_amplitude.at(0));
  into.first_phase_deg.push_back(row.first_phase_deg.at(0));
  into.second_amplitude.push_back(row.second_amplitude.at(0));
  into.second_phase_deg.push_back(row.second_phase_deg.at(0));
}

}  // namespace

Dof6 meanWaveForce(const BodyRaoResult& body, std::size_t i, const Mat6& added_mass_zero) {
  // The added mass (A(inf), implicit in HydroWorld) belongs to it: its rotation with the body is
  // Pinkster's alpha x F1 of the -A(inf) x'' force (docs/theory.md, "Second-order terms of a
  // moving body"), and without it a floating body's drift is wrong by that much (0.19 against 0.60
  // rho g A^2 R on a hemisphere at its heave resonance).
  static const char* const kWaveComponents[] = {"froude_krylov",      "diffraction",       "radiation_memory",
                                                "added_mass",         "quadratic_velocity", "moving_body_terms"};
  Vec6 mean = Vec6::Zero();
  for (const char* name : kWaveComponents) {
    const auto it = body.forces.find(name);
    if (it == body.forces.end()) continue;
    for (int k = 0; k < 6; ++k) mean[k] += it->second.mean.at(i)[k];
  }
  if (i < body.mean_acceleration.size()) {
    Vec6 a;
    for (int k = 0; k < 6; ++k) a[k] = body.mean_acceleration[i][k];
    mean += added_mass_zero * a;
  }
  Dof6 out;
  for (int k = 0; k < 6; ++k) out[k] = mean[k];
  return out;
}

RaoResult runRaoAnalysis(const SceneDef& scene, const RaoSettings& s,
                         const std::function<void(int, int)>& progress) {
  if (s.omega.empty()) throw Error("RAO analysis: no frequencies given");
  for (std::size_t i = 0; i < s.omega.size(); ++i)
    if (!(s.omega[i] > 0.0) || !std::isfinite(s.omega[i])) throw Error("RAO analysis: frequencies must be positive");
  if (!(s.steepness > 0.0 && s.steepness < 0.142) && !(s.amplitude > 0.0))
    throw Error("RAO analysis: steepness H/lambda must be in (0, 1/7)");
  if (s.periods < 1 || s.ramp_periods < 0 || s.settle_periods < 0) throw Error("RAO analysis: periods must be >= 1");
  if (scene.bodies.empty()) throw Error("scene '" + scene.source + "' has no bodies to analyse");
  RaoResult out;
  out.heading = scene.waves.type == "regular" ? scene.waves.heading_deg * kPi / 180.0 : 0.0;
  for (double w : s.omega) {
    const double k = solveDispersion(w, scene.water.depth, scene.water.gravity);
    out.omega.push_back(w);
    out.wavenumber.push_back(k);
    out.wave_amplitude.push_back(s.amplitude > 0.0 ? s.amplitude : 0.5 * s.steepness * 2.0 * kPi / k);
  }
  const int total = static_cast<int>(s.omega.size());
  std::vector<CaseResult> cases(total);
  std::vector<std::string> errors(total);
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  const int threads = std::max(1, std::min(total, s.threads > 0 ? s.threads
                                                                 : static_cast<int>(std::thread::hardware_concurrency())));
  auto worker = [&] {
    for (int i = next++; i < total; i = next++) {
      try {
        cases[i] = runCase(scene, s, out.omega[i], out.wave_amplitude[i], out.heading);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d, total);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (int i = 0; i < total; ++i)
    if (!errors[i].empty()) throw Error("RAO case omega = " + std::to_string(out.omega[i]) + " rad/s: " + errors[i]);
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    BodyRaoResult br;
    br.name = scene.bodies[b].name;
    for (int i = 0; i < total; ++i) {
      appendTable(br.motion, cases[i].motion[b]);
      Dof6 rao;
      for (int k = 0; k < 6; ++k)
        rao[k] = br.motion.first_amplitude.back()[k] /
                 (out.wave_amplitude[i] * (k < 3 ? 1.0 : out.wavenumber[i]));
      br.rao.push_back(rao);
      br.mean_acceleration.push_back(cases[i].mean_acceleration[b]);
      for (const auto& [name, row] : cases[i].forces[b]) appendTable(br.forces[name], row);
    }
    out.bodies.push_back(std::move(br));
  }
  for (std::size_t j = 0; j < cases.front().joints.size(); ++j) {
    JointRaoResult jr;
    jr.name = cases.front().joints[j];
    for (int i = 0; i < total; ++i) {
      jr.mean_power.push_back(cases[i].mean_power[j]);
      jr.x_rel_amplitude.push_back(std::abs(cases[i].x_rel[j]));
      jr.x_rel_phase_deg.push_back(std::arg(cases[i].x_rel[j]) * 180.0 / kPi);
    }
    out.joints.push_back(std::move(jr));
  }
  return out;
}

}  // namespace bhydro
