// Limits on the size of the work and the magnitude of inputs, checked before the work starts
// (docs/cli.md and docs/scene-format.md, "Limits"). Anything beyond them is refused with an
// Error naming the input and the limit, so that a hostile or mistyped value answers at once
// instead of hanging, exhausting memory or integrating nonsense.
#pragma once

#include <cstddef>

namespace bhydro::limits {

// Steps of dt in one run (scene duration / dt, `run --duration`, `render --start + --duration`).
constexpr double kMaxSteps = 1e8;
// Triangles of one mesh file or generated mesh.
constexpr std::size_t kMaxMeshTriangles = 1000000;
// Resolution of one direction of a mesh generator (n_lat, n_lon, nx, circumferential, ...).
constexpr int kMaxGeneratorResolution = 2000;
// Immersed panels of one panel (BEM) solve: the dense influence matrices take about
// kBemBytesPerPanelSquared * N^2 bytes (two complex N x N matrices, their LU and the refinement).
constexpr std::size_t kMaxBemPanels = 10000;
constexpr double kBemBytesPerPanelSquared = 4.0 * 16.0;
// Frequencies of one panel solve or RAO sweep.
constexpr std::size_t kMaxFrequencies = 10000;
// m, largest coordinate of a body's or static's position; beyond kWarnCoordinate (m) a warning
// says that float rendering and wave phases lose precision there.
constexpr double kMaxCoordinate = 1e8;
constexpr double kWarnCoordinate = 1e5;
// m/s and rad/s, largest initial speed and spin of a body (no wave, fall or ship gets near).
constexpr double kMaxSpeed = 1000.0;
constexpr double kMaxAngularSpeed = 100.0;
// Wave steepness H / lambda above which a regular wave has broken (Michell 1893: 0.142 ~ 1/7),
// and the steepness above which a warning says the linear kinematics are stretched.
constexpr double kBreakingSteepness = 1.0 / 7.0;
constexpr double kWarnSteepness = 1.0 / 10.0;
// Runtime: the hydrodynamic acceleration of a body's hull (the force models' wrench and
// gravity, at the hull point farthest from the CG) above this many g stops the run.
constexpr double kMaxAccelerationG = 50.0;
// Runtime: the dt check at water entry asks for the heave and pitch natural periods to span at
// least this many steps (semi-implicit Euler is stable for omega dt < 2; this is omega dt <= 0.5).
constexpr double kMinStepsPerNaturalPeriod = 4.0 * 3.14159265358979323846;

}  // namespace bhydro::limits
