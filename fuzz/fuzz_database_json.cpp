// libFuzzer: bullet-hydro's JSON database (docs/file-formats.md#json) through
// databaseFromJsonString. Seeds: corpus/database_json/.
#include <string>

#include "bhydro/database_io.h"
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bhydro::fuzz::expectCleanError([&] { bhydro::databaseFromJsonString(text, "fuzz_database.json"); });
  return 0;
}
