// bhydro.Mesh, load_mesh, generate_mesh, check_mesh, save_obj (bhydro mesh generate / check).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bhydro/error.h"
#include "bhydro/mesh_generators.h"
#include "bindings.h"

namespace bhydro::python {

std::string pathArgument(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

void warn(const MeshReport& report) {
  for (const auto& w : report.warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 2) < 0) throw py::error_already_set();
}

TriangleMesh meshArgument(const py::object& mesh, const MeshValidationOptions& options, MeshReport& report) {
  if (py::isinstance<TriangleMesh>(mesh)) {
    TriangleMesh copy = mesh.cast<TriangleMesh>();
    report = validateMesh(copy, options);
    return copy;
  }
  return loadMesh(pathArgument(mesh), &report, options);
}

namespace {

using VertexArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using TriangleArray = py::array_t<int, py::array::c_style | py::array::forcecast>;

// An (N, 3) array of the rows (vertices: Vec3, triangles: std::array<int, 3>).
template <typename T, typename Row>
py::array_t<T> rowsArray(const std::vector<Row>& rows) {
  py::array_t<T> a({static_cast<py::ssize_t>(rows.size()), py::ssize_t(3)});
  auto out = a.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < 3; ++k) out(i, k) = rows[i][k];
  return a;
}

void setVertices(TriangleMesh& mesh, const VertexArray& a) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw Error("mesh '" + mesh.name + "': vertices must be an array of shape (N, 3)");
  auto v = a.unchecked<2>();
  mesh.vertices.resize(a.shape(0));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) mesh.vertices[i] = Vec3(v(i, 0), v(i, 1), v(i, 2));
}

void setTriangles(TriangleMesh& mesh, const TriangleArray& a) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw Error("mesh '" + mesh.name + "': triangles must be an integer array of shape (M, 3)");
  auto t = a.unchecked<2>();
  mesh.triangles.resize(a.shape(0));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    for (int k = 0; k < 3; ++k) {
      const int index = t(i, k);
      if (index < 0 || static_cast<std::size_t>(index) >= mesh.vertices.size())
        throw Error("mesh '" + mesh.name + "': triangle " + std::to_string(i) + " uses vertex " +
                    std::to_string(index) + ", but there are " + std::to_string(mesh.vertices.size()) + " vertices");
      mesh.triangles[i][k] = index;
    }
  }
}

py::list edgeList(const std::vector<MeshEdge>& edges) {
  py::list out;
  for (const auto& e : edges) out.append(py::make_tuple(e.a, e.b));
  return out;
}

}  // namespace

void bindMesh(py::module_& m) {
  py::class_<TriangleMesh>(m, "Mesh", R"doc(
An indexed triangle mesh, triangles counter-clockwise seen from outside (normals into the water),
calm water at z = 0 of its coordinates (m).

Mesh(vertices, triangles, name="mesh"): vertices (N, 3) float, triangles (M, 3) int (0-based).
The mesh is taken as given; check_mesh(mesh) validates it (and the functions that need a closed
hull validate their own copy).)doc")
      .def(py::init([](const VertexArray& vertices, const TriangleArray& triangles, const std::string& name) {
             TriangleMesh mesh;
             mesh.name = name;
             setVertices(mesh, vertices);
             setTriangles(mesh, triangles);
             return mesh;
           }),
           py::arg("vertices"), py::arg("triangles"), py::arg("name") = "mesh")
      .def_property(
          "vertices", [](const TriangleMesh& mesh) { return rowsArray<double>(mesh.vertices); }, &setVertices,
          "Vertex coordinates, (N, 3) float64 array, m (a copy; assign a new array to change them).")
      .def_property(
          "triangles", [](const TriangleMesh& mesh) { return rowsArray<int>(mesh.triangles); }, &setTriangles,
          "Vertex indices of the triangles, (M, 3) int32 array (a copy).")
      .def_readwrite("name", &TriangleMesh::name, "File path or generator description, used in messages.")
      .def_property_readonly("triangle_count", &TriangleMesh::triangleCount, "Number of triangles.")
      .def_property_readonly("volume", &TriangleMesh::signedVolume,
                             "Signed enclosed volume (divergence theorem), m^3; positive for an outward mesh.")
      .def_property_readonly("area", &TriangleMesh::totalArea, "Total surface area, m^2.")
      .def_property_readonly(
          "bounds",
          [](const TriangleMesh& mesh) {
            Vec3 lo, hi;
            mesh.boundingBox(lo, hi);
            return py::make_tuple(lo, hi);
          },
          "Bounding box (lo, hi), two arrays of 3, m.")
      .def(
          "translated",
          [](const TriangleMesh& mesh, const Vec3& offset) {
            TriangleMesh out = mesh;
            out.translate(offset);
            return out;
          },
          py::arg("offset"), "A copy moved by offset (3 numbers, m).")
      .def(
          "scaled",
          [](const TriangleMesh& mesh, double factor) {
            TriangleMesh out = mesh;
            out.scale(factor);
            return out;
          },
          py::arg("factor"), "A copy scaled by factor about the origin.")
      .def(
          "save_obj", [](const TriangleMesh& mesh, const py::object& path) { saveObj(mesh, pathArgument(path)); },
          py::arg("path"), "Writes the mesh as a Wavefront OBJ file (bhydro mesh generate --out).")
      .def("__repr__", [](const TriangleMesh& mesh) {
        return "<bhydro.Mesh '" + mesh.name + "': " + std::to_string(mesh.vertices.size()) + " vertices, " +
               std::to_string(mesh.triangleCount()) + " triangles>";
      });

  m.def(
      "load_mesh",
      [](const py::object& path, bool require_closed) {
        MeshValidationOptions options;
        options.require_closed = require_closed;
        MeshReport report;
        TriangleMesh mesh = loadMesh(pathArgument(path), &report, options);
        warn(report);
        return mesh;
      },
      py::arg("path"), py::arg("require_closed") = false, R"doc(
load_mesh(path, require_closed=False) -> Mesh

Loads any mesh format assimp reads (OBJ, STL ascii/binary, PLY, glTF, ...), merges its meshes,
welds coincident vertices, drops degenerate triangles (warning) and flips a uniformly inverted
closed mesh (warning). Raises bhydro.Error naming the file and the triangles at fault for an
unreadable file, inconsistent orientation, non-finite coordinates, or (require_closed) an open
mesh.

    hull = bhydro.load_mesh("meshes/seed_cylinder_1.obj"))doc");

  m.def(
      "generate_mesh",
      [](const std::string& name, const py::kwargs& params) {
        MeshSourceDef source;
        source.generator = name;
        for (const auto& [key, value] : params) {
          const std::string k = py::str(key);
          try {
            source.params[k] = value.cast<double>();
          } catch (const py::cast_error&) {
            throw Error("generate_mesh('" + name + "'): parameter " + k + " = " + std::string(py::repr(value)) +
                        " is not a number");
          }
        }
        return buildMesh(source);
      },
      py::arg("name"), R"doc(
generate_mesh(name, **params) -> Mesh

A parametric closed hull (bhydro mesh generate NAME --set KEY=VALUE): "cylinder" (radius, draft,
freeboard, circumferential, side_submerged, side_above, bottom_rings, deck_rings),
"seed_cylinder_1" / "seed_cylinder_2" (freeboard), "sphere" (radius, n_lat, n_lon), "box"
(length, beam, draft, freeboard, nx, ny, nz), "wigley" (length, beam, draft, freeboard, nx, nz).
Lengths in m, calm water at z = 0. Unknown names or parameters raise bhydro.Error.

    box = bhydro.generate_mesh("box", length=10, beam=4, draft=1, freeboard=1))doc");

  m.def(
      "check_mesh",
      [](const py::object& mesh) {
        MeshReport report;
        const TriangleMesh checked = meshArgument(mesh, MeshValidationOptions{}, report);
        py::dict out;
        out["name"] = checked.name;
        out["vertices"] = checked.vertices.size();
        out["triangles"] = checked.triangleCount();
        out["closed"] = report.closed;
        out["open_edges"] = edgeList(report.open_edges);
        out["non_manifold_edges"] = edgeList(report.non_manifold_edges);
        out["welded_vertices"] = report.welded_vertices;
        out["degenerate_dropped"] = report.degenerate_dropped;
        out["flipped"] = report.flipped;
        out["volume"] = checked.signedVolume();
        out["warnings"] = report.warnings;
        return out;
      },
      py::arg("mesh"), R"doc(
check_mesh(mesh) -> dict

Validates a Mesh or a mesh file (bhydro mesh check FILE) and reports: name, vertices, triangles
(counts after welding), closed (bool), open_edges and non_manifold_edges (lists of vertex-index
pairs), welded_vertices, degenerate_dropped, flipped (bool), volume (m^3, enclosed, after any
flip) and warnings (list of str). Raises bhydro.Error for inconsistent orientation or non-finite
coordinates.

    report = bhydro.check_mesh("hull.stl"); assert report["closed"])doc");
}

}  // namespace bhydro::python
