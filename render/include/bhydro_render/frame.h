// A frame description: everything the renderer draws, as plain data (no Bullet, no Simulation).
// What stays the same over a clip (hull meshes, colours, static bodies, the wave field, the
// water depth, the title) is a SceneLook, made once and shared by every Frame; what moves (body
// poses and velocities, mooring lines, compartment water, holes, pressures) is in the Frame.
// A live render (a Simulation being stepped) and a replay of a recorded run (bhydro render
// --replay) both hand the renderer Frames; render_capture/ builds them from a Simulation.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bhydro/mesh.h"
#include "bhydro/types.h"
#include "bhydro/waves.h"
#include "bhydro/wetted_surface.h"

namespace bhydro::render {

// A floating body's looks.
struct BodyLook {
  std::string name;                               // the scene's body name (cameras and traces use it)
  std::shared_ptr<const TriangleMesh> hull;       // body axes: origin at the CG, principal axes
  Pose mesh_to_body;                              // the mesh's own coordinates -> body axes
  std::array<float, 3> color = {0.8f, 0.4f, 0.1f};  // display RGB in [0, 1] (the mesh's own vertex colours win)
};

// A static body (sea bed, pier, quay): never moves.
struct StaticLook {
  std::string name;
  std::shared_ptr<const TriangleMesh> mesh;       // the shape's own axes
  Pose pose;                                      // its place in the world
  std::array<float, 3> color = {0.5f, 0.5f, 0.5f};  // display RGB in [0, 1]
  bool plane = false;                             // a "plane" shape (a sea bed below calm water)
};

// What stays the same over a clip.
struct SceneLook {
  std::string title;                              // the clip's title (render.title or the scene's name)
  std::vector<BodyLook> bodies;
  std::vector<StaticLook> statics;
  std::shared_ptr<const WaveField> waves;         // the simulated sea (calm when null)
  double water_depth = std::numeric_limits<double>::infinity();  // m, the scene's water depth

  // The index of the body called `name`, or -1.
  int bodyIndex(const std::string& name) const;
};

// A point-to-point spring (a mooring line) between an anchor and a body.
struct MooringLine {
  Vec3 anchor = Vec3::Zero();                     // m, world
  Vec3 attach = Vec3::Zero();                     // m, world: the point on the body
  bool taut = true;                               // longer than its rest length (or no rest length)
};

// A hole open to the sea, drawn as a dark disc.
struct HoleMarker {
  Vec3 position = Vec3::Zero();                   // m, world
  double radius = 0.0;                            // m, of a circle of the hole's area
};

// The engineer's view of a body: its hull triangles' mean pressures (recorded by the
// Froude-Krylov model) and its clipped waterline.
struct PressureLook {
  std::vector<double> triangle_pressure;          // Pa, one per hull triangle; empty: not recorded
  std::vector<WaterlineSegment> waterline;        // m, world
};

// One moment of a run.
struct Frame {
  std::shared_ptr<const SceneLook> scene;         // set once for a clip
  double time = 0.0;                              // s, simulated time (the sea is drawn at it)
  std::vector<BodyState> bodies;                  // per SceneLook body: CG pose, velocities (world axes)
  std::vector<MooringLine> moorings;
  TriangleMesh compartment_water;                 // world axes: the water inside flooded compartments
  std::vector<HoleMarker> holes;
  bool has_pressure = false;                      // `pressure` filled (the run recorded pressures)
  std::vector<PressureLook> pressure;             // per SceneLook body when has_pressure

  // The pose of body i's mesh coordinates in the world (world <- body <- mesh).
  Pose meshPose(std::size_t i) const;
};

// The state between two samples a (at w = 0) and b (at w = 1): positions and velocities linear,
// orientation by spherical linear interpolation. w outside (0, 1) gives a copy of a or b.
BodyState interpolateState(const BodyState& a, const BodyState& b, double w);

// The last two samples of a run's body states, fed in time order (live: after every physics
// step; replay: every CSV row), and the states between them at a frame's time. A live clip and
// the replay of its CSV go through this one class, so that equal samples give equal frames.
class StateTrack {
 public:
  // Samples closer than this (s) to a frame time count as at it.
  static constexpr double kTimeTolerance = 1e-9;
  void push(double time, const std::vector<BodyState>& states);
  bool empty() const { return count_ == 0; }
  // The last sample reaches t: sampling at t needs no later sample.
  bool reaches(double t) const { return count_ > 0 && last_time_ >= t - kTimeTolerance; }
  double lastTime() const { return last_time_; }
  // The time a frame at t is drawn at: the last sample's own time when t is within the
  // tolerance of it (so that the sea is drawn at exactly the time the bodies are at), else t.
  double frameTime(double t) const { return count_ > 0 && std::abs(t - last_time_) <= kTimeTolerance ? last_time_ : t; }
  // States at t, between the last two samples (the last one when t is at or after it, the only
  // one when there is one).
  std::vector<BodyState> at(double t) const;

 private:
  int count_ = 0;
  double prev_time_ = 0.0, last_time_ = 0.0;
  std::vector<BodyState> prev_, last_;
};

}  // namespace bhydro::render
