// bhydro bem over MPI ranks (apps/bhydro/bem_mpi.cpp): the database of 2 and 3 ranks (the
// frequencies dealt round-robin) is the single-process one byte for byte, with RAOs and drift.
// Skipped (ctest reports it skipped) when mpirun is absent or bhydro was built without MPI.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bhydro/database_io.h"
#include "mpi_test_support.h"

namespace bhydro {
namespace {

TEST(BemMpi, RanksWriteTheSingleProcessDatabase) {
  if (!test::mpiUsable()) GTEST_SKIP() << "mpirun absent or bhydro built without MPI";
  const std::string dir = test::scratchDir("bem_mpi");
  // A coarse sphere (224 triangles), 5 frequencies, 2 headings, with mass: RAOs and drift too.
  ASSERT_EQ(test::runCli("mesh generate sphere --set radius=1 --set n_lat=8 --set n_lon=16 --out " + dir + "/s.obj").exit_code, 0);
  const std::string args = "bem " + dir + "/s.obj --cg 0,0,-0.2 --omega 1:3:5 --heading 0,90 --mass 2100 "
                           "--gyration 0.5,0.5,0.5 --quiet --out " + dir;
  const auto single = test::runCli(args + "/single.json");
  ASSERT_EQ(single.exit_code, 0) << single.output;
  std::string out;
  for (int ranks : {2, 3}) {
    const std::string file = dir + "/ranks" + std::to_string(ranks) + ".json";
    ASSERT_EQ(test::runCommand(test::mpirunCli(ranks, args + "/ranks" + std::to_string(ranks) + ".json"), &out), 0) << out;
    EXPECT_EQ(test::readFile(file), test::readFile(dir + "/single.json")) << ranks << " ranks";
  }
  const HydroDatabase db = loadDatabase(dir + "/ranks3.json");
  EXPECT_EQ(db.omega.size(), 5u);
  EXPECT_FALSE(db.rao.empty());
  EXPECT_TRUE(db.has_added_mass_inf);
  // More ranks than frequencies is refused with a message.
  EXPECT_NE(test::runCommand(test::mpirunCli(2, "bem " + dir + "/s.obj --cg 0,0,-0.2 --omega 1:1:1 --quiet --out " + dir + "/x.json"), &out), 0);
  EXPECT_NE(out.find("frequencies"), std::string::npos) << out;
}

}  // namespace
}  // namespace bhydro
