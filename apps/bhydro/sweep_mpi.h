// bhydro sweep over MPI ranks (docs/sweeps.md): the cases dealt round-robin to the ranks, rank 0
// (which also runs its share) gathering every outcome into the one results file.
#pragma once

#include "bhydro/sweep.h"

namespace bhydro::cli {

#ifdef BHYDRO_HAVE_MPI
// Collective over MPI_COMM_WORLD (initialises and finalises MPI). Rank 0 resumes or starts the
// file, deals the pending cases (case k of the list to rank k mod size), runs its own on a thread
// while it receives the others', and writes the file after every case, as runSweep does: the
// file is the same, bit for bit, as the threaded run's for any number of ranks. One case at a
// time on each rank. `*is_root` tells the caller whether it is rank 0 (the returned results
// are complete only there).
SweepResults runSweepOverRanks(const SweepDef& sweep, const std::string& out_path, const SweepSettings& settings,
                               bool* is_root);
#endif

}  // namespace bhydro::cli
