// Shared by the sweep tests (sweep_test.cpp, sweep_mpi_test.cpp): a cheap scene and the
// bit-for-bit comparison of two sweeps' results.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "bhydro/sweep.h"

namespace bhydro::test {

// A coarse cylinder ("buoy") in a regular wave, `duration` s: cheap.
inline std::string sweepTestScene(const std::string& duration) {
  return R"({
  "waves": {"type": "regular", "amplitude": 0.2, "omega": 2.0},
  "bodies": [{"name": "buoy",
              "mesh": {"generator": "cylinder", "radius": 1.0, "draft": 1.0, "freeboard": 0.5,
                       "circumferential": 12, "side_submerged": 2, "side_above": 1, "bottom_rings": 1, "deck_rings": 1},
              "mass": 3220.0, "cg": [0, 0, -0.6], "gyration": [0.55, 0.55, 0.7]}],
  "dt": 0.01, "duration": )" + duration + R"(, "output_interval": 0.02
})";
}

// The same cases, statuses, messages and statistics, bit for bit.
inline void expectSameSweepResults(const SweepResults& a, const SweepResults& b, const std::string& what = "") {
  EXPECT_EQ(a.case_values, b.case_values) << what;
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.errors, b.errors) << what;
  ASSERT_EQ(a.stats.size(), b.stats.size()) << what;
  for (std::size_t s = 0; s < a.stats.size(); ++s) {
    EXPECT_EQ(a.stats[s].values, b.stats[s].values) << what << ": " << a.stats[s].column << " " << a.stats[s].stat;
    EXPECT_EQ(a.spectrum_omega[s], b.spectrum_omega[s]) << what;
  }
}

}  // namespace bhydro::test
