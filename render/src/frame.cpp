#include "bhydro_render/frame.h"

#include <algorithm>

namespace bhydro::render {

int SceneLook::bodyIndex(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

Pose Frame::meshPose(std::size_t i) const {
  // world <- body <- mesh, as FloatingBody::meshPose().
  const Pose& body = bodies[i].pose;
  const Pose& mesh_to_body = scene->bodies[i].mesh_to_body;
  Pose p;
  p.orientation = body.orientation * mesh_to_body.orientation;
  p.position = body.position + body.orientation * mesh_to_body.position;
  return p;
}

BodyState interpolateState(const BodyState& a, const BodyState& b, double w) {
  if (!(w > 0.0)) return a;
  if (!(w < 1.0)) return b;
  BodyState s;
  s.pose.position = a.pose.position + w * (b.pose.position - a.pose.position);
  // Shoemake's slerp (SIGGRAPH 1985) along the shorter arc (Eigen's slerp takes it).
  s.pose.orientation = a.pose.orientation.slerp(w, b.pose.orientation).normalized();
  s.linear_velocity = a.linear_velocity + w * (b.linear_velocity - a.linear_velocity);
  s.angular_velocity = a.angular_velocity + w * (b.angular_velocity - a.angular_velocity);
  return s;
}

void StateTrack::push(double time, const std::vector<BodyState>& states) {
  prev_time_ = last_time_;
  prev_.swap(last_);
  last_time_ = time;
  last_ = states;
  ++count_;
}

std::vector<BodyState> StateTrack::at(double t) const {
  if (count_ < 2 || t >= last_time_ - kTimeTolerance) return last_;
  const double span = last_time_ - prev_time_;
  const double w = span > 0.0 ? (t - prev_time_) / span : 1.0;
  std::vector<BodyState> out(last_.size());
  for (std::size_t i = 0; i < last_.size() && i < prev_.size(); ++i) out[i] = interpolateState(prev_[i], last_[i], w);
  return out;
}

}  // namespace bhydro::render
