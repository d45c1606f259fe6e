// libFuzzer: a WEC-Sim BEMIO HDF5 file (docs/file-formats.md#bemio-hdf5) through
// loadDatabaseBemio. Seeds: corpus/database_bemio/.
#include "bhydro/database_io.h"
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bhydro::fuzz::writeInput(data, size, "input.h5");
  bhydro::fuzz::expectCleanError([&] { bhydro::loadDatabaseBemio(path); });
  return 0;
}
