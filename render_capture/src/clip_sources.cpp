#include "bhydro_render_capture/clip_sources.h"

#include <algorithm>
#include <cmath>

#include "bhydro/error.h"

namespace bhydro::render {

LiveFrameSource::LiveFrameSource(Simulation& sim) : sim_(sim), look_(captureLook(sim)) {
  track_.push(sim_.time(), bodyStates(sim_));
}

Frame LiveFrameSource::frameAt(double t) {
  while (!track_.reaches(t)) {
    sim_.step();
    ++steps_;
    track_.push(sim_.time(), bodyStates(sim_));
  }
  Frame frame = frameFromStates(look_, sim_.scene(), track_.frameTime(t), track_.at(t));
  addSimulationState(sim_, frame);
  return frame;
}

ReplayFrameSource::ReplayFrameSource(Simulation& initial, const RunRecording& run)
    : sim_(initial), run_(run), look_(captureLook(initial)) {
  for (const auto& row : run_.states)
    if (row.size() != look_->bodies.size())
      throw Error("replay of '" + run_.source + "': the recording has another number of bodies than the scene");
  // The scene's initial state at its start time, as a live run begins, unless the first row is
  // already there.
  if (run_.time.front() > initial.time()) track_.push(initial.time(), bodyStates(initial));
  for (const auto& body : compartmentVolumeColumns(initial)) {
    volume_channels_.emplace_back();
    for (const auto& name : body) {
      const auto it = std::find(run_.channel_names.begin(), run_.channel_names.end(), name);
      volume_channels_.back().push_back(it == run_.channel_names.end() ? -1 : int(it - run_.channel_names.begin()));
    }
  }
}

Frame ReplayFrameSource::frameAt(double t) {
  while (!track_.reaches(t) && next_row_ < run_.time.size()) {
    track_.push(run_.time[next_row_], run_.states[next_row_]);
    ++next_row_;
  }
  if (!track_.reaches(t))
    throw Error("replay of '" + run_.source + "': the recording ends at t = " + std::to_string(run_.time.back()) +
                " s, before the frame at t = " + std::to_string(t) + " s");
  time_ = track_.frameTime(t);
  Frame frame = frameFromStates(look_, sim_.scene(), time_, track_.at(t));
  // The compartments' water: the volumes of the last row read (the one at or after t).
  const auto& bodies = sim_.hydro().bodies();
  for (std::size_t b = 0; b < volume_channels_.size() && b < bodies.size(); ++b) {
    auto* flooding = bodies[b]->findForceModel<FloodingModel>();
    if (!flooding) continue;
    if (next_row_ > 0)
      for (std::size_t c = 0; c < volume_channels_[b].size() && c < flooding->compartmentCount(); ++c) {
        const int k = volume_channels_[b][c];
        const double v = k >= 0 ? run_.channels[next_row_ - 1][k] : std::nan("");
        if (std::isfinite(v)) flooding->setWaterVolume(c, std::max(v, 0.0));
      }
    // The levels for those volumes at the frame's pose: endStep() without a pending substep
    // moves no water and only re-solves each compartment's free surface (flooding_model.cpp).
    ForceContext at_frame;
    at_frame.time = frame.time;
    at_frame.state = frame.bodies[b];
    flooding->endStep(at_frame);
    appendCompartmentWater(*flooding, frame.bodies[b].pose, frame.compartment_water);
  }
  return frame;
}

std::vector<std::string> replayChannels(const Simulation& sim) {
  std::vector<std::string> names;
  for (const auto& body : compartmentVolumeColumns(sim)) names.insert(names.end(), body.begin(), body.end());
  return names;
}

ClipReport renderClip(Simulation& sim, const ClipOptions& o) {
  const SceneDef& scene = sim.scene();
  const double duration = o.duration > 0.0 ? o.duration : scene.duration;
  if (!(duration > 0.0)) throw Error("render duration must be positive");
  if (!(o.start >= 0.0) || !std::isfinite(o.start)) throw Error("render start time must be finite and >= 0");
  // The physics runs start + duration seconds before the last frame: the scene's step limit.
  checkRunLength(scene, o.start + duration, "--start + --duration", false);
  RenderDef look = scene.render;
  if (o.pressure_view.value_or(look.pressure_view)) enablePressureRecording(sim);
  LiveFrameSource source(sim);
  return renderFrames(source, look, duration, o);
}

ClipReport renderReplay(Simulation& initial, const RunRecording& run, const ClipOptions& o) {
  if (!(o.start >= 0.0) || !std::isfinite(o.start)) throw Error("render start time must be finite and >= 0");
  const double duration = o.duration > 0.0 ? o.duration : run.time.back() - o.start;
  if (!(duration > 0.0))
    throw Error("replay of '" + run.source + "': --start " + std::to_string(o.start) + " s is not before its end at " +
                std::to_string(run.time.back()) + " s");
  ReplayFrameSource source(initial, run);
  RenderDef look = initial.scene().render;
  return renderFrames(source, look, duration, o);
}

}  // namespace bhydro::render
