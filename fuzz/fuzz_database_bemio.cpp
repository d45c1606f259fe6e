// libFuzzer: a WEC-Sim BEMIO HDF5 file (docs/file-formats.md#bemio-hdf5) through
// readBemioFromMemory (an HDF5 file image: the reader of readBemio / loadDatabaseBemio, in this
// process, without the file and the child process of the path-based readers), then selectBody
// as loadDatabaseBemio does. Seeds: corpus/database_bemio/.
#include "bhydro/memory_readers.h"
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  bhydro::fuzz::expectCleanError([&] { bhydro::selectBody(bhydro::readBemioFromMemory(bytes, "fuzz_input.h5")); });
  return 0;
}
