// libFuzzer: a NEMOH working folder (docs/file-formats.md#nemoh) through importNemoh. The input
// is the files' contents separated by NUL bytes, in the order of kNemohFiles; missing ones are
// absent. Seeds: corpus/database_nemoh/.
#include "bhydro/database_io.h"
#include "harness_support.h"

namespace {
const std::vector<std::string> kNemohFiles = {
    "nemoh/Results/RadiationCoefficients.tec", "nemoh/Nemoh.cal",          "nemoh/Results/ExcitationForce.tec",
    "nemoh/Results/DiffractionForce.tec",      "nemoh/Results/FKForce.tec", "nemoh/Mesh/KH.dat",
    "nemoh/Mesh/Hydrostatics.dat"};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bhydro::fuzz::writeParts(bhydro::fuzz::splitAtNul(data, size, kNemohFiles.size()), kNemohFiles);
  bhydro::fuzz::expectCleanError([&] { bhydro::importNemoh(bhydro::fuzz::scratchDir() + "/nemoh"); });
  return 0;
}
