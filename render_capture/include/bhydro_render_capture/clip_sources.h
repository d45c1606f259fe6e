// The two sources of a clip's frames: a Simulation stepped as the clip goes (live), and a
// recorded run read back (replay). Both feed their body states through one StateTrack and build
// frames with frameFromStates(), so that a replay of a run's CSV (written with every step, at
// full precision) draws the live clip's frames bit for bit.
#pragma once

#include <memory>

#include "bhydro/scene.h"
#include "bhydro_render/clip_renderer.h"
#include "bhydro_render_capture/frame_capture.h"
#include "bhydro_render_capture/run_recording.h"

namespace bhydro::render {

// Steps the simulation until it reaches each frame's time; the frame's body states are
// interpolated between the last two steps at the frame's time.
class LiveFrameSource : public FrameSource {
 public:
  explicit LiveFrameSource(Simulation& sim);
  const std::shared_ptr<const SceneLook>& look() const override { return look_; }
  Frame frameAt(double t) override;
  long steps() const override { return steps_; }
  double time() const override { return sim_.time(); }

 private:
  Simulation& sim_;
  std::shared_ptr<const SceneLook> look_;
  StateTrack track_;
  long steps_ = 0;
};

// Reads a recorded run: the initial state (from the scene, at t = 0) then the rows. The
// simulation gives the look and the initial state: it is never stepped. When the recording has
// the compartments' water volumes (channels named as compartmentVolumeColumns() says), its
// flooding models are set to the volumes of the row at or after each frame's time, and the
// compartment water is drawn. Times after the last row are an Error naming the file.
class ReplayFrameSource : public FrameSource {
 public:
  ReplayFrameSource(Simulation& initial, const RunRecording& run);
  const std::shared_ptr<const SceneLook>& look() const override { return look_; }
  Frame frameAt(double t) override;
  double time() const override { return time_; }

 private:
  Simulation& sim_;
  const RunRecording& run_;
  std::vector<std::vector<int>> volume_channels_;  // per body, per compartment: index in run_.channels, or -1
  std::shared_ptr<const SceneLook> look_;
  StateTrack track_;
  std::size_t next_row_ = 0;  // rows pushed into the track so far
  double time_ = 0.0;
};

// Runs the simulation and films it (bhydro render SCENE): options.duration defaults to the
// scene's; the run's length is checked against the scene's step limit.
ClipReport renderClip(Simulation& sim, const ClipOptions& options);

// Films a recorded run without simulating it (bhydro render --replay RUN.csv --scene SCENE):
// `initial` is the scene's simulation as built, never stepped (only its compartments' water is
// set from the recording); options.duration defaults to the recording's end minus options.start.
// Read the recording with replayChannels(initial) to draw the compartments' water.
ClipReport renderReplay(Simulation& initial, const RunRecording& run, const ClipOptions& options);

// The channels a replay of `sim`'s scene uses beyond the body states: every compartment's volume.
std::vector<std::string> replayChannels(const Simulation& sim);

}  // namespace bhydro::render
