// The project's PLY reader (plugin/src/core/mesh/ply_reader.cpp), through loadMesh and
// loadMeshFromMemory: the three encodings of Turk's format give the same mesh, polygons become
// fans, colours are read, and every malformed count, type, value or index is an Error naming the
// file and the element at fault (issue 15: assimp's PLY importer corrupted the heap on some
// fuzzed input, looped on a header without end_header and aborted on faces without indices).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "bhydro/error.h"
#include "bhydro/memory_readers.h"
#include "bhydro/mesh.h"
#include "test_support.h"

namespace bhydro {
namespace {

using test::contains;
using test::errorOf;

// A unit cube, z from -0.75 to 0.25 (so half-submerged volumes differ from the full one), its 12
// triangles outward.
const float kCubeVertices[8][3] = {{-0.5f, -0.5f, -0.75f}, {0.5f, -0.5f, -0.75f}, {-0.5f, 0.5f, -0.75f},
                                   {0.5f, 0.5f, -0.75f},   {-0.5f, -0.5f, 0.25f}, {0.5f, -0.5f, 0.25f},
                                   {-0.5f, 0.5f, 0.25f},   {0.5f, 0.5f, 0.25f}};
const int kCubeTriangles[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};

std::string header(const std::string& format, const std::string& index_type = "int") {
  return "ply\nformat " + format + " 1.0\ncomment unit cube\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 12\n"
         "property list uchar " + index_type + " vertex_indices\nend_header\n";
}

std::string cubeAscii() {
  std::string s = header("ascii");
  for (const auto& v : kCubeVertices)
    s += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + " 200 100 50\n";
  for (const auto& t : kCubeTriangles)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}

template <typename T>
void put(std::string& s, T value, bool big_endian) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (big_endian) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

std::string cubeBinary(bool big_endian) {
  std::string s = header(big_endian ? "binary_big_endian" : "binary_little_endian");
  for (const auto& v : kCubeVertices) {
    for (float c : v) put(s, c, big_endian);
    for (std::uint8_t c : {200, 100, 50}) s.push_back(char(c));
  }
  for (const auto& t : kCubeTriangles) {
    s.push_back('\3');
    for (int i : t) put(s, std::int32_t(i), big_endian);
  }
  return s;
}

TEST(PlyReaderTest, AsciiLittleAndBigEndianGiveTheSameClosedCube) {
  for (const std::string& bytes : {cubeAscii(), cubeBinary(false), cubeBinary(true)}) {
    MeshReport report;
    const TriangleMesh m = loadMeshFromMemory(bytes, ".ply", "cube.ply", &report);
    ASSERT_EQ(m.triangles.size(), 12u);
    EXPECT_TRUE(report.closed);
    EXPECT_FALSE(report.flipped);
    EXPECT_NEAR(m.signedVolume(), 1.0, 1e-6);  // a unit cube
    ASSERT_EQ(m.vertex_colors.size(), m.vertices.size());
    // uchar colours in [0, 255] are divided by 255.
    EXPECT_NEAR(m.vertex_colors[0][0], 200.0 / 255.0, 1e-6);
    EXPECT_NEAR(m.vertex_colors[0][2], 50.0 / 255.0, 1e-6);
  }
}

TEST(PlyReaderTest, LoadMeshReadsTheFileAsFromMemory) {
  const std::string path = test::writeFile(test::scratchDir("ply_reader_file") + "/cube.ply", cubeBinary(false));
  const TriangleMesh from_file = loadMesh(path);
  const TriangleMesh from_memory = loadMeshFromMemory(cubeBinary(false), ".ply", path);
  ASSERT_EQ(from_file.vertices.size(), from_memory.vertices.size());
  for (std::size_t i = 0; i < from_file.vertices.size(); ++i)
    EXPECT_EQ(from_file.vertices[i], from_memory.vertices[i]);
  EXPECT_EQ(from_file.triangles, from_memory.triangles);
}

// A quad face becomes two triangles, a fan from its first vertex; a 2-index face (a line) none.
TEST(PlyReaderTest, PolygonsAreFansAndLinesAreSkipped) {
  const std::string bytes =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 2\nproperty list uchar uint vertex_index\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n2 0 2\n";
  const TriangleMesh m = loadMeshFromMemory(bytes, ".ply", "quad.ply");
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_TRUE(m.vertex_colors.empty());  // no colour properties: none invented
}

// Elements other than vertex and face, and other properties of those (a list included), are read
// past in binary: the cube still comes out whole.
TEST(PlyReaderTest, OtherElementsAndPropertiesAreSkipped) {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement material 1\nproperty list uchar float ambient\n"
      "element vertex 8\nproperty float x\nproperty float y\nproperty float z\nproperty double confidence\n"
      "element face 12\nproperty uchar flags\nproperty list uchar int vertex_indices\n"
      "property list uchar float texcoord\nend_header\n";
  s.push_back('\2');
  put(s, 0.5f, false);
  put(s, 0.25f, false);
  for (const auto& v : kCubeVertices) {
    for (float c : v) put(s, c, false);
    put(s, 0.9, false);
  }
  for (const auto& t : kCubeTriangles) {
    s.push_back('\7');
    s.push_back('\3');
    for (int i : t) put(s, std::int32_t(i), false);
    s.push_back('\1');
    put(s, 0.0f, false);
  }
  const TriangleMesh m = loadMeshFromMemory(s, ".ply", "extras.ply");
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(m.signedVolume(), 1.0, 1e-6);
}

TEST(PlyReaderTest, MalformedFilesAreErrorsNamingTheFileAndTheItem) {
  const auto expectError = [](const std::string& bytes, const std::vector<std::string>& words) {
    const std::string message = errorOf([&] { loadMeshFromMemory(bytes, ".ply", "bad.ply"); });
    EXPECT_TRUE(contains(message, "bad.ply")) << message;
    for (const auto& w : words) EXPECT_TRUE(contains(message, w)) << "expected '" << w << "' in: " << message;
  };
  const std::string cube = cubeBinary(false);
  // The binary body cut short inside the last face.
  expectError(cube.substr(0, cube.size() - 3), {"face 11 property 'vertex_indices' item 2", "ends inside"});
  // A face index past the 8 vertices.
  std::string past = cube;
  past[past.size() - 4] = '\x40';
  expectError(past, {"face index 64", "past the 8 vertices"});
  // A negative index (int -1).
  std::string negative = cube;
  for (int i = 1; i <= 4; ++i) negative[negative.size() - i] = '\xff';
  expectError(negative, {"face 11", "vertex index -1"});
  // An unknown property type, an unknown header keyword, no format line.
  std::string unknown = cubeAscii();
  unknown.replace(unknown.find("property float x"), 16, "property quad x");
  expectError(unknown, {"header line 5", "unknown type 'quad'"});
  expectError("ply\nformat ascii 1.0\nvertices 8\nend_header\n", {"header line 3", "is not a PLY header line"});
  expectError("ply\nelement vertex 0\nend_header\n", {"no format line"});
  // A uchar colour of 5000 in ASCII (a vertex line with more numbers than the header says).
  std::string wide = cubeAscii();
  wide.replace(wide.find(" 200 100 50\n"), 12, " 200 100 5000 50\n");
  expectError(wide, {"vertex 0 property 'blue'", "5000", "0 .. 255"});
  // A face without any index, and a vertex element without z.
  expectError("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0\n",
              {"face 0 has no vertex indices"});
  expectError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
              {"vertex element has no property 'z'"});
  // A list count far beyond the bytes of the file: an error at the first missing item, nothing
  // allocated for the count.
  std::string huge = cube;
  huge[huge.size() - 13] = '\xff';  // the count of face 11: 255 items, 12 bytes left
  expectError(huge, {"face 11", "ends inside"});
}

}  // namespace
}  // namespace bhydro
