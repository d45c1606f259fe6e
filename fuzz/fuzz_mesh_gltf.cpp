// libFuzzer: a .gltf file through loadMeshFromMemory (as loadMesh: the reader, then validateMesh). Seeds: corpus/mesh_gltf/.
#include "harness_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bhydro::fuzz::fuzzMeshFile(data, size, ".gltf");
  return 0;
}
