// libFuzzer: a Capytaine NetCDF4 dataset (docs/file-formats.md#capytaine) through
// importCapytaine. Seeds: corpus/database_capytaine/.
#include "bhydro/database_io.h"
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bhydro::fuzz::writeInput(data, size, "input.nc");
  bhydro::fuzz::expectCleanError([&] { bhydro::importCapytaine(path); });
  return 0;
}
