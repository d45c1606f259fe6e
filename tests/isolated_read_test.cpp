// tryInChildProcess (plugin/src/core/database/isolated_read.cpp): a reader of untrusted files is
// tried in a forked child first, so that a crash inside a third-party parser is a bhydro::Error
// naming the file, and the reader's own errors keep their messages (issue 15).
#include "../plugin/src/core/database/isolated_read.h"

#include <gtest/gtest.h>

#include <csignal>
#include <new>
#include <string>
#include <thread>
#include <chrono>

#include "bhydro/error.h"
#include "test_support.h"

namespace bhydro {
namespace {

using test::contains;
using test::errorOf;

TEST(IsolatedReadTest, ASuccessfulReadRunsAgainInThisProcess) {
  int runs_here = 0;
  tryInChildProcess("good.h5", "BEMIO HDF5", [&] { ++runs_here; });
  // The child's increment is in its own copy of the memory: here only the second run counts.
  EXPECT_EQ(runs_here, 1);
}

TEST(IsolatedReadTest, TheReadersErrorKeepsItsMessageAndTheReadDoesNotRunHere) {
  int runs_here = 0;
  const std::string message = errorOf([&] {
    tryInChildProcess("bad.h5", "BEMIO HDF5", [&] {
      ++runs_here;
      throw Error("HDF5 file 'bad.h5', dataset '/simulation_parameters/rho': missing");
    });
  });
  EXPECT_EQ(message, "HDF5 file 'bad.h5', dataset '/simulation_parameters/rho': missing");
  EXPECT_EQ(runs_here, 0);
}

TEST(IsolatedReadTest, ACrashInTheReaderIsAnErrorNamingTheFile) {
  int runs_here = 0;
  const std::string message = errorOf([&] {
    tryInChildProcess("crash.nc", "Capytaine NetCDF", [&] {
      ++runs_here;
      std::raise(SIGABRT);  // what a third-party parser's failed assertion does
    });
  });
  EXPECT_TRUE(contains(message, "Capytaine NetCDF file 'crash.nc'")) << message;
  EXPECT_TRUE(contains(message, "signal " + std::to_string(SIGABRT))) << message;
  EXPECT_EQ(runs_here, 0);
}

TEST(IsolatedReadTest, AReaderPastTheTimeLimitIsStoppedWithAnError) {
  int runs_here = 0;
  const std::string message = errorOf([&] {
    tryInChildProcess(
        "slow.nc", "Capytaine NetCDF",
        [&] {
          ++runs_here;
          std::this_thread::sleep_for(std::chrono::seconds(30));
        },
        1);
  });
  EXPECT_TRUE(contains(message, "Capytaine NetCDF file 'slow.nc' is malformed: reading it took longer than 1 s")) << message;
  EXPECT_EQ(runs_here, 0);
}

TEST(IsolatedReadTest, AnotherExceptionIsAnErrorNamingTheFile) {
  const std::string message = errorOf([] {
    tryInChildProcess("huge.h5", "BEMIO HDF5", [] { throw std::bad_alloc(); });
  });
  EXPECT_TRUE(contains(message, "BEMIO HDF5 file 'huge.h5' could not be read")) << message;
}

}  // namespace
}  // namespace bhydro
