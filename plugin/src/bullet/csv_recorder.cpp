#include "bhydro/csv_recorder.h"

#include <cstdio>

namespace bhydro {
namespace {

std::vector<std::string> componentNames(const FloatingBody& b) {
  std::vector<std::string> names;
  for (const auto& m : b.forceModels()) {
    bool seen = false;
    for (const auto& n : names) seen |= n == m->name();
    if (!seen) names.push_back(m->name());
  }
  return names;
}

}  // namespace

CsvRecorder::CsvRecorder(const HydroWorld& world) : world_(world) {
  columns_.push_back("time");
  static const char* kinematic[] = {"x",  "y",  "z",  "roll", "pitch", "yaw", "vx", "vy",
                                    "vz", "wx", "wy", "wz", "qw",   "qx",    "qy",  "qz"};
  static const char* wrench[] = {"fx", "fy", "fz", "mx", "my", "mz"};
  for (const auto& b : world.bodies()) {
    for (const char* k : kinematic) columns_.push_back(b->name() + "." + k);
    components_.push_back(componentNames(*b));
    for (const auto& c : components_.back())
      for (const char* w : wrench) columns_.push_back(b->name() + "." + c + "." + w);
    // The models' own channels (a compartment's volume and level, an opening's flow, ...).
    for (const auto& m : b->forceModels())
      for (const auto& channel : m->channelNames()) columns_.push_back(b->name() + "." + channel);
  }
  for (const auto& c : world.couplings())
    for (const auto& channel : c->channelNames()) columns_.push_back(c->name() + "." + channel);
}

void CsvRecorder::writeHeader(std::ostream& out) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) out << (i ? "," : "") << columns_[i];
  out << "\n";
}

std::vector<double> CsvRecorder::row() const {
  std::vector<double> r;
  r.reserve(columns_.size());
  r.push_back(world_.time());
  for (std::size_t bi = 0; bi < world_.bodies().size(); ++bi) {
    const FloatingBody& b = *world_.bodies()[bi];
    const BodyState s = b.state();
    // Roll, pitch and yaw of the mesh axes (what the user placed with orientation_deg).
    const Vec3 rpy = rollPitchYawFromQuaternion(b.meshPose().orientation);
    for (int i = 0; i < 3; ++i) r.push_back(s.pose.position[i]);
    for (int i = 0; i < 3; ++i) r.push_back(rpy[i]);
    for (int i = 0; i < 3; ++i) r.push_back(s.linear_velocity[i]);
    for (int i = 0; i < 3; ++i) r.push_back(s.angular_velocity[i]);
    // The body axes' orientation as a unit quaternion: what a replay (bhydro render --replay,
    // bhydro export) needs exactly, without the Euler angles' round trip.
    const Quat& q = s.pose.orientation;
    for (double c : {q.w(), q.x(), q.y(), q.z()}) r.push_back(c);
    for (const auto& c : components_[bi]) {
      Wrench w;
      for (const auto& [name, value] : b.lastWrenches())
        if (name == c) w = value;
      for (int i = 0; i < 3; ++i) r.push_back(w.force[i]);
      for (int i = 0; i < 3; ++i) r.push_back(w.moment[i]);
    }
    for (const auto& m : b.forceModels()) m->channelValues(r);
  }
  for (const auto& c : world_.couplings()) c->channelValues(r);
  return r;
}

void CsvRecorder::writeRow(std::ostream& out) const {
  const std::vector<double> r = row();
  char buf[32];
  for (std::size_t i = 0; i < r.size(); ++i) {
    // 17 significant digits: every double reads back to the same bits, so that a replay of the
    // CSV draws exactly the states of the run.
    std::snprintf(buf, sizeof buf, "%.17g", r[i]);
    out << (i ? "," : "") << buf;
  }
  out << "\n";
}

}  // namespace bhydro
