// The glTF structure checks before assimp (plugin/src/core/mesh/gltf_check.cpp), through
// loadMeshFromMemory and loadMesh: the valid cube of the fuzz corpus (JSON with a data: URI, and
// the same as a binary GLB) still loads as the unit-footprint box it is, and each broken count,
// offset, stride or reference that assimp 5.2.5 would trust is an Error naming the file, the
// glTF object and the value (issue 15: a primitive without POSITION in LINE_STRIP mode made
// assimp ask for 0xffffffff8 bytes).
#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "bhydro/error.h"
#include "bhydro/memory_readers.h"
#include "bhydro/mesh.h"
#include "test_support.h"

namespace bhydro {
namespace {

using nlohmann::json;
using test::contains;
using test::errorOf;

// The corpus cube: 8 float32 VEC3 positions (96 bytes) and 36 uint16 indices (72 bytes) in one
// 168-byte buffer; x, y in [-0.5, 0.5], z in [-0.75, 0.25].
json cube() { return json::parse(test::readFile(test::sourcePath("fuzz/corpus/mesh_gltf/cube.gltf"))); }

std::string errorFor(const json& doc) {
  return errorOf([&] { loadMeshFromMemory(doc.dump(), ".gltf", "broken.gltf"); });
}

void expectError(const json& doc, const std::vector<std::string>& words) {
  const std::string message = errorFor(doc);
  EXPECT_TRUE(contains(message, "broken.gltf")) << message;
  for (const auto& w : words) EXPECT_TRUE(contains(message, w)) << "'" << w << "' not in: " << message;
}

void put32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}

// The cube as GLB (glTF 2.0 section 4.4): header, JSON chunk (padded with spaces), BIN chunk.
std::string cubeGlb() {
  json doc = cube();
  const std::string uri = doc["buffers"][0]["uri"].get<std::string>();
  const std::string b64 = uri.substr(uri.find(',') + 1);
  // Decode the base64 payload (RFC 4648).
  std::string bin;
  unsigned acc = 0;
  int bits = 0;
  for (char c : b64) {
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const std::size_t v = alphabet.find(c);
    if (v == std::string::npos) continue;
    acc = (acc << 6) | unsigned(v);
    bits += 6;
    if (bits >= 8) bits -= 8, bin.push_back(char((acc >> bits) & 0xff));
  }
  doc["buffers"][0].erase("uri");
  std::string text = doc.dump();
  while (text.size() % 4) text.push_back(' ');
  while (bin.size() % 4) bin.push_back('\0');
  std::string glb = "glTF";
  put32(glb, 2);
  put32(glb, std::uint32_t(12 + 8 + text.size() + 8 + bin.size()));
  put32(glb, std::uint32_t(text.size()));
  put32(glb, 0x4E4F534Au);
  glb += text;
  put32(glb, std::uint32_t(bin.size()));
  put32(glb, 0x004E4942u);
  glb += bin;
  return glb;
}

TEST(GltfCheckTest, ValidCubeLoadsAsJsonAndAsGlb) {
  for (const auto& [bytes, extension] : {std::pair<std::string, std::string>{cube().dump(), ".gltf"},
                                         std::pair<std::string, std::string>{cubeGlb(), ".glb"}}) {
    MeshReport report;
    const TriangleMesh m = loadMeshFromMemory(bytes, extension, "cube" + extension, &report);
    EXPECT_EQ(m.triangles.size(), 12u) << extension;
    EXPECT_TRUE(report.closed) << extension;
    EXPECT_NEAR(m.signedVolume(), 1.0, 1e-6) << extension;  // 1 x 1 x 1
  }
}

// The fuzz finding's cause: no POSITION attribute, so assimp had no vertex count.
TEST(GltfCheckTest, PrimitiveWithoutPositionIsRefused) {
  json doc = cube();
  doc["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
  expectError(doc, {"mesh 0 primitive 0", "no POSITION attribute"});
}

// Every index value below POSITION's count (spec 3.7.2.1), in every mode: assimp 5.2 indexes its
// vertex arrays with them unchecked (the fifth session's LINE_LOOP finding was one case). Two
// ways a file gets there: a POSITION accessor shorter than the indices assume, and the fifth
// session's mutation in TRIANGLES mode (the index view's byteOffset lost, so the indices are
// read from the vertex floats), as JSON and as GLB.
TEST(GltfCheckTest, IndexValuesAtOrPastThePositionCountAreRefused) {
  json short_positions = cube();
  short_positions["accessors"][0]["count"] = 7;  // the cube's indices use vertices 0..7
  expectError(short_positions, {"mesh 0 primitive 0 indices", "has index 7 at element", "of accessor 1",
                                "not below the 7 vertices of its POSITION accessor"});
  json shifted = cube();
  shifted["bufferViews"][1].erase("byteOffset");  // 36 uint16 from the float bytes of the vertices
  expectError(shifted, {"mesh 0 primitive 0 indices", "of accessor 1", "not below the 8 vertices"});
  // The same through the GLB container's binary chunk: POSITION's count cut to 7 in its JSON.
  std::string glb = cubeGlb();
  const std::string from = "\"count\":8", to = "\"count\":7";
  const std::size_t at = glb.find(from);
  ASSERT_NE(at, std::string::npos);
  glb.replace(at, from.size(), to);
  const std::string message = errorOf([&] { loadMeshFromMemory(glb, ".glb", "broken.glb"); });
  EXPECT_TRUE(contains(message, "broken.glb") && contains(message, "has index 7 at element") &&
              contains(message, "not below the 7 vertices"))
      << message;
}

// Strips and loops need 2 indices, strips and fans of triangles 3: fewer made assimp's
// "count - 1" / "count - 2" wrap around.
TEST(GltfCheckTest, StripWithTooFewVerticesIsRefused) {
  json doc = cube();
  doc["accessors"][1]["count"] = 1;
  doc["meshes"][0]["primitives"][0]["mode"] = 3;
  expectError(doc, {"mesh 0 primitive 0", "mode 3 with 1 indices, fewer than its 2"});
  doc["accessors"][1]["count"] = 2;
  doc["meshes"][0]["primitives"][0]["mode"] = 6;
  expectError(doc, {"mode 6 with 2 indices, fewer than its 3"});
  doc["meshes"][0]["primitives"][0]["mode"] = 7;
  expectError(doc, {"mode 7, not 0..6"});
}

TEST(GltfCheckTest, AccessorPastItsBufferViewIsRefusedWithItsIndexAndCount) {
  json doc = cube();
  doc["accessors"][1]["count"] = 4294967295.0;  // 0xffffffff uint16 indices in a 72-byte view
  expectError(doc, {"accessor 1", "count 4294967295"});
  doc = cube();
  doc["accessors"][1]["count"] = 37;  // 37 x 2 bytes = 74 > 72
  expectError(doc, {"accessor 1", "37 element(s) of 2 bytes", "up to byte 74", "past the 72 bytes of bufferView 1"});
  doc = cube();
  doc["accessors"][0]["byteOffset"] = 4;  // 4 + 96 > 96
  expectError(doc, {"accessor 0", "from byteOffset 4, up to byte 100"});
  doc = cube();
  doc["bufferViews"][0]["byteStride"] = 8;  // a VEC3 float is 12 bytes
  expectError(doc, {"accessor 0", "elements of 12 bytes but a stride of 8"});
  doc = cube();
  doc["bufferViews"][0]["byteStride"] = 256;
  expectError(doc, {"bufferView 0", "byteStride 256, outside 4..252"});
}

TEST(GltfCheckTest, BufferViewAndBufferBeyondTheirDataAreRefused) {
  json doc = cube();
  doc["bufferViews"][1]["byteLength"] = 80;  // 96 + 80 > 168
  expectError(doc, {"bufferView 1", "spans bytes 96 to 176, past the 168 bytes of buffer 0"});
  doc = cube();
  doc["buffers"][0]["byteLength"] = 1000;  // the data URI decodes to 168 bytes
  expectError(doc, {"buffer 0", "byteLength 1000, more than the 168 bytes of its data URI"});
  doc = cube();
  doc["accessors"][0]["componentType"] = 5130;
  expectError(doc, {"accessor 0", "componentType 5130"});
  doc = cube();
  doc["accessors"][0]["count"] = -1;
  expectError(doc, {"accessor 0", "'count' -1, not a non-negative integer"});
}

TEST(GltfCheckTest, AttributesShorterThanPositionAndWrongTypesAreRefused) {
  json doc = cube();
  doc["accessors"].push_back({{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
  expectError(doc, {"attribute NORMAL", "accessor 2 of 4 elements, but POSITION has 8"});
  doc = cube();
  doc["meshes"][0]["primitives"][0]["indices"] = 0;  // a VEC3 float accessor as indices
  expectError(doc, {"mesh 0 primitive 0 indices", "accessor 0 of type VEC3"});
}

TEST(GltfCheckTest, BadReferencesAndNodeCyclesAreRefused) {
  json doc = cube();
  doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9;
  expectError(doc, {"attribute POSITION", "refers to accessor 9", "(2 of them)"});
  doc = cube();
  doc["nodes"].push_back({{"children", {0}}});
  doc["nodes"][0]["children"] = {1};
  expectError(doc, {"is its own ancestor"});
  doc = cube();
  doc["nodes"].push_back({{"children", {0}}});
  doc["nodes"].push_back({{"children", {0}}});
  expectError(doc, {"node 0", "is a child of node 1 and of node 2"});
  doc = cube();
  doc["scene"] = 3;
  expectError(doc, {"'scene'", "refers to scene 3"});
}

TEST(GltfCheckTest, SideFileBuffersAreRefusedFromMemoryAndCheckedBesideAFile) {
  json doc = cube();
  doc["buffers"][0]["uri"] = "cube.bin";
  expectError(doc, {"buffer 0", "side file 'cube.bin'", "from memory"});
  // Beside a file: the side file must exist and hold byteLength bytes.
  const std::string dir = test::scratchDir("gltf_check_side_file");
  const std::string path = test::writeFile(dir + "/cube.gltf", doc.dump());
  test::writeFile(dir + "/cube.bin", std::string(100, '\0'));
  const std::string message = errorOf([&] { loadMesh(path); });
  EXPECT_TRUE(contains(message, path)) << message;
  EXPECT_TRUE(contains(message, "byteLength 168, more than the 100 bytes of the side file")) << message;
}

TEST(GltfCheckTest, BrokenGlbContainerAndJsonAreRefused) {
  std::string glb = cubeGlb();
  std::string truncated = glb.substr(0, glb.size() - 10);  // the header's length now exceeds the file
  std::string message = errorOf([&] { loadMeshFromMemory(truncated, ".glb", "short.glb"); });
  EXPECT_TRUE(contains(message, "short.glb")) << message;
  EXPECT_TRUE(contains(message, "more than the file's")) << message;
  std::string bad_chunk = glb;
  bad_chunk[12] = '\xff';  // JSON chunk length 0x...ff: past the file
  bad_chunk[13] = '\xff';
  message = errorOf([&] { loadMeshFromMemory(bad_chunk, ".glb", "chunk.glb"); });
  EXPECT_TRUE(contains(message, "JSON chunk of")) << message;
  message = errorOf([&] { loadMeshFromMemory("{\"asset\": {\"version\": \"2.0\"", ".gltf", "cut.gltf"); });
  EXPECT_TRUE(contains(message, "cut.gltf")) << message;
  EXPECT_TRUE(contains(message, "not valid glTF JSON")) << message;
}

}  // namespace
}  // namespace bhydro
