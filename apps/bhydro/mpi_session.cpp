// MPI for the bhydro program (mpi_session.h).
#include "mpi_session.h"

#include <chrono>
#include <cstdlib>
#include <thread>

#ifdef BHYDRO_HAVE_MPI
#include <mpi.h>
#endif

#include "bhydro/error.h"

namespace bhydro::cli {

bool mpiBuiltIn() {
#ifdef BHYDRO_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool launchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

#ifdef BHYDRO_HAVE_MPI
namespace {
constexpr int kTagValues = 1;
constexpr int kTagText = 2;
}  // namespace

MpiSession::MpiSession() {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw Error("MPI_Init_thread failed");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw Error("the MPI library does not allow threads (MPI_THREAD_FUNNELED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  // The ranks that finish first wait for the others in a polled barrier (napping, not spinning
  // as MPI_Finalize's own synchronisation would, on cores the others still need).
  MPI_Request barrier;
  MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
  for (int done = 0;;) {
    MPI_Test(&barrier, &done, MPI_STATUS_IGNORE);
    if (done) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  MPI_Finalize();
}

void MpiSession::broadcast(std::string& text) const {
  unsigned long long n = text.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(n);
  if (n > 0) MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

void MpiSession::broadcast(std::vector<double>& values) const {
  unsigned long long n = values.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  values.resize(n);
  if (n > 0) MPI_Bcast(values.data(), static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

bool MpiSession::any(bool flag) const {
  int local = flag ? 1 : 0, global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return global != 0;
}

void MpiSession::send(const std::vector<double>& values, const std::string& text, int dest) const {
  MPI_Send(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, dest, kTagValues, MPI_COMM_WORLD);
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, kTagText, MPI_COMM_WORLD);
}

int MpiSession::receiveAny(std::vector<double>& values, std::string& text) const {
  // Polled, with a nap between polls: a blocking MPI_Probe busy-waits in Open MPI and would take
  // a core from rank 0's own cases (its worker thread) while it waits for the other ranks.
  MPI_Status status;
  for (int arrived = 0;;) {
    MPI_Iprobe(MPI_ANY_SOURCE, kTagValues, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const int source = status.MPI_SOURCE;
  int n = 0;
  MPI_Get_count(&status, MPI_DOUBLE, &n);
  values.resize(n);
  MPI_Recv(values.data(), n, MPI_DOUBLE, source, kTagValues, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  // The text that source sent next (messages between two ranks with one tag keep their order).
  MPI_Probe(source, kTagText, MPI_COMM_WORLD, &status);
  MPI_Get_count(&status, MPI_CHAR, &n);
  text.assign(n, '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, source, kTagText, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return source;
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}
#endif

}  // namespace bhydro::cli
