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
  // (v_end - v_start) / duration of the CG's velocity and the angular velocity (world axes) over
  // the analysed window, m/s^2 and rad/s^2: zero in a steady state (the window is whole periods);
  // else the slow transient of a soft mooring, whose linear inertia and radiation forces bias the
  // forces' means (docs/theory.md, "Measuring the drift of a moored body").
  std::vector<Dof6> mean_acceleration;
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

// The mean wave force (second-order drift) on body `body` in case i, N and N m about the CG,
// world axes: the sum of the means of the potential-flow components (froude_krylov, diffraction,
// radiation_memory, added_mass, quadratic_velocity, moving_body_terms; not the springs, moorings,
// drag or damping that balance it), plus added_mass_zero * mean_acceleration, which takes out the
// linear inertia and radiation forces of a slow transient still decaying in the window (for
// w -> 0 they are -A(0) times its acceleration; docs/theory.md, "Measuring the drift of a moored
// body"). added_mass_zero: A(0) about the CG (the database's), or zero for no correction.
Dof6 meanWaveForce(const BodyRaoResult& body, std::size_t i, const Mat6& added_mass_zero);

}  // namespace bhydro
