// The project's own reader of PLY polygon files (internal to bhydro_core; loadMesh and
// loadMeshFromMemory use it instead of assimp for PLY, docs/file-formats.md#meshes).
// Why not assimp: assimp 5.2.4's PLY importer (not instrumented: a Debian library) corrupted the
// heap on some input that fuzz/fuzz_mesh_ply produced and never reproduced alone (an
// `operator delete` in Assimp::BaseImporter::ReadFile found AddressSanitizer's own heap
// metadata overwritten), looped on a header without end_header, and let faces without indices
// and indices past the vertices through (issue 15). This reader checks every count, type and
// index against the bytes it has, and is instrumented with the rest of the library under the
// sanitizer and fuzzer builds.
#pragma once

#include <string>

#include "bhydro/mesh.h"

namespace bhydro {

// Parses a PLY file's bytes (Turk 1994, "The PLY polygon file format": ascii,
// binary_little_endian, binary_big_endian; any element, the scalar types char/int8 ... double/
// float64, list properties). The vertex element's x, y, z become vertices, its red/green/blue
// (if present) vertex colours (integer types divided by 255, floating ones as they are); the face
// element's vertex_indices (or vertex_index) lists become triangles, polygons as a fan from
// their first vertex, points and lines (fewer than 3 indices) skipped. Other elements and
// properties are read past. Throws bhydro::Error naming `name` and the header line, the element
// and its number, or the value at fault. The mesh is not welded or validated (validateMesh).
TriangleMesh parsePly(const std::string& bytes, const std::string& name);

// True when the bytes start with PLY's magic line ("ply" followed by a line end).
bool looksLikePly(const std::string& bytes);

}  // namespace bhydro
