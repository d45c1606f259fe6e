// libFuzzer: an AQWA-LINE listing (docs/file-formats.md#aqwa-lis) through readAqwaLisFromMemory
// (the reader of readAqwaLis on the bytes' lines, no file), then selectBody for each structure,
// as a scene's `database` with `"body": N` does. Seeds: corpus/database_aqwa/ (listings written the way
// tests/aqwa_import_test.cpp writes them).
#include "bhydro/memory_readers.h"
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  bhydro::fuzz::expectCleanError([&] {
    const bhydro::MultiBodyDatabase db = bhydro::readAqwaLisFromMemory(bytes, "fuzz_input.LIS");
    for (std::size_t b = 1; b <= db.bodyCount(); ++b) bhydro::selectBody(db, static_cast<int>(b));
  });
  return 0;
}
