// bhydro sweep SWEEP.json --out RESULTS.h5 [--threads N] [--max-cases K] [--quiet]
// Parameter sweeps over a scene (docs/sweeps.md): the cases in parallel on this machine's cores
// or, under mpirun, over MPI ranks (sweep_mpi.h), a failed case recorded with its message, a
// rerun resuming from the cases the file holds.
#include <iostream>

#include "bhydro/error.h"
#include "bhydro/sweep.h"
#include "command_registry.h"
#include "mpi_session.h"
#include "sweep_mpi.h"

namespace bhydro::cli {
namespace {

struct Options {
  std::string sweep;
  std::string out;
  int threads = 0;
  long max_cases = -1;
  bool quiet = false;
};

int run(const Options& o) {
  const SweepDef sweep = loadSweep(o.sweep);
  SweepSettings s;
  s.threads = o.threads;
  s.max_cases = o.max_cases;
  if (!o.quiet)
    s.progress = [](std::size_t done, std::size_t total, std::size_t failed) {
      std::cerr << "\rbhydro sweep: " << done << "/" << total << " cases (" << failed << " failed)" << std::flush;
    };
  bool is_root = true;
  SweepResults r;
  if (launchedByMpi()) {
#ifdef BHYDRO_HAVE_MPI
    r = runSweepOverRanks(sweep, o.out, s, &is_root);
#else
    throw Error("bhydro sweep: started by an MPI launcher, but this bhydro was built without MPI "
                "(install libopenmpi-dev and rebuild); every rank would run the whole sweep");
#endif
  } else {
    r = runSweep(sweep, o.out, s);
  }
  if (!is_root) return 0;
  if (!o.quiet) std::cerr << "\n";
  std::size_t done = 0, failed = 0;
  for (std::size_t c = 0; c < r.caseCount(); ++c) {
    if (r.status[c] == 0) ++done;
    if (r.status[c] == 1) {
      ++failed;
      std::cerr << "bhydro: warning: case " << c << " failed: " << r.errors[c] << "\n";
    }
  }
  std::cout << "wrote " << o.out << ": " << r.caseCount() << " cases, " << done << " done, " << failed << " failed, "
            << r.caseCount() - done - failed << " not run\n";
  return 0;
}

const bool registered = registerCommand(
    {"sweep", "Run a scene over a grid of parameters, statistics into HDF5", [](CLI::App& app) -> CommandRunner {
       auto o = std::make_shared<Options>();
       app.footer(mpiBuiltIn()
                      ? "MPI: built in. `mpirun -n N bhydro sweep ...` deals the cases over N ranks (one case at a "
                        "time each), rank 0 writes the file; the same file as the threaded run."
                      : "MPI: not built in (this bhydro was built without libopenmpi-dev); sweeps run on the "
                        "threads of one machine.");
       app.add_option("sweep", o->sweep, "Sweep JSON file (docs/sweeps.md)")->required();
       app.add_option("--out", o->out, "Results HDF5 file (an existing one is resumed)")->required();
       app.add_option("--threads", o->threads, "Parallel cases (default: one per core; under MPI: one case at a time per rank)")->check(CLI::NonNegativeNumber);
       app.add_option("--max-cases", o->max_cases, "Run at most K new cases, then stop (a batch; rerun to go on)")
           ->check(CLI::NonNegativeNumber);
       app.add_flag("--quiet", o->quiet, "No progress on stderr");
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace bhydro::cli
