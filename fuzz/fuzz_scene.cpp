// libFuzzer: scene JSON through parseScene (every key and default of docs/scene-format.md).
// Seeds: corpus/scene/.
#include <string>

#include "bhydro/scene.h"
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bhydro::fuzz::expectCleanError([&] { bhydro::parseScene(text, "fuzz_scene.json", bhydro::fuzz::scratchDir()); });
  return 0;
}
