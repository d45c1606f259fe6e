// The results of a parameter sweep (bhydro sweep, docs/sweeps.md) and their HDF5 file:
//   /cases/<pointer> [C]            each case's value of every varied JSON pointer
//   /stats/<column>/<stat> [C]      mean, std, min, max, significant; [C][F] spectrum, [C][T] series
//   /stats/<column>/spectrum_omega  [F] rad/s, the spectrum's frequencies
//   /status [C]                     0 done, 1 failed, -1 not run yet
//   /errors [C]                     the message of a failed case ("" otherwise)
// Pure data and file I/O (no Bullet): the sweep runner (sweep.h) fills it.
#pragma once

#include <string>
#include <vector>

namespace bhydro {

struct SweepStat {
  std::string column;               // a CSV column, e.g. "buoy.z"
  std::string stat;                 // "mean", "std", "min", "max", "significant", "spectrum", "series"
  std::vector<std::vector<double>> values;  // [case][n]: n = 1 for the scalars; empty: not run or failed
};

struct SweepResults {
  std::vector<std::string> pointers;             // the varied JSON pointers, e.g. "/waves/amplitude"
  std::vector<std::vector<double>> case_values;  // [case][pointer]
  std::vector<int> status;                       // [case]: 0 done, 1 failed, -1 not run
  std::vector<std::string> errors;               // [case]
  std::vector<SweepStat> stats;
  std::vector<std::vector<double>> spectrum_omega;  // [stat index]: frequencies of each "spectrum"
  std::size_t caseCount() const { return case_values.size(); }
};

// Writes the file (through a temporary and a rename, so that an interrupted write leaves the
// previous file). Rows of different lengths ([C][...] stats) are padded with NaN, as are the rows
// of the cases not done.
void saveSweepResults(const SweepResults& results, const std::string& path);
// Reads a file saveSweepResults wrote: the values of `pointers`, and `stats` in the order of
// `requested` (column, stat pairs), the rows of cases not done empty (padding removed). Throws
// bhydro::Error naming the file and dataset.
SweepResults loadSweepResults(const std::string& path, const std::vector<std::string>& pointers,
                              const std::vector<std::pair<std::string, std::string>>& requested);

}  // namespace bhydro
