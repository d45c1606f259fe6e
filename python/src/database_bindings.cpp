// The panel solver and the database files as bullet-hydro JSON text (docs/file-formats.md#json):
// the same text `bhydro bem` writes, which bhydro/__init__.py turns into numpy arrays. The JSON
// writer prints the shortest decimal that reads back to the same double, so nothing is lost.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

#include "bhydro/bem_solver.h"
#include "bhydro/database_io.h"
#include "bhydro/error.h"
#include "bindings.h"

namespace bhydro::python {

namespace {

// bhydro bem's options from the Python arguments (apps/bhydro/cmd_bem.cpp, same checks).
bem::BemOptions bemOptions(const Vec3& cg, const std::vector<double>& omega, const std::vector<double>& headings_deg,
                           std::optional<double> mass, std::optional<Vec3> gyration, double depth,
                           const std::string& lid, const std::string& symmetry, double density, double gravity) {
  if (lid != "auto" && lid != "none") throw Error("bem: lid must be 'auto' or 'none', got '" + lid + "'");
  if (symmetry != "auto" && symmetry != "none")
    throw Error("bem: symmetry must be 'auto' or 'none', got '" + symmetry + "'");
  if (!(depth > 0.0)) throw Error("bem: depth must be positive (or inf), got " + std::to_string(depth));
  bem::BemOptions b;
  b.density = density;
  b.gravity = gravity;
  b.depth = depth;
  b.omega = omega;
  for (double deg : headings_deg) b.heading.push_back(deg * kPi / 180.0);
  b.reference_point = cg;
  if (mass || gyration) {
    if (!mass || !(*mass > 0.0)) throw Error("bem: mass must be positive when given");
    if (!gyration) throw Error("bem: mass needs gyration (KXX, KYY, KZZ: radii of gyration about the CG, m)");
    const Vec3 k = *gyration;
    if ((k.array() < 0.0).any()) throw Error("bem: gyration radii must be non-negative");
    b.mass.diagonal() << *mass, *mass, *mass, *mass * k.x() * k.x(), *mass * k.y() * k.y(), *mass * k.z() * k.z();
  }
  b.lid = lid == "auto";
  b.use_symmetry = symmetry == "auto";
  return b;
}

}  // namespace

void bindDatabase(py::module_& m) {
  m.def(
      "_bem_json",
      [](const py::object& mesh_or_path, const Vec3& cg, const std::vector<double>& omega,
         const std::vector<double>& headings_deg, std::optional<double> mass, std::optional<Vec3> gyration,
         double depth, const std::string& lid, const std::string& symmetry, double density, double gravity,
         bool progress) {
        bem::BemOptions b = bemOptions(cg, omega, headings_deg, mass, gyration, depth, lid, symmetry, density, gravity);
        b.progress = progress;
        MeshValidationOptions closed;
        closed.require_closed = true;  // the hydrostatics and the waterline need a closed hull
        MeshReport report;
        const TriangleMesh hull = meshArgument(mesh_or_path, closed, report);
        warn(report);
        b.source = "bhydro.bem " + hull.name;
        bem::validateBemOptions(b);
        py::gil_scoped_release release;  // the solver runs its own threads
        return databaseToJsonString(bem::solveHydroDatabase(hull, b));
      },
      py::arg("mesh"), py::arg("cg"), py::arg("omega"), py::arg("headings_deg"), py::arg("mass"),
      py::arg("gyration"), py::arg("depth"), py::arg("lid"), py::arg("symmetry"), py::arg("density"),
      py::arg("gravity"), py::arg("progress"), "The panel solver's database as bullet-hydro JSON text (bhydro.bem).");

  m.def(
      "_load_database_json",
      [](const py::object& path) {
        const std::string p = pathArgument(path);
        py::gil_scoped_release release;
        return databaseToJsonString(loadDatabase(p));
      },
      py::arg("path"), "A database file (any format loadDatabase reads) as bullet-hydro JSON text.");

  m.def(
      "_save_database_json",
      [](const std::string& json_text, const py::object& path) {
        const std::string p = pathArgument(path);
        py::gil_scoped_release release;
        saveDatabase(databaseFromJsonString(json_text, "bhydro.save_database(" + p + ")"), p);
      },
      py::arg("json_text"), py::arg("path"), "Writes bullet-hydro JSON text as a database file (by extension).");
}

}  // namespace bhydro::python
