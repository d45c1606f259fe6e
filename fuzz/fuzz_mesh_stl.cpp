// libFuzzer: a .stl file through loadMeshFromMemory (as loadMesh: the reader, then validateMesh). Seeds: corpus/mesh_stl/.
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bhydro::fuzz::fuzzMeshFile(data, size, ".stl");
  return 0;
}
