// The findings of the libFuzzer harnesses (fuzz/, docs/development.md "Fuzzing"), each fed to the
// entry point its harness calls: the answer must be a bhydro::Error naming the file, in a
// moment, with no crash and (under the sanitizer build, which checks leaks at exit) no leak.
// The binary inputs are kept as the fuzzer saved them in fuzz/regressions/.
#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>
#include <string>

#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "bhydro/memory_readers.h"
#include "bhydro/mesh.h"
#include "test_support.h"

namespace bhydro {
namespace {

using test::contains;
using test::errorOf;

// fuzz_mesh_ply: a PLY header without its end_header line sent assimp 5.2.4's PLY reader into a
// loop (no answer within libFuzzer's 10 s). The project's PLY reader (ply_reader.h) refuses it.
TEST(FuzzRegressionTest, PlyWithoutEndHeaderIsAnErrorNotAHang) {
  const std::string input(
      "ply\nformat binary_little_eerty uchar blue\nelement face 12\nproperty list uchar int vertex_indices\n"
      "end_heply\nformat binary_little_endian 1.0\ncomment auderni\nt cube\neleme\0",
      168);
  const std::string path = test::writeFile(test::scratchDir("fuzz_ply_no_end_header") + "/input.ply", input);
  const std::string message = errorOf([&] { loadMesh(path); });
  EXPECT_TRUE(contains(message, path)) << message;
  EXPECT_TRUE(contains(message, "no end_header line")) << message;
}

// fuzz_mesh_ply: an ASCII PLY whose vertex lines hold 7 numbers where the header says 6; assimp
// 5.2.4 read four faces with no vertex index and kept the header's primitive types, and its
// Triangulate step stopped the process on an assertion ("numOut != pMesh->mNumFaces",
// TriangulateProcess.cpp:238: SIGABRT, also in the Release CLI). The project's PLY reader
// (ply_reader.h) reads the first vertex's blue as 5000, out of the range of its uchar.
TEST(FuzzRegressionTest, PlyFaceWithoutVertexIndicesIsAnErrorNotAnAbort) {
  const std::string input =
      "ply\n"
      "format ascii 1.0\n"
      "comment unit cube\n"
      "element vertex 8\n"
      "property float x\n"
      "property float y\n"
      "property float z\n"
      "property uchar red\n"
      "property uchar green\n"
      "property uchar blue\n"
      "element face 12\n"
      "property list uchar int vertex_indices\n"
      "end_header\n"
      "-0.5 -0.5 -0.75 200 100 5000 50\n"
      "3 0 2 1\n"
      "3 1 2 3\n"
      "3 4 5 6\n"
      "3 5 7 6\n"
      "3 0 1 4\n"
      "3 1 50\n"
      "0.5 0.5 -0.75 200 100 50\n"
      "-0.5 -0.5 0.25 200 100 50\n"
      "0.5 -0.5 0.25 200 100 50\n"
      "-0.5 0.5 0.25 200 100 50\n"
      "0.5 0.5 0.25 200 100 50\n"
      "3 0 2 1\n"
      "3 1 2 3\n"
      "3 4 5 6\n"
      "3 5 7 6\n"
      "3 0 1 4\n"
      "3 1 5 4\n"
      "3 2 6 3\n"
      "3 3 6 7\n"
      "3 0 4 2\n"
      "3 2 4 6\n"
      "3 1 3 5\n"
      "3 3 7 5\n";
  const std::string path = test::writeFile(test::scratchDir("fuzz_ply_empty_face") + "/input.ply", input);
  const std::string message = errorOf([&] { loadMesh(path); });
  EXPECT_TRUE(contains(message, path)) << message;
  EXPECT_TRUE(contains(message, "vertex 0 property 'blue'")) << message;
  EXPECT_TRUE(contains(message, "5000")) << message;
}

// fuzz_database_bemio: a BEMIO file with a corrupt object header; HDF5 1.10.8 leaked 18 metadata
// cache entries (424 bytes each, under H5Lexists -> H5O_protect) and could not close the file
// ("HDF5: infinite loop closing library"). Read in a child process first (isolated_read.h), the
// file is refused without this process touching it.
TEST(FuzzRegressionTest, CorruptBemioFileIsAnErrorWithoutLeak) {
  const std::string path = test::sourcePath("fuzz/regressions/database_bemio_hdf5_leak.h5");
  const std::string message = errorOf([&] { loadDatabaseBemio(path); });
  EXPECT_TRUE(contains(message, path)) << message;
  // The same answer through the loader that picks the format from the file.
  EXPECT_TRUE(contains(errorOf([&] { loadMultiBodyDatabase(path); }), path));
}

// A regression input read from memory and from its file: both reads end in an Error naming the
// file and saying each of `words`.
void expectBothReadsRefuse(const std::string& path, const std::function<void()>& from_memory,
                           const std::function<void()>& from_file, std::initializer_list<const char*> words) {
  for (const std::string& message : {errorOf(from_memory), errorOf(from_file)}) {
    EXPECT_TRUE(contains(message, path)) << message;
    for (const char* w : words) EXPECT_TRUE(contains(message, w)) << message;
  }
}

// fuzz_database_bemio (sixth session, in this process through readBemioFromMemory): a BEMIO file
// whose /simulation_parameters/rho has a float datatype of 1 929 379 848 bytes an element; for
// the one value, H5Dread allocated a conversion buffer of that size (libFuzzer's out-of-memory,
// reported as a timeout under load). A numeric type must be 1..16 bytes an element before
// anything is read, from memory and from the file alike.
TEST(FuzzRegressionTest, BemioNumericTypeOfGigabytesIsAnErrorBeforeTheRead) {
  const std::string path = test::sourcePath("fuzz/regressions/database_bemio_float_type_size_oom.h5");
  expectBothReadsRefuse(path, [&] { readBemioFromMemory(test::readFile(path), path); },
                        [&] { loadDatabaseBemio(path); },
                        {"/simulation_parameters/rho", "numeric type of 1929379848 bytes an element, not 1..16"});
}

// fuzz_database_capytaine (sixth session, the lead's run through readCapytaineFromMemory): a
// NetCDF4 file whose `rotation_center` declares 12.9 billion values; the reader sized a vector of
// 103 GB from the dimensions before reading it. Now refused from the dimensions, by file and
// variable.
TEST(FuzzRegressionTest, CapytaineVariableOfBillionsOfValuesIsAnErrorBeforeTheRead) {
  const std::string path = test::sourcePath("fuzz/regressions/database_capytaine_value_count_oom.nc");
  expectBothReadsRefuse(path, [&] { readCapytaineFromMemory(test::readFile(path), path); },
                        [&] { importCapytaine(path); }, {"variable 'rotation_center'", "a database array may hold"});
}

// fuzz_database_capytaine: a NetCDF4 file whose DIMENSION_LIST attribute points past its global
// heap; netCDF-C 4.9.0's nc_open reads it through HDF5, which reads out of bounds (SEGV in
// H5HG_read under H5DSget_num_scales; a leak instead, depending on the memory layout). The
// program survives: an Error naming the file.
TEST(FuzzRegressionTest, CorruptCapytaineFileIsAnErrorNotACrash) {
  const std::string path = test::sourcePath("fuzz/regressions/database_capytaine_hdf5_crash.nc");
  const std::string message = errorOf([&] { importCapytaine(path); });
  EXPECT_TRUE(contains(message, path)) << message;
  EXPECT_TRUE(contains(errorOf([&] { loadMultiBodyDatabase(path); }), path));
}

// fuzz_database_capytaine (third session, in this process through nc_open_mem): a NetCDF3
// header whose variable claims 1.77 billion dimensions; netCDF-C 4.9.0 allocated for them before
// reading them (malloc of 7 GB in new_x_NC_var under NC3_open: libFuzzer's out-of-memory). The
// header's counts are now checked against the file's size before netCDF-C sees it
// (netcdf3_header.h), from memory and from the file alike.
TEST(FuzzRegressionTest, Netcdf3HeaderClaimingMoreThanTheFileIsAnErrorBeforeAllocating) {
  const std::string path = test::sourcePath("fuzz/regressions/database_capytaine_netcdf3_huge_dimension_count.nc");
  const std::string bytes = test::readFile(path);
  for (const std::string& message : {errorOf([&] { readCapytaineFromMemory(bytes, path); }),
                                     errorOf([&] { importCapytaine(path); })}) {
    EXPECT_TRUE(contains(message, path)) << message;
    EXPECT_TRUE(contains(message, "NetCDF3 header claims")) << message;
    EXPECT_TRUE(contains(message, "bytes left in the file")) << message;
  }
}

// fuzz_mesh_gltf (fourth session): a glTF whose only primitive has no POSITION attribute (its
// key misspelt "POSYTION") and no indices, in mode 3 (LINE_STRIP); assimp 5.2.5's glTF2 importer
// made "vertex count - 1" = 0 - 1 faces in unsigned arithmetic and asked operator new[] for
// 0xffffffff8 bytes (std::bad_alloc in Release, an abort under AddressSanitizer). The file's
// structure is now checked before assimp sees it (gltf_check.h), from memory and from a path.
TEST(FuzzRegressionTest, GltfLineStripWithoutPositionIsAnErrorBeforeAssimp) {
  const std::string path = test::sourcePath("fuzz/regressions/mesh_gltf_line_strip_without_position.gltf");
  const std::string bytes = test::readFile(path);
  for (const std::string& message : {errorOf([&] { loadMeshFromMemory(bytes, ".gltf", path); }),
                                     errorOf([&] { loadMeshFromMemory(bytes, ".glb", path); }),
                                     errorOf([&] { loadMesh(path); })}) {
    EXPECT_TRUE(contains(message, path)) << message;
    EXPECT_TRUE(contains(message, "glTF mesh 0 primitive 0 has no POSITION attribute")) << message;
    EXPECT_TRUE(contains(message, "POSYTION")) << message;
  }
}

// fuzz_mesh_gltf (fifth session): an indexed LINE_LOOP (mode 2) whose index bufferView has its
// "byteOffset" misspelt, so the indices are read from the vertex floats and run past the 8
// vertices; assimp 5.2.5 crashed on it (a null read inside Importer::ReadFile, no frame of
// ours). Refused by gltf_check.h before assimp sees it, from memory and from a path.
TEST(FuzzRegressionTest, GltfIndexedLineLoopIsAnErrorBeforeAssimp) {
  const std::string path = test::sourcePath("fuzz/regressions/mesh_gltf_line_loop_assimp_segv.gltf");
  const std::string bytes = test::readFile(path);
  for (const std::string& message : {errorOf([&] { loadMeshFromMemory(bytes, ".gltf", path); }),
                                     errorOf([&] { loadMesh(path); })}) {
    EXPECT_TRUE(contains(message, path)) << message;
    EXPECT_TRUE(contains(message, "glTF mesh 0 primitive 0 is an indexed LINE_LOOP (mode 2)")) << message;
  }
}

// fuzz_database_nemoh (fifth session): a RadiationCoefficients.tec zone titled "Motion of body
// 0001766944015 in DoF 1": 6 (b - 1) overflowed int (UBSan: signed integer overflow in
// nemoh_import.cpp). The body number is now checked as a number, 1..100, before it is an int.
TEST(FuzzRegressionTest, NemohBodyNumberBeyondIntIsAnErrorNamingTheFile) {
  const std::string input = test::readFile(test::sourcePath("fuzz/regressions/database_nemoh_body_number_overflow.bin"));
  const std::string folder = test::scratchDir("fuzz_nemoh_body_overflow");
  // As the harness writes it (fuzz/fuzz_database_nemoh.cpp): the parts between NUL bytes are
  // RadiationCoefficients.tec and Nemoh.cal.
  const std::size_t nul = input.find('\0');
  const std::string tec = folder + "/Results/RadiationCoefficients.tec";
  test::writeFile(tec, input.substr(0, nul));
  test::writeFile(folder + "/Nemoh.cal", input.substr(nul + 1));
  const std::string message = errorOf([&] { importNemoh(folder); });
  EXPECT_TRUE(contains(message, tec)) << message;
  EXPECT_TRUE(contains(message, "body 1766944015")) << message;
  EXPECT_TRUE(contains(message, "is not 1..100")) << message;
}

// fuzz_database_aqwa (fifth session): a listing with a "S T R U C T U R E  1910" banner; the
// reader sized its 6B x 6B matrices per frequency for 1910 structures (2.3 GB, libFuzzer's
// out-of-memory). Structure numbers above 100 are an error naming the file and line.
TEST(FuzzRegressionTest, AqwaStructureNumberBeyondTheLimitIsAnErrorBeforeTheAllocation) {
  const std::string path = test::sourcePath("fuzz/regressions/database_aqwa_structure_number_oom.lis");
  const std::string message = errorOf([&] { readAqwaLisFromMemory(test::readFile(path), path); });
  EXPECT_TRUE(contains(message, path)) << message;
  EXPECT_TRUE(contains(message, "structure number 1910 is more than the 100 structures")) << message;
}

}  // namespace
}  // namespace bhydro
