// libFuzzer: a WAMIT output set (docs/file-formats.md#wamit) through importWamit. The input is
// the files' contents separated by NUL bytes, in the order of kWamitFiles; missing ones are
// absent. Seeds: corpus/database_wamit/.
#include "bhydro/database_io.h"
#include "harness_support.h"

namespace {
const std::vector<std::string> kWamitFiles = {"box.1", "box.3", "box.hst", "box.3fk", "box.3sc", "box.4", "box.9"};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bhydro::fuzz::writeParts(bhydro::fuzz::splitAtNul(data, size, kWamitFiles.size()), kWamitFiles);
  bhydro::fuzz::expectCleanError([&] { bhydro::importWamit(bhydro::fuzz::scratchDir() + "/box"); });
  return 0;
}
