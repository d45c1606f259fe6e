// bhydro.sweep: bhydro sweep (docs/sweeps.md), the results as numpy arrays as well as the file.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "bhydro/sweep.h"
#include "bindings.h"

namespace bhydro::python {

namespace {

// [case][n] rows as a (C,) or (C, n) array, NaN where a case has no value (as in the file).
py::array_t<double> statArray(const SweepStat& st) {
  const bool scalar = st.stat != "spectrum" && st.stat != "series";
  std::size_t n = scalar ? 1 : 0;
  for (const auto& row : st.values) n = std::max(n, row.size());
  const py::ssize_t C = static_cast<py::ssize_t>(st.values.size());
  py::array_t<double> a = scalar ? py::array_t<double>({C}) : py::array_t<double>({C, static_cast<py::ssize_t>(n)});
  double* data = a.mutable_data();
  std::fill(data, data + C * n, std::numeric_limits<double>::quiet_NaN());
  for (py::ssize_t c = 0; c < C; ++c) std::copy(st.values[c].begin(), st.values[c].end(), data + c * n);
  return a;
}

}  // namespace

void bindSweep(py::module_& m) {
  m.def(
      "sweep",
      [](const py::object& sweep, const py::object& out, int threads, long max_cases, const std::string& base_dir) {
        SweepDef def;
        if (py::isinstance<py::dict>(sweep)) {
          def = parseSweep(py::str(py::module_::import("json").attr("dumps")(sweep)), "<dict>", base_dir);
        } else {
          def = loadSweep(pathArgument(sweep));
        }
        SweepSettings s;
        s.threads = threads;
        s.max_cases = max_cases;
        const std::string path = pathArgument(out);
        SweepResults r;
        {
          py::gil_scoped_release release;
          r = runSweep(def, path, s);
        }
        py::dict cases, stats;
        for (std::size_t p = 0; p < r.pointers.size(); ++p) {
          std::vector<double> v;
          for (const auto& c : r.case_values) v.push_back(c[p]);
          cases[py::str(r.pointers[p])] = py::array_t<double>(v.size(), v.data());
        }
        for (std::size_t s_i = 0; s_i < r.stats.size(); ++s_i) {
          const SweepStat& st = r.stats[s_i];
          if (!stats.contains(st.column)) stats[py::str(st.column)] = py::dict();
          py::dict column = stats[py::str(st.column)];
          column[py::str(st.stat)] = statArray(st);
          if (st.stat == "spectrum") column["spectrum_omega"] = r.spectrum_omega[s_i];
        }
        py::dict d;
        d["cases"] = cases;
        d["stats"] = stats;
        d["status"] = r.status;
        d["errors"] = r.errors;
        return d;
      },
      py::arg("sweep"), py::arg("out"), py::arg("threads") = 0, py::arg("max_cases") = -1, py::arg("base_dir") = ".",
      R"doc(
sweep(sweep, out, threads=0, max_cases=-1, base_dir=".") -> dict

bhydro sweep SWEEP.json --out RESULTS.h5 (docs/sweeps.md): a scene run over a grid (or zipped
lists) of values of JSON pointers into it, the cases in parallel on `threads` (0: one per core),
statistics of CSV columns written to the HDF5 file `out` after every case (a rerun resumes).
`sweep` is the path of a sweep file or the same object as a dict (its "scene" path relative to
base_dir). Returns the file's contents: cases {pointer: [C]}, stats {column: {stat: [C] or
[C][n], "spectrum_omega": [F]}}, status [C] (0 done, 1 failed, -1 not run), errors [C].

    r = bhydro.sweep({"scene": "buoy.json", "vary": {"/waves/amplitude": [0.1, 0.2]},
                      "outputs": [{"column": "buoy.z", "stats": ["std"]}]}, "r.h5")
    r["stats"]["buoy.z"]["std"])doc");
}

}  // namespace bhydro::python
