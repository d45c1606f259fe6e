// The extension module bhydro._bhydro: registers the bindings and turns bhydro::Error into the
// Python exception bhydro.Error (a subclass of both RuntimeError and ValueError, so that callers
// catching either see the library's message).
#include <pybind11/pybind11.h>

#include "bhydro/error.h"
#include "bindings.h"

PYBIND11_MODULE(_bhydro, m) {
  namespace py = pybind11;
  m.doc() = "bullet-hydro's C++ bindings; use the package `bhydro`, which wraps them.";
  // PyErr_NewException accepts a tuple of bases.
  py::tuple bases = py::make_tuple(py::handle(PyExc_RuntimeError), py::handle(PyExc_ValueError));
  static py::exception<bhydro::Error> error(m, "Error", bases);
  error.attr("__doc__") = "A bad input or a failed computation in bullet-hydro; the message names the file, field or value.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const bhydro::Error& e) {
      error(e.what());
    }
  });
  bhydro::python::bindMesh(m);
  bhydro::python::bindHydrostatics(m);
  bhydro::python::bindDatabase(m);
  bhydro::python::bindSimulation(m);
  bhydro::python::bindRender(m);
  bhydro::python::bindSweep(m);
}
