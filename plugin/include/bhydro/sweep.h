// Parameter sweeps (bhydro sweep, docs/sweeps.md): one scene, some of its numbers varied over a
// grid (or zipped lists), each case run to its end and reduced to statistics of CSV columns.
// Cases are independent, so a case's results do not depend on which thread ran it or in what
// order: the file is the same for any number of threads.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bhydro/sweep_results.h"

namespace bhydro {

struct SweepOutputDef {
  std::string column;              // a CSV column of bhydro run, e.g. "buoy.z"
  std::vector<std::string> stats;  // "mean", "std", "min", "max", "significant", "spectrum", "series"
};

struct SweepDef {
  std::string source;                         // the sweep file, for messages
  std::string scene_path;                     // resolved against the sweep file's folder
  std::vector<std::string> pointers;          // JSON pointers into the scene (RFC 6901)
  std::vector<std::vector<double>> values;    // [pointer]: the values each takes
  bool zip = false;                           // pair the lists (equal lengths) instead of the full grid
  std::vector<SweepOutputDef> outputs;
  double skip_s = 0.0;                        // s, start of the record discarded before the statistics
};

// Parses SWEEP.json: {"scene": path, "vary": {pointer: [numbers], ...}, "zip": bool,
// "outputs": [{"column", "stats": [...]}], "skip_s": s}. Every unknown key or bad value is an
// Error naming the file and the key.
SweepDef parseSweep(const std::string& json_text, const std::string& source, const std::string& base_dir = ".");
SweepDef loadSweep(const std::string& path);

// The cases, [case][pointer]: the full grid (the last pointer varying fastest) or the zipped lists.
std::vector<std::vector<double>> sweepCases(const SweepDef& sweep);

struct SweepSettings {
  int threads = 0;            // parallel cases; 0: one per core
  long max_cases = -1;        // run at most this many new cases, then stop (>= 0; for batches and tests)
  // Called after each finished case with (cases done or failed so far, total); may be empty.
  std::function<void(std::size_t done, std::size_t total, std::size_t failed)> progress;
};

// One case's outcome: what the runner records in the results (and what an MPI rank sends to
// rank 0 in bhydro sweep).
struct SweepCaseOutcome {
  std::string error;                                // "" done; else why the case failed
  std::vector<std::vector<double>> stats;           // [stat index] (outputs' stats in order); empty on failure
  std::vector<std::vector<double>> spectrum_omega;  // [stat index]: rad/s of a "spectrum", else empty
};

// Runs single cases of a sweep: the scene file read once (an Error if it cannot be read); run()
// never throws for a failing case, it returns the message in the outcome. Thread-safe (const).
class SweepCaseRunner {
 public:
  explicit SweepCaseRunner(const SweepDef& sweep);
  SweepCaseOutcome run(std::size_t case_index) const;
  const std::vector<std::vector<double>>& cases() const { return cases_; }

 private:
  const SweepDef& sweep_;
  std::string scene_text_;  // the scene's JSON
  std::string base_dir_;
  std::vector<std::vector<double>> cases_;
};

// The pieces of runSweep for runners that spread cases over processes (bhydro sweep under MPI):
// the results file resumed (its done cases kept; a file of another sweep is an Error) or started;
// the cases left to run (not done, at most max_cases of them when >= 0); one outcome recorded.
SweepResults openSweepResults(const SweepDef& sweep, const std::string& out_path);
std::vector<std::size_t> pendingSweepCases(const SweepResults& results, long max_cases = -1);
void recordSweepCase(SweepResults& results, std::size_t case_index, const SweepCaseOutcome& outcome);

// Runs the cases not yet done in `out_path` (a rerun resumes: the file's done cases are kept; a
// file of another sweep is an error) and writes the file after every case. A case that fails
// (bad parameter, unstable run, unknown column) is recorded with its message; the others go on.
SweepResults runSweep(const SweepDef& sweep, const std::string& out_path, const SweepSettings& settings = {});

}  // namespace bhydro
