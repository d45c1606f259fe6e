// Readers of mesh and database files held in memory (the bytes of a file, not its path): the
// entry points of the fuzz harnesses (fuzz/, docs/development.md "Fuzzing") and of any caller
// that has a file's contents already. Each parses exactly as the path-based reader of
// mesh.h / database_io.h does, with the same checks and the same bhydro::Error messages
// (`name` stands for the path in them), but reads nothing from disk:
//  - a mesh's side files (an OBJ's .mtl, a glTF's external .bin buffers) are not found;
//  - the HDF5 and netCDF readers parse the bytes in this process, without the child process
//    that readBemio / readCapytaine use for files (isolated_read.h): a crash inside libhdf5 or
//    netCDF-C on a malformed file ends the caller. Under libFuzzer that is what is wanted (the
//    fuzzer catches and reports it); a program reading untrusted bytes should write them to a
//    file and use the path-based readers.
#pragma once

#include <string>

#include "bhydro/database_io.h"
#include "bhydro/mesh.h"

namespace bhydro {

// A mesh file's bytes; `extension` (".obj", ".stl", ".ply", ".gltf", ...) picks the format as the
// file name's would (a PLY is also recognised by its first line). As loadMesh: merged, welded,
// validated, at most options.max_triangles.
TriangleMesh loadMeshFromMemory(const std::string& bytes, const std::string& extension, const std::string& name,
                                MeshReport* report = nullptr, const MeshValidationOptions& options = {});

// A WEC-Sim BEMIO HDF5 file's bytes (an HDF5 file image), every body (readBemio).
MultiBodyDatabase readBemioFromMemory(const std::string& bytes, const std::string& name);

// A Capytaine dataset's bytes, NetCDF3 classic or NetCDF4 (readCapytaine).
MultiBodyDatabase readCapytaineFromMemory(const std::string& bytes, const std::string& name);

// An AQWA-LINE listing's bytes, every structure (readAqwaLis, aqwa_import.h).
MultiBodyDatabase readAqwaLisFromMemory(const std::string& bytes, const std::string& name);

}  // namespace bhydro
