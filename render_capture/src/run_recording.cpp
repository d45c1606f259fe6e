#include "bhydro_render_capture/run_recording.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "bhydro/error.h"

namespace bhydro::render {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

RunRecording readRunCsv(const std::string& path, const SceneLook& look, const std::vector<std::string>& channels) {
  std::ifstream in(path);
  if (!in) throw Error("run CSV '" + path + "': cannot be read");
  RunRecording run;
  run.source = path;
  std::string line;
  if (!std::getline(in, line)) throw Error("run CSV '" + path + "': empty (no header)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = splitCsv(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  auto find = [&](const std::string& name) -> std::size_t {
    const auto it = column.find(name);
    if (it == column.end())
      throw Error("run CSV '" + path + "': no column '" + name + "' (is it a run of this scene?)");
    return it->second;
  };
  const std::size_t time_column = find("time");
  struct BodyColumns {
    std::size_t position[3], velocity[3], angular[3], quat[4], rpy[3];
  };
  std::vector<BodyColumns> body_columns;
  for (const BodyLook& b : look.bodies) {
    BodyColumns c{};
    const char* p[] = {"x", "y", "z"};
    const char* v[] = {"vx", "vy", "vz"};
    const char* w[] = {"wx", "wy", "wz"};
    for (int k = 0; k < 3; ++k) {
      c.position[k] = find(b.name + "." + p[k]);
      c.velocity[k] = find(b.name + "." + v[k]);
      c.angular[k] = find(b.name + "." + w[k]);
    }
    if (column.count(b.name + ".qw")) {
      const char* q[] = {"qw", "qx", "qy", "qz"};
      for (int k = 0; k < 4; ++k) c.quat[k] = find(b.name + "." + q[k]);
    } else {
      run.exact_orientation = false;
      const char* r[] = {"roll", "pitch", "yaw"};
      for (int k = 0; k < 3; ++k) c.rpy[k] = find(b.name + "." + r[k]);
    }
    body_columns.push_back(c);
  }
  run.channel_names = channels;
  std::vector<long> channel_columns;
  for (const auto& name : channels) {
    const auto it = column.find(name);
    channel_columns.push_back(it == column.end() ? -1L : long(it->second));
  }
  std::vector<double> values;
  for (std::size_t row = 1; std::getline(in, line); ++row) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitCsv(line);
    const std::string where = "run CSV '" + path + "' line " + std::to_string(row + 1);
    if (fields.size() != header.size())
      throw Error(where + ": " + std::to_string(fields.size()) + " values, the header has " +
                  std::to_string(header.size()));
    values.resize(fields.size());
    auto value = [&](std::size_t i) {
      if (!std::isnan(values[i])) return values[i];
      const char* s = fields[i].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s, &end);
      if (end == s || *end != '\0' || !std::isfinite(v))
        throw Error(where + ": column '" + header[i] + "' is not a finite number ('" + fields[i] + "')");
      values[i] = v;
      return v;
    };
    std::fill(values.begin(), values.end(), std::nan(""));
    const double t = value(time_column);
    if (!run.time.empty() && !(t > run.time.back()))
      throw Error(where + ": time " + fields[time_column] + " does not increase");
    std::vector<BodyState> states;
    for (std::size_t b = 0; b < look.bodies.size(); ++b) {
      const BodyColumns& c = body_columns[b];
      BodyState s;
      for (int k = 0; k < 3; ++k) {
        s.pose.position[k] = value(c.position[k]);
        s.linear_velocity[k] = value(c.velocity[k]);
        s.angular_velocity[k] = value(c.angular[k]);
      }
      if (run.exact_orientation) {
        s.pose.orientation = Quat(value(c.quat[0]), value(c.quat[1]), value(c.quat[2]), value(c.quat[3]));
        if (std::abs(s.pose.orientation.norm() - 1.0) > 1e-6)
          throw Error(where + ": the quaternion " + look.bodies[b].name + ".q* is not a unit quaternion");
      } else {
        // Roll, pitch and yaw are of the mesh axes: body = mesh * (mesh -> body)^-1.
        const Quat mesh = quaternionFromRollPitchYaw(value(c.rpy[0]), value(c.rpy[1]), value(c.rpy[2]));
        s.pose.orientation = (mesh * look.bodies[b].mesh_to_body.orientation.inverse()).normalized();
      }
      states.push_back(s);
    }
    std::vector<double> extra;
    for (long c : channel_columns) extra.push_back(c < 0 ? std::nan("") : value(std::size_t(c)));
    run.time.push_back(t);
    run.states.push_back(std::move(states));
    run.channels.push_back(std::move(extra));
  }
  if (run.time.empty()) throw Error("run CSV '" + path + "': no rows");
  return run;
}

}  // namespace bhydro::render
