// Shared by the tests of bhydro under mpirun (sweep_mpi_test.cpp, bem_mpi_test.cpp).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "test_support.h"

namespace bhydro::test {

// `mpirun -n RANKS bhydro ARGS`: as root Open MPI needs the two OMPI variables, and
// --oversubscribe starts more ranks than free cores.
inline std::string mpirunCli(int ranks, const std::string& args) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n " +
         std::to_string(ranks) + " " + cliPath() + " " + args + " 2>&1";
}

// mpirun is on PATH and bhydro was built with MPI (its `sweep --help` says so).
inline bool mpiUsable() {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) return false;
  return runCli("sweep --help").output.find("MPI: built in") != std::string::npos;
}

// Runs a shell command; its exit code, and its output into *output.
inline int runCommand(const std::string& command, std::string* output = nullptr) {
  std::string text;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) text.append(buffer, n);
  const int status = pclose(pipe);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace bhydro::test
