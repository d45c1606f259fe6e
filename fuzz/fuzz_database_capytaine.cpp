// libFuzzer: a Capytaine dataset, NetCDF3 or NetCDF4 (docs/file-formats.md#capytaine), through
// readCapytaineFromMemory (netCDF-C's nc_open_mem: the reader of readCapytaine /
// importCapytaine, in this process, without the file and the child process of the path-based
// readers), then selectBody as importCapytaine does. Seeds: corpus/database_capytaine/.
#include "bhydro/memory_readers.h"
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  bhydro::fuzz::expectCleanError([&] { bhydro::selectBody(bhydro::readCapytaineFromMemory(bytes, "fuzz_input.nc")); });
  return 0;
}
