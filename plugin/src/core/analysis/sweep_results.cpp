// The HDF5 file of a sweep (bhydro/sweep_results.h, docs/sweeps.md).
#include "bhydro/sweep_results.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "../database/h5_util.h"
#include "bhydro/error.h"

namespace bhydro {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string statPath(const SweepStat& s) { return "/stats/" + s.column + "/" + s.stat; }

bool isScalarStat(const std::string& stat) { return stat != "spectrum" && stat != "series"; }

}  // namespace

void saveSweepResults(const SweepResults& r, const std::string& path) {
  const std::size_t C = r.caseCount();
  const std::string tmp = path + ".tmp";
  {
    h5::File f(tmp, h5::File::Mode::kCreate);
    for (std::size_t p = 0; p < r.pointers.size(); ++p) {
      std::vector<double> v(C);
      for (std::size_t c = 0; c < C; ++c) v[c] = r.case_values[c][p];
      f.writeDoubles("/cases" + r.pointers[p], {C}, v.data(), "the case's value of the JSON pointer " + r.pointers[p]);
    }
    std::vector<double> status(r.status.begin(), r.status.end());
    f.writeDoubles("/status", {C}, status.data(), "0 done, 1 failed, -1 not run");
    f.writeStrings("/errors", r.errors);
    for (std::size_t s = 0; s < r.stats.size(); ++s) {
      const SweepStat& st = r.stats[s];
      std::size_t n = isScalarStat(st.stat) ? 1 : 0;
      for (const auto& row : st.values) n = std::max(n, row.size());
      std::vector<double> table(C * n, kNaN);
      for (std::size_t c = 0; c < C && c < st.values.size(); ++c)
        std::copy(st.values[c].begin(), st.values[c].end(), table.begin() + c * n);
      if (isScalarStat(st.stat)) f.writeDoubles(statPath(st), {C}, table.data());
      else f.writeDoubles(statPath(st), {C, n}, table.data());
      if (st.stat == "spectrum" && s < r.spectrum_omega.size()) {
        const auto& w = r.spectrum_omega[s];
        f.writeDoubles("/stats/" + st.column + "/spectrum_omega", {w.size()}, w.data(), "", "rad/s");
      }
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error("sweep results: cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

SweepResults loadSweepResults(const std::string& path, const std::vector<std::string>& pointers,
                              const std::vector<std::pair<std::string, std::string>>& requested) {
  h5::File f(path, h5::File::Mode::kRead);
  SweepResults r;
  std::vector<hsize_t> dims;
  const std::vector<double> status = f.readDoubles("/status", &dims);
  const std::size_t C = status.size();
  for (double s : status) r.status.push_back(static_cast<int>(s));
  r.errors = f.readStrings("/errors");
  if (r.errors.size() != C) f.fail("/errors", "expected " + std::to_string(C) + " entries");
  r.pointers = pointers;
  r.case_values.assign(C, std::vector<double>(pointers.size()));
  for (std::size_t p = 0; p < pointers.size(); ++p) {
    const std::vector<double> v = f.readDoubles("/cases" + pointers[p], C);
    for (std::size_t c = 0; c < C; ++c) r.case_values[c][p] = v[c];
  }
  r.spectrum_omega.assign(requested.size(), {});
  for (std::size_t s = 0; s < requested.size(); ++s) {
    SweepStat st;
    st.column = requested[s].first;
    st.stat = requested[s].second;
    st.values.assign(C, {});
    if (f.exists(statPath(st))) {
      const std::vector<double> table = f.readDoubles(statPath(st), &dims);
      const std::size_t n = C ? table.size() / C : 0;
      for (std::size_t c = 0; c < C; ++c) {
        if (r.status[c] != 0) continue;
        std::vector<double> row(table.begin() + c * n, table.begin() + (c + 1) * n);
        while (!isScalarStat(st.stat) && !row.empty() && std::isnan(row.back())) row.pop_back();  // padding
        st.values[c] = row;
      }
    }
    if (st.stat == "spectrum" && f.exists("/stats/" + st.column + "/spectrum_omega"))
      r.spectrum_omega[s] = f.readDoubles("/stats/" + st.column + "/spectrum_omega");
    r.stats.push_back(st);
  }
  return r;
}

}  // namespace bhydro
