// Mesh loading and validation: formats, welding, open edges, orientation, degenerate and
// non-finite input (plugin/src/core/mesh/).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "bhydro/error.h"
#include "bhydro/mesh.h"
#include "bhydro/mesh_generators.h"
#include "test_support.h"

namespace bhydro {
namespace {

using test::scratchDir;
using test::writeFile;

// A unit cube (the box generator's, 20 outward triangles), written as an ASCII STL (no shared vertices).
std::string cubeStlAscii(bool invert = false) {
  const TriangleMesh box = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  std::string s = "solid cube\n";
  for (std::size_t i = 0; i < box.triangles.size(); ++i) {
    auto t = box.triangles[i];
    if (invert) std::swap(t[1], t[2]);
    const Vec3 n = box.areaNormal(i).normalized() * (invert ? -1.0 : 1.0);
    s += "facet normal " + std::to_string(n.x()) + " " + std::to_string(n.y()) + " " + std::to_string(n.z()) +
         "\nouter loop\n";
    for (int v : t) {
      const Vec3& p = box.vertices[v];
      s += "vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
    }
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

TEST(MeshTest, ClosedMeshAreaNormalsSumToZero) {
  // Divergence theorem: the sum of S n over a closed surface vanishes. 1e-12 relative to the
  // total area, for every generator.
  for (const TriangleMesh& m : {makeSeedCylinder1(), makeSeedCylinder2(), makeSphere(1.3, 12, 24),
                                makeBox(4, 2, 1, 0.5), makeWigleyHull(10, 1, 0.6, 0.4)}) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < m.triangleCount(); ++i) sum += m.areaNormal(i);
    EXPECT_LT(sum.norm(), 1e-12 * m.totalArea()) << m.name;
  }
}

TEST(MeshTest, GeneratorsAreClosedOutwardAndSized) {
  MeshValidationOptions strict;
  strict.require_closed = true;
  strict.fix_orientation = true;
  TriangleMesh box = makeBox(4, 2, 1, 0.5, 6, 4, 3);
  const MeshReport r = validateMesh(box, strict);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.flipped);
  EXPECT_NEAR(box.signedVolume(), 4 * 2 * 1.5, 1e-12);
  // Wigley hull volume below the waterline: V = L B T (2/3)(2/3) = 4/9 L B T (exact integral of
  // the parabolic sections); the panel mesh approaches it from below.
  TriangleMesh wigley = makeWigleyHull(10, 1, 0.6, 0.4, 40, 16);
  EXPECT_TRUE(validateMesh(wigley, strict).closed);
  EXPECT_GT(wigley.signedVolume(), 0.0);
}

TEST(MeshTest, SeedCylinderPanelCountsBelowWater) {
  // 160 side + 160 bottom panels (quads) below water for cylinder 1; 240 + 120 for cylinder 2.
  // Our panels are triangles: a quad is two, the centre ring one each.
  auto count_below = [](const TriangleMesh& m) {
    int n = 0;
    for (std::size_t i = 0; i < m.triangleCount(); ++i) n += m.centroid(i).z() < 0 ? 1 : 0;
    return n;
  };
  EXPECT_EQ(count_below(makeSeedCylinder1()), 2 * 160 + 2 * (160 - 32) + 32);
  EXPECT_EQ(count_below(makeSeedCylinder2()), 2 * 240 + 2 * (120 - 24) + 24);
}

TEST(MeshTest, LoadsAsciiStlAndWeldsVertices) {
  const std::string dir = scratchDir("mesh_ascii_stl");
  const std::string path = writeFile(dir + "/cube.stl", cubeStlAscii());
  MeshReport report;
  const TriangleMesh m = loadMesh(path, &report);
  const TriangleMesh box = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  EXPECT_EQ(m.vertices.size(), box.vertices.size());
  EXPECT_EQ(m.triangleCount(), box.triangleCount());
  EXPECT_TRUE(report.closed);
  EXPECT_NEAR(m.signedVolume(), 1.0, 1e-5);  // STL text has 6 decimals
}

TEST(MeshTest, LoadsBinaryStl) {
  const TriangleMesh box = makeBox(2, 1, 0.5, 0.5, 2, 1, 1);
  std::string data(80, '\0');
  const uint32_t n = static_cast<uint32_t>(box.triangleCount());
  data.append(reinterpret_cast<const char*>(&n), 4);
  for (std::size_t i = 0; i < box.triangleCount(); ++i) {
    float f[12] = {0};
    const Vec3 nn = box.areaNormal(i).normalized();
    for (int k = 0; k < 3; ++k) f[k] = float(nn[k]);
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) f[3 + 3 * v + k] = float(box.vertices[box.triangles[i][v]][k]);
    data.append(reinterpret_cast<const char*>(f), sizeof f);
    data.append(2, '\0');
  }
  const std::string path = writeFile(scratchDir("mesh_binary_stl") + "/box.stl", data);
  MeshReport report;
  const TriangleMesh m = loadMesh(path, &report);
  EXPECT_TRUE(report.closed);
  EXPECT_EQ(m.vertices.size(), box.vertices.size());
  EXPECT_NEAR(m.signedVolume(), 2.0, 1e-6);
}

TEST(MeshTest, LoadsPlyObjAndGltf) {
  const TriangleMesh sphere = makeSphere(1.0, 8, 16);
  const std::string dir = scratchDir("mesh_formats");
  // OBJ through our own writer.
  saveObj(sphere, dir + "/s.obj");
  // assimp reads coordinates in single precision.
  EXPECT_NEAR(loadMesh(dir + "/s.obj").signedVolume(), sphere.signedVolume(), 1e-6);
  // ASCII PLY.
  std::string ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(sphere.vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(sphere.triangleCount()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : sphere.vertices)
    ply += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& t : sphere.triangles)
    ply += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  writeFile(dir + "/s.ply", ply);
  EXPECT_NEAR(loadMesh(dir + "/s.ply").signedVolume(), sphere.signedVolume(), 1e-4);
  // glTF 2.0 with an external binary buffer: one triangle list (positions float32, indices uint32).
  std::string bin;
  for (const auto& v : sphere.vertices)
    for (int k = 0; k < 3; ++k) {
      const float f = float(v[k]);
      bin.append(reinterpret_cast<const char*>(&f), 4);
    }
  const std::size_t pos_bytes = bin.size();
  for (const auto& t : sphere.triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = uint32_t(t[k]);
      bin.append(reinterpret_cast<const char*>(&i), 4);
    }
  writeFile(dir + "/s.bin", bin);
  const std::string nv = std::to_string(sphere.vertices.size()), ni = std::to_string(3 * sphere.triangleCount());
  const std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
    "buffers":[{"uri":"s.bin","byteLength":)" + std::to_string(bin.size()) + R"(}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" + std::to_string(pos_bytes) + R"(},
                   {"buffer":0,"byteOffset":)" + std::to_string(pos_bytes) + R"(,"byteLength":)" +
                           std::to_string(bin.size() - pos_bytes) + R"(}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":)" + nv + R"(,"type":"VEC3","min":[-1,-1,-1],"max":[1,1,1]},
                 {"bufferView":1,"componentType":5125,"count":)" + ni + R"(,"type":"SCALAR"}]})";
  writeFile(dir + "/s.gltf", gltf);
  EXPECT_NEAR(loadMesh(dir + "/s.gltf").signedVolume(), sphere.signedVolume(), 1e-5);
}

// Fuzz finding (fuzz/fuzz_mesh_ply): a binary PLY whose face list holds vertex indices far past
// the 8 vertices crashed inside assimp's post-processing (a read out of bounds) before
// validateMesh could see it. Now a bhydro::Error naming the file.
TEST(MeshTest, PlyFaceIndexPastTheVerticesIsAnError) {
  std::string data =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  for (int v = 0; v < 8; ++v) {
    const float p[3] = {float(v & 1), float((v >> 1) & 1), float((v >> 2) & 1) - 0.5f};
    data.append(reinterpret_cast<const char*>(p), sizeof p);
  }
  const int32_t faces[2][3] = {{0, 2, 1}, {0x3f000000, 4, 0x7fffff00}};
  for (const auto& f : faces) {
    data.push_back('\3');
    data.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  const std::string path = writeFile(scratchDir("mesh_ply_bad_index") + "/bad.ply", data);
  try {
    loadMesh(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.ply"), std::string::npos) << e.what();
  }
}

TEST(MeshTest, UniformlyInvertedMeshIsFlippedWithWarning) {
  const std::string path = writeFile(scratchDir("mesh_inverted") + "/cube.stl", cubeStlAscii(true));
  MeshReport report;
  const TriangleMesh m = loadMesh(path, &report);
  EXPECT_TRUE(report.flipped);
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings.back().find("flipped"), std::string::npos);
  EXPECT_NEAR(m.signedVolume(), 1.0, 1e-5);
}

TEST(MeshTest, InconsistentOrientationIsAnErrorNamingTriangles) {
  TriangleMesh m = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  try {
    validateMesh(m);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("inconsistent"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3"), std::string::npos) << e.what();
  }
}

TEST(MeshTest, OpenMeshListsOpenEdges) {
  TriangleMesh m = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  m.triangles.pop_back();
  const MeshReport r = validateMesh(m);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.open_edges.size(), 3u);
  MeshValidationOptions strict;
  strict.require_closed = true;
  TriangleMesh m2 = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  m2.triangles.pop_back();
  EXPECT_THROW(validateMesh(m2, strict), Error);
}

TEST(MeshTest, DegenerateTrianglesDroppedWithWarning) {
  TriangleMesh m = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  m.triangles.push_back({0, 0, 1});
  m.vertices.push_back(m.vertices[0] + Vec3(1e-20, 0, 0));  // welds onto vertex 0
  m.triangles.push_back({0, static_cast<int>(m.vertices.size()) - 1, 2});
  const MeshReport r = validateMesh(m);
  EXPECT_EQ(r.degenerate_dropped, 2u);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.warnings.empty());
}

TEST(MeshTest, NonFiniteCoordinateIsAnErrorNamingTheVertex) {
  TriangleMesh m = makeBox(1, 1, 0.5, 0.5, 1, 1, 1);
  m.name = "nan-box";
  m.vertices[5].y() = std::nan("");
  try {
    validateMesh(m);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nan-box"), std::string::npos) << e.what();
  }
}

TEST(MeshTest, MissingAndNonMeshFilesAreErrorsNamingTheFile) {
  const std::string dir = scratchDir("mesh_bad_files");
  try {
    loadMesh(dir + "/nope.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
  const std::string junk = writeFile(dir + "/junk.stl", "this is not a mesh at all\n\x01\x02");
  try {
    loadMesh(junk);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.stl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bhydro
