// Response amplitude operators from simulation: one regular-wave run per frequency, ramped in,
// run to steady state, and analysed by FFT over whole periods (seed paper, "first order time
// simulation code results ... derived by spectral analysis of the time series").
#pragma once

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bhydro/scene.h"

namespace bhydro {

struct RaoSettings {
  std::vector<double> omega;      // rad/s, one run each
  double steepness = 0.01;        // H / lambda of each regular wave
  double amplitude = 0.0;         // m; when > 0, used instead of the steepness
  int periods = 10;               // periods analysed
  int ramp_periods = 5;           // start-up ramp
  int settle_periods = 25;        // run after the ramp before analysing
  int min_samples_per_period = 64;  // dt = T / n with n >= this and dt <= the scene's dt
  int threads = 0;                // 0: one per core
  // Analyse at the encounter frequency w - k U . e_beta of a body drifting with its mean velocity
  // U over the record (a body free in surge). Off for moored bodies: a slow oscillation on the
  // mooring is not a drift.
  bool encounter_frequency = false;
};

using Dof6 = std::array<double, 6>;

// Mean, first- and second-harmonic amplitude and phase per degree of freedom and frequency.
// Phases in degrees, relative to the incident-wave elevation at the world origin, for the time
// factor exp(-i w t) (docs/conventions.md): a response in phase with the elevation has phase 0.
struct HarmonicTable {
  std::vector<Dof6> mean, first_amplitude, first_phase_deg, second_amplitude, second_phase_deg;
};

struct BodyRaoResult {
  std::string name;
  HarmonicTable motion;           // displacement of the CG from its start (m), roll, pitch, yaw (rad)
  std::vector<Dof6> rao;          // first amplitude / A (translations), / (k A) (rotations)
  std::map<std::string, HarmonicTable> forces;  // per force component, N and N m
};

// A joint with a power take-off: its mean absorbed power and its relative motion per frequency.
struct JointRaoResult {
  std::string name;
  std::vector<double> mean_power;       // W, the mean of c v_rel^2 over the analysed periods
  std::vector<double> x_rel_amplitude;  // m or rad, first harmonic of the relative motion
  std::vector<double> x_rel_phase_deg;
};

struct RaoResult {
  std::vector<double> omega, wavenumber, wave_amplitude;
  double heading = 0.0;  // rad
  std::vector<BodyRaoResult> bodies;
  std::vector<JointRaoResult> joints;  // those with a power take-off
};

// Runs the cases (in parallel). The scene's waves are replaced by one regular wave per frequency
// (its heading kept when the scene has a regular wave). `progress` (optional) is called with the
// number of cases done.
RaoResult runRaoAnalysis(const SceneDef& scene, const RaoSettings& settings,
                         const std::function<void(int done, int total)>& progress = {});

}  // namespace bhydro
