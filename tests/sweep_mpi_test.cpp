// bhydro sweep over MPI ranks (apps/bhydro/sweep_mpi.cpp): the file of 1 rank, 2 ranks and the
// threaded run hold the same datasets bit for bit; a failed case is recorded while the others
// finish; an interrupted MPI sweep resumes to the same file. Skipped (ctest reports it skipped)
// when mpirun is absent or bhydro was built without MPI.
#include <gtest/gtest.h>

#include "bhydro/sweep.h"
#include "mpi_test_support.h"
#include "sweep_test_support.h"

namespace bhydro {
namespace {

// Mass -5 is refused by the scene parser: cases 1, 3 and 5 fail.
const char* kSweep = R"({"scene": "scene.json", "vary": {"/waves/amplitude": [0.1, 0.2, 0.3], "/bodies/0/mass": [3220, -5]},
  "outputs": [{"column": "buoy.z", "stats": ["mean", "std", "min", "max", "significant", "series"]},
              {"column": "buoy.froude_krylov.fz", "stats": ["mean", "spectrum"]}]})";

SweepResults load(const SweepDef& sweep, const std::string& path) {
  std::vector<std::pair<std::string, std::string>> requested;
  for (const auto& o : sweep.outputs)
    for (const auto& st : o.stats) requested.emplace_back(o.column, st);
  return loadSweepResults(path, sweep.pointers, requested);
}

// The scene (1 s a case) and kSweep in `dir`.
SweepDef writeSweep(const std::string& dir) {
  test::writeFile(dir + "/scene.json", test::sweepTestScene("1.0"));
  test::writeFile(dir + "/sweep.json", kSweep);
  return loadSweep(dir + "/sweep.json");
}

TEST(SweepMpi, OneRankTwoRanksAndThreadsWriteTheSameFile) {
  if (!test::mpiUsable()) GTEST_SKIP() << "mpirun absent or bhydro built without MPI";
  const std::string dir = test::scratchDir("sweep_mpi_same");
  const SweepDef sweep = writeSweep(dir);
  const std::string args = "sweep " + dir + "/sweep.json --quiet --out " + dir;
  ASSERT_EQ(test::runCli(args + "/threads.h5 --threads 2").exit_code, 0);
  std::string out;
  ASSERT_EQ(test::runCommand(test::mpirunCli(1, args + "/one.h5"), &out), 0) << out;
  ASSERT_EQ(test::runCommand(test::mpirunCli(2, args + "/two.h5"), &out), 0) << out;
  EXPECT_NE(out.find("6 cases, 3 done, 3 failed"), std::string::npos) << out;  // printed once, by rank 0
  const SweepResults threads = load(sweep, dir + "/threads.h5");
  ASSERT_EQ(threads.status, (std::vector<int>{0, 1, 0, 1, 0, 1}));
  EXPECT_NE(threads.errors[1].find("mass"), std::string::npos) << threads.errors[1];
  EXPECT_FALSE(threads.stats[5].values[0].empty());  // a series was recorded
  test::expectSameSweepResults(load(sweep, dir + "/one.h5"), threads, "1 rank");
  test::expectSameSweepResults(load(sweep, dir + "/two.h5"), threads, "2 ranks");
}

TEST(SweepMpi, AnInterruptedSweepOverTwoRanksResumes) {
  if (!test::mpiUsable()) GTEST_SKIP() << "mpirun absent or bhydro built without MPI";
  const std::string dir = test::scratchDir("sweep_mpi_resume");
  const SweepDef sweep = writeSweep(dir);
  const std::string args = "sweep " + dir + "/sweep.json --quiet --out " + dir;
  std::string out;
  ASSERT_EQ(test::runCli(args + "/whole.h5 --threads 2").exit_code, 0);
  // Three cases, as a job killed on the way would have left the file; then the rest.
  ASSERT_EQ(test::runCommand(test::mpirunCli(2, args + "/resumed.h5 --max-cases 3"), &out), 0) << out;
  EXPECT_EQ(load(sweep, dir + "/resumed.h5").status, (std::vector<int>{0, 1, 0, -1, -1, -1}));
  ASSERT_EQ(test::runCommand(test::mpirunCli(2, args + "/resumed.h5"), &out), 0) << out;
  test::expectSameSweepResults(load(sweep, dir + "/resumed.h5"), load(sweep, dir + "/whole.h5"), "resumed");
  // A file of another sweep is refused on every rank, with rank 0's message.
  test::writeFile(dir + "/other.json", R"({"scene": "scene.json", "vary": {"/waves/amplitude": [0.5]},
    "outputs": [{"column": "buoy.z", "stats": ["mean"]}]})");
  EXPECT_NE(test::runCommand(test::mpirunCli(2, "sweep " + dir + "/other.json --quiet --out " + dir + "/whole.h5"), &out), 0);
  EXPECT_NE(out.find("another sweep"), std::string::npos) << out;
}

}  // namespace
}  // namespace bhydro
