// Parameter sweeps (bhydro/sweep.h, docs/sweeps.md).
#include "bhydro/sweep.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "bhydro/csv_recorder.h"
#include "bhydro/error.h"
#include "bhydro/scene.h"
#include "bhydro/spectral_analysis.h"

namespace bhydro {

namespace {

using nlohmann::json;

const std::set<std::string> kStats = {"mean", "std", "min", "max", "significant", "spectrum", "series"};

std::string readText(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read " + what + " '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One case's scene: the scene's JSON with each pointer set to its value.
SceneDef caseScene(const json& scene, const SweepDef& sweep, const std::vector<double>& values, std::size_t index,
                   const std::string& base_dir) {
  json j = scene;
  for (std::size_t p = 0; p < sweep.pointers.size(); ++p) {
    const json::json_pointer ptr(sweep.pointers[p]);
    if (!j.contains(ptr.parent_pointer()) || !j[ptr.parent_pointer()].is_object())
      throw Error("sweep '" + sweep.source + "': vary '" + sweep.pointers[p] + "': the scene has no object at '" +
                  ptr.parent_pointer().to_string() + "'");
    j[ptr] = values[p];
  }
  return parseScene(j.dump(), sweep.scene_path + " [case " + std::to_string(index) + "]", base_dir);
}

// The statistics of one record (docs/sweeps.md): significant = 4 std (the significant height
// H_s = 4 sqrt(m0) of a narrow-banded record, DNV-RP-C205 sec. 3.5.5), std the population one.
std::vector<double> statistic(const std::string& stat, const std::vector<double>& x, double dt,
                              std::vector<double>* spectrum_omega) {
  const double n = static_cast<double>(x.size());
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  if (stat == "mean") return {mean};
  if (stat == "min") return {*std::min_element(x.begin(), x.end())};
  if (stat == "max") return {*std::max_element(x.begin(), x.end())};
  if (stat == "series") return x;
  if (stat == "spectrum") {
    std::vector<double> amplitude;
    amplitudeSpectrum(x, dt, *spectrum_omega, amplitude);
    return amplitude;
  }
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / n);
  return {stat == "std" ? sd : 4.0 * sd};
}

SweepCaseOutcome runCase(const json& scene_json, const SweepDef& sweep, const std::vector<double>& values,
                    std::size_t index, const std::string& base_dir, std::size_t stat_count) {
  const SceneDef scene = caseScene(scene_json, sweep, values, index, base_dir);
  Simulation sim(scene);
  const CsvRecorder recorder(sim.hydro());
  const auto& columns = recorder.columns();
  std::vector<std::size_t> column_index;
  for (const auto& o : sweep.outputs) {
    const auto it = std::find(columns.begin(), columns.end(), o.column);
    if (it == columns.end()) {
      std::string names;
      for (const auto& c : columns) names += (names.empty() ? "" : ", ") + c;
      throw Error("sweep '" + sweep.source + "': the scene has no column '" + o.column + "' (columns: " + names + ")");
    }
    column_index.push_back(static_cast<std::size_t>(it - columns.begin()));
  }
  // Rows as bhydro run writes them (apps/bhydro/cmd_run.cpp).
  const long steps = std::lround(scene.duration / scene.dt);
  const long every = scene.output_interval > 0.0 ? std::max(1L, std::lround(scene.output_interval / scene.dt)) : 1L;
  std::vector<std::vector<double>> series(sweep.outputs.size());
  for (long i = 0; i < steps; ++i) {
    sim.step();
    if ((i + 1) % every != 0 || sim.time() < sweep.skip_s) continue;
    const std::vector<double> row = recorder.row();
    for (std::size_t k = 0; k < column_index.size(); ++k) {
      if (!std::isfinite(row[column_index[k]]))
        throw Error("column '" + sweep.outputs[k].column + "' became non-finite at t = " + std::to_string(sim.time()));
      series[k].push_back(row[column_index[k]]);
    }
  }
  SweepCaseOutcome out;
  out.spectrum_omega.assign(stat_count, {});
  for (std::size_t k = 0; k < sweep.outputs.size(); ++k) {
    if (series[k].empty())
      throw Error("sweep '" + sweep.source + "': no samples of '" + sweep.outputs[k].column + "' after skip_s");
    for (const auto& stat : sweep.outputs[k].stats) {
      const std::size_t s = out.stats.size();
      out.stats.push_back(statistic(stat, series[k], every * scene.dt, &out.spectrum_omega[s]));
    }
  }
  return out;
}

}  // namespace

SweepDef parseSweep(const std::string& text, const std::string& source, const std::string& base_dir) {
  SweepDef s;
  s.source = source;
  auto fail = [&](const std::string& what) -> void { throw Error("sweep '" + source + "': " + what); };
  nlohmann::ordered_json j;  // the pointers in the file's order
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const json::parse_error& e) {
    fail(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) fail("expected a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "scene" && it.key() != "vary" && it.key() != "zip" && it.key() != "outputs" &&
        it.key() != "skip_s" && it.key() != "comment")
      fail("unknown key '" + it.key() + "' (expected scene, vary, zip, outputs, skip_s)");
  if (!j.contains("scene") || !j["scene"].is_string()) fail("'scene' must be the path of a scene file");
  const std::filesystem::path scene_path(j["scene"].get<std::string>());
  s.scene_path = scene_path.is_absolute() ? scene_path.string() : (std::filesystem::path(base_dir) / scene_path).string();
  if (!j.contains("vary") || !j["vary"].is_object() || j["vary"].empty())
    fail("'vary' must be an object {JSON pointer: [numbers]} with at least one pointer");
  for (auto it = j["vary"].begin(); it != j["vary"].end(); ++it) {
    try {
      const json::json_pointer ptr(it.key());
      if (ptr.empty()) fail("vary: the pointer '' would replace the whole scene");
    } catch (const json::exception&) {
      fail("vary: '" + it.key() + "' is not a JSON pointer (e.g. \"/waves/amplitude\")");
    }
    if (!it.value().is_array() || it.value().empty()) fail("vary '" + it.key() + "': expected a non-empty list");
    std::vector<double> v;
    for (const auto& x : it.value()) {
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        fail("vary '" + it.key() + "': every value must be a finite number, got " + x.dump());
      v.push_back(x.get<double>());
    }
    s.pointers.push_back(it.key());
    s.values.push_back(v);
  }
  if (j.contains("zip")) {
    if (!j["zip"].is_boolean()) fail("'zip' must be true or false");
    s.zip = j["zip"].get<bool>();
    if (s.zip)
      for (const auto& v : s.values)
        if (v.size() != s.values[0].size()) fail("zip: every list in 'vary' must have the same length");
  }
  if (j.contains("skip_s")) {
    if (!j["skip_s"].is_number() || !(j["skip_s"].get<double>() >= 0.0)) fail("'skip_s' must be a number >= 0");
    s.skip_s = j["skip_s"].get<double>();
  }
  if (!j.contains("outputs") || !j["outputs"].is_array() || j["outputs"].empty())
    fail("'outputs' must be a non-empty list of {column, stats}");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < j["outputs"].size(); ++i) {
    const auto& o = j["outputs"][i];
    const std::string key = "outputs[" + std::to_string(i) + "]";
    if (!o.is_object() || !o.contains("column") || !o["column"].is_string())
      fail(key + ": expected {\"column\": name, \"stats\": [...]}");
    for (auto it = o.begin(); it != o.end(); ++it)
      if (it.key() != "column" && it.key() != "stats") fail(key + ": unknown key '" + it.key() + "'");
    SweepOutputDef out;
    out.column = o["column"].get<std::string>();
    if (!o.contains("stats") || !o["stats"].is_array() || o["stats"].empty()) fail(key + ".stats: expected a non-empty list");
    for (const auto& st : o["stats"]) {
      if (!st.is_string() || !kStats.count(st.get<std::string>()))
        fail(key + ".stats: " + st.dump() + " is not one of mean, std, min, max, significant, spectrum, series");
      if (!seen.insert(out.column + "/" + st.get<std::string>()).second)
        fail(key + ": " + out.column + " " + st.get<std::string>() + " is asked for twice");
      out.stats.push_back(st.get<std::string>());
    }
    s.outputs.push_back(out);
  }
  return s;
}

SweepDef loadSweep(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parseSweep(readText(path, "sweep"), path, dir.empty() ? "." : dir);
}

std::vector<std::vector<double>> sweepCases(const SweepDef& s) {
  std::vector<std::vector<double>> cases;
  if (s.zip) {
    for (std::size_t c = 0; c < s.values[0].size(); ++c) {
      std::vector<double> v;
      for (const auto& list : s.values) v.push_back(list[c]);
      cases.push_back(v);
    }
    return cases;
  }
  std::size_t total = 1;
  for (const auto& list : s.values) total *= list.size();
  for (std::size_t c = 0; c < total; ++c) {
    std::vector<double> v(s.values.size());
    std::size_t rest = c;
    for (std::size_t p = s.values.size(); p-- > 0;) {  // the last pointer varies fastest
      v[p] = s.values[p][rest % s.values[p].size()];
      rest /= s.values[p].size();
    }
    cases.push_back(v);
  }
  return cases;
}

namespace {

json parseSceneText(const std::string& text, const std::string& path) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error("scene '" + path + "': not valid JSON: " + e.what());
  }
}

std::vector<std::pair<std::string, std::string>> requestedStats(const SweepDef& sweep) {
  std::vector<std::pair<std::string, std::string>> requested;
  for (const auto& o : sweep.outputs)
    for (const auto& st : o.stats) requested.emplace_back(o.column, st);
  return requested;
}

}  // namespace

SweepCaseRunner::SweepCaseRunner(const SweepDef& sweep)
    : sweep_(sweep), scene_text_(readText(sweep.scene_path, "scene")), cases_(sweepCases(sweep)) {
  parseSceneText(scene_text_, sweep.scene_path);  // a scene that is not JSON fails the whole sweep
  const std::string dir = std::filesystem::path(sweep.scene_path).parent_path().string();
  base_dir_ = dir.empty() ? "." : dir;
}

SweepCaseOutcome SweepCaseRunner::run(std::size_t c) const {
  std::size_t stat_count = 0;
  for (const auto& o : sweep_.outputs) stat_count += o.stats.size();
  try {
    return runCase(parseSceneText(scene_text_, sweep_.scene_path), sweep_, cases_.at(c), c, base_dir_, stat_count);
  } catch (const std::exception& e) {
    SweepCaseOutcome failed;
    failed.error = e.what();
    if (failed.error.empty()) failed.error = "unknown error";
    return failed;
  }
}

SweepResults openSweepResults(const SweepDef& sweep, const std::string& out_path) {
  const auto requested = requestedStats(sweep);
  const auto cases = sweepCases(sweep);
  const std::size_t C = cases.size();
  SweepResults r;
  if (std::filesystem::exists(out_path)) {
    r = loadSweepResults(out_path, sweep.pointers, requested);
    if (r.case_values != cases)
      throw Error("sweep results '" + out_path + "' hold another sweep (other cases): remove the file or choose another");
    return r;
  }
  r.pointers = sweep.pointers;
  r.case_values = cases;
  r.status.assign(C, -1);
  r.errors.assign(C, "");
  r.spectrum_omega.assign(requested.size(), {});
  for (const auto& [column, stat] : requested) r.stats.push_back({column, stat, std::vector<std::vector<double>>(C)});
  return r;
}

std::vector<std::size_t> pendingSweepCases(const SweepResults& r, long max_cases) {
  std::vector<std::size_t> todo;
  for (std::size_t c = 0; c < r.caseCount(); ++c)
    if (r.status[c] != 0) todo.push_back(c);
  if (max_cases >= 0 && todo.size() > static_cast<std::size_t>(max_cases)) todo.resize(max_cases);
  return todo;
}

void recordSweepCase(SweepResults& r, std::size_t c, const SweepCaseOutcome& outcome) {
  const bool ok = outcome.error.empty();
  if (ok && (outcome.stats.size() != r.stats.size() || outcome.spectrum_omega.size() != r.stats.size()))
    throw Error("sweep case " + std::to_string(c) + ": " + std::to_string(outcome.stats.size()) +
                " statistics for a file of " + std::to_string(r.stats.size()));
  r.status[c] = ok ? 0 : 1;
  r.errors[c] = outcome.error;
  for (std::size_t s = 0; s < r.stats.size(); ++s) {
    r.stats[s].values[c] = ok ? outcome.stats[s] : std::vector<double>{};
    // The longest record's frequencies (rows of shorter records are NaN-padded in the file).
    if (ok && outcome.spectrum_omega[s].size() > r.spectrum_omega[s].size()) r.spectrum_omega[s] = outcome.spectrum_omega[s];
  }
}

SweepResults runSweep(const SweepDef& sweep, const std::string& out_path, const SweepSettings& settings) {
  const SweepCaseRunner runner(sweep);
  SweepResults r = openSweepResults(sweep, out_path);
  const std::size_t C = r.caseCount();
  const std::vector<std::size_t> todo = pendingSweepCases(r, settings.max_cases);

  std::mutex mutex;
  std::size_t finished = 0, failed = 0;  // of the cases not run now
  {
    std::vector<bool> now(C, false);
    for (std::size_t c : todo) now[c] = true;
    for (std::size_t c = 0; c < C; ++c) {
      if (now[c] || r.status[c] == -1) continue;
      ++finished;
      if (r.status[c] == 1) ++failed;
    }
  }
  std::string fatal;  // a file that cannot be written stops the sweep
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      const std::size_t c = todo[k];
      const SweepCaseOutcome outcome = runner.run(c);
      std::lock_guard<std::mutex> lock(mutex);
      recordSweepCase(r, c, outcome);
      ++finished;
      if (!outcome.error.empty()) ++failed;
      try {
        saveSweepResults(r, out_path);
      } catch (const std::exception& e) {
        if (fatal.empty()) fatal = e.what();
        next = todo.size();
        return;
      }
      if (settings.progress) settings.progress(finished, C, failed);
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n_threads =
      std::min<std::size_t>(todo.size(), settings.threads > 0 ? static_cast<std::size_t>(settings.threads) : hw);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < n_threads; ++t) pool.emplace_back(worker);
  if (n_threads > 0) worker();
  for (auto& t : pool) t.join();
  if (!fatal.empty()) throw Error(fatal);
  saveSweepResults(r, out_path);  // also when nothing was left to run
  return r;
}

}  // namespace bhydro
