// bhydro sweep over MPI ranks (sweep_mpi.h).
#include "sweep_mpi.h"

#ifdef BHYDRO_HAVE_MPI
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "bhydro/error.h"
#include "mpi_session.h"

namespace bhydro::cli {
namespace {

// One outcome as doubles, for MPI: [case, stat count, then per stat: n, n values, m, m omegas].
// Doubles carry the values bit for bit; the case index and counts are exact below 2^53.
std::vector<double> packOutcome(std::size_t c, const SweepCaseOutcome& o) {
  std::vector<double> v{static_cast<double>(c), static_cast<double>(o.stats.size())};
  for (std::size_t s = 0; s < o.stats.size(); ++s) {
    v.push_back(static_cast<double>(o.stats[s].size()));
    v.insert(v.end(), o.stats[s].begin(), o.stats[s].end());
    v.push_back(static_cast<double>(o.spectrum_omega[s].size()));
    v.insert(v.end(), o.spectrum_omega[s].begin(), o.spectrum_omega[s].end());
  }
  return v;
}

std::size_t unpackOutcome(const std::vector<double>& v, SweepCaseOutcome& o) {
  std::size_t at = 0;
  auto take = [&](std::size_t n) {
    if (at + n > v.size()) throw Error("sweep over MPI: a truncated case message from a rank");
    std::vector<double> out(v.begin() + at, v.begin() + at + n);
    at += n;
    return out;
  };
  auto count = [&] { return static_cast<std::size_t>(take(1)[0]); };
  const std::size_t c = count();
  const std::size_t stats = count();
  o.stats.clear();
  o.spectrum_omega.clear();
  for (std::size_t s = 0; s < stats; ++s) {
    o.stats.push_back(take(count()));
    o.spectrum_omega.push_back(take(count()));
  }
  return c;
}

}  // namespace

SweepResults runSweepOverRanks(const SweepDef& sweep, const std::string& out_path, const SweepSettings& settings,
                               bool* is_root) {
  MpiSession mpi;
  *is_root = mpi.rank() == 0;
  // Every rank reads the scene; rank 0 alone opens the file. An error anywhere stops all ranks.
  std::unique_ptr<SweepCaseRunner> runner;
  SweepResults r;
  std::vector<double> todo;  // the pending cases, as doubles for the broadcast
  std::string error;
  try {
    runner = std::make_unique<SweepCaseRunner>(sweep);
    if (mpi.rank() == 0) {
      r = openSweepResults(sweep, out_path);
      for (std::size_t c : pendingSweepCases(r, settings.max_cases)) todo.push_back(static_cast<double>(c));
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (mpi.any(!error.empty())) {
    if (error.empty()) error = "sweep '" + sweep.source + "': stopped by an error on another MPI rank";
    throw Error(error);
  }
  mpi.broadcast(todo);
  std::vector<std::size_t> mine;
  for (std::size_t k = static_cast<std::size_t>(mpi.rank()); k < todo.size(); k += static_cast<std::size_t>(mpi.size()))
    mine.push_back(static_cast<std::size_t>(todo[k]));

  if (mpi.rank() != 0) {
    for (std::size_t c : mine) {
      const SweepCaseOutcome o = runner->run(c);
      mpi.send(packOutcome(c, o), o.error, 0);
    }
    return r;
  }

  // Rank 0: its own cases on a worker thread (no MPI calls there), the others' received here.
  const std::size_t C = r.caseCount();
  std::vector<bool> pending(C, false);
  for (double c : todo) pending[static_cast<std::size_t>(c)] = true;
  std::size_t finished = 0, failed = 0;  // of the cases not run now
  for (std::size_t c = 0; c < C; ++c)
    if (!pending[c] && r.status[c] != -1) {
      ++finished;
      if (r.status[c] == 1) ++failed;
    }
  std::mutex mutex;
  auto record = [&](std::size_t c, const SweepCaseOutcome& o) {
    std::lock_guard<std::mutex> lock(mutex);
    try {
      recordSweepCase(r, c, o);
      saveSweepResults(r, out_path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bhydro: error: %s\n", e.what());
      mpi.abort(1);  // the file cannot be written: no rank can go on usefully
    }
    ++finished;
    if (!o.error.empty()) ++failed;
    if (settings.progress) settings.progress(finished, C, failed);
  };
  std::thread own([&] {
    for (std::size_t c : mine) record(c, runner->run(c));
  });
  for (std::size_t k = mine.size(); k < todo.size(); ++k) {
    std::vector<double> values;
    SweepCaseOutcome o;
    mpi.receiveAny(values, o.error);
    const std::size_t c = unpackOutcome(values, o);
    record(c, o);
  }
  own.join();
  saveSweepResults(r, out_path);  // also when nothing was left to run
  return r;
}

}  // namespace bhydro::cli
#endif
