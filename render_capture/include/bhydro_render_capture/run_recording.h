// A recorded run read back: the body states of each row of the CSV that `bhydro run` writes
// (bhydro/csv_recorder.h, docs/file-formats.md), for a replay (bhydro render --replay) or an
// export (bhydro export).
#pragma once

#include <string>
#include <vector>

#include "bhydro_render/frame.h"

namespace bhydro::render {

struct RunRecording {
  std::string source;                             // the file, for messages
  std::vector<double> time;                       // s, one per row, increasing
  std::vector<std::vector<BodyState>> states;     // per row, per body of the look
  bool exact_orientation = true;                  // from the quaternion columns (not roll/pitch/yaw)
  std::vector<std::string> channel_names;         // further columns asked for (e.g. NAME.COMPARTMENT.volume)
  std::vector<std::vector<double>> channels;      // per row, per channel name; NaN where the file lacks it
};

// Reads the columns of the look's bodies from a CSV of `bhydro run`: NAME.x, .y, .z, .vx .. .wz
// and the body axes' quaternion NAME.qw, .qx, .qy, .qz (older files without it: the mesh axes'
// NAME.roll, .pitch, .yaw). Throws bhydro::Error naming the file and the column, or the row,
// for a missing column, a short row, a value that is not a finite number, or times that do not
// increase.
// `channels`: further columns to read when the file has them (the compartments' water volumes).
RunRecording readRunCsv(const std::string& path, const SceneLook& look, const std::vector<std::string>& channels = {});

}  // namespace bhydro::render
