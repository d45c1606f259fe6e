// The pieces of the Python module bhydro (python/src/*.cpp), one registration function per
// concern, and the argument conversions they share.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "bhydro/mesh.h"
#include "bhydro/scene.h"

namespace bhydro::python {

namespace py = pybind11;

void bindMesh(py::module_& m);
void bindHydrostatics(py::module_& m);
void bindDatabase(py::module_& m);
void bindSimulation(py::module_& m);
void bindRender(py::module_& m);
void bindSweep(py::module_& m);

// A Mesh, or a path (str or os.PathLike) to a mesh file: the mesh validated with `options`
// (a path: loadMesh; a Mesh: a validated copy), its report in `report`.
TriangleMesh meshArgument(const py::object& mesh, const MeshValidationOptions& options, MeshReport& report);
// The report's warnings as Python UserWarnings ("bhydro: warning: ..." on the CLI).
void warn(const MeshReport& report);
// A scene given as a path to a JSON file, as JSON text, or as a dict (the JSON object itself;
// relative paths in it resolve against base_dir).
SceneDef sceneArgument(const py::object& scene, const std::string& base_dir);
// os.fspath(path) as a string.
std::string pathArgument(const py::object& path);

}  // namespace bhydro::python
