// Time series of a simulation as CSV: time, then per body NAME.x, .y, .z (CG, m), .roll, .pitch,
// .yaw (rad, of the mesh axes, docs/conventions.md), .vx, .vy, .vz (m/s), .wx, .wy, .wz (rad/s,
// world axes), .qw, .qx, .qy, .qz (unit quaternion of the body axes: principal axes at the CG), and
// per force component NAME.COMPONENT.fx, .fy, .fz, .mx, .my, .mz (N, N m; world axes, about the CG),
// then each force model's own channels NAME.CHANNEL (ForceModel::channelNames(), e.g. a
// compartment's NAME.hold.volume), and last per joint with a power take-off JOINT.x_rel, .v_rel
// (m, m/s or rad, rad/s), .force (N or N m), .power (W), .energy and .work (J; bhydro/joints.h).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "bhydro/hydro_world.h"

namespace bhydro {

class CsvRecorder {
 public:
  // The column set is fixed from the bodies and force models present now.
  explicit CsvRecorder(const HydroWorld& world);
  const std::vector<std::string>& columns() const { return columns_; }
  void writeHeader(std::ostream& out) const;
  // One row for the world's current state and last substep's wrenches, every value with 17
  // significant digits (it reads back to the same double).
  void writeRow(std::ostream& out) const;
  std::vector<double> row() const;

 private:
  const HydroWorld& world_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> components_;  // per body, in column order
};

}  // namespace bhydro
