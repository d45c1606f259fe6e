// MPI for the bhydro program: bhydro sweep under mpirun (sweep_mpi.cpp). MPI is optional at
// build time (find_package(MPI), BHYDRO_HAVE_MPI); without it these report that it is absent.
#pragma once

#include <string>
#include <vector>

namespace bhydro::cli {

// True when bhydro was built with MPI support.
bool mpiBuiltIn();
// True when this process was started by an MPI launcher (mpirun, mpiexec, srun): the launcher's
// environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK) is set.
bool launchedByMpi();

#ifdef BHYDRO_HAVE_MPI
// MPI_Init_thread (MPI_THREAD_FUNNELED: only the main thread calls MPI) for the life of the
// object, MPI_Finalize at its end.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Collective: rank 0's value on every rank.
  void broadcast(std::string& text) const;
  void broadcast(std::vector<double>& values) const;
  // Collective: true on every rank when `flag` is true on any.
  bool any(bool flag) const;
  // Point to point, tagged: doubles then text, received from any rank (the source returned;
  // waits by polling every 5 ms, leaving the core to the caller's other threads).
  void send(const std::vector<double>& values, const std::string& text, int dest) const;
  int receiveAny(std::vector<double>& values, std::string& text) const;
  // Ends every rank (a fatal error on one rank that the others cannot learn of).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};
#endif

}  // namespace bhydro::cli
