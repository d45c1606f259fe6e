// bullet-hydro's JSON hydrodynamic database (docs/file-formats.md#json): the `bhydro bem`
// output. SI units, exp(-i w t), per unit wave amplitude, about reference_point.
// The reader is strict: every key is checked for type and shape and an unknown key is an error,
// so that a typo ("exitation") cannot silently drop data.
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bhydro/database_io.h"
#include "bhydro/error.h"

namespace bhydro {
namespace {

using nlohmann::json;

constexpr const char* kTimeConvention = "exp(-i omega t)";

// ---- writing ----
json mat6(const Mat6& m) {
  json a = json::array();
  for (int i = 0; i < 6; ++i) {
    json row = json::array();
    for (int j = 0; j < 6; ++j) row.push_back(m(i, j));
    a.push_back(row);
  }
  return a;
}

json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json complexTable(const std::vector<std::vector<CVec6>>& t) {
  json re = json::array(), im = json::array();
  for (const auto& per_heading : t) {
    json rh = json::array(), ih = json::array();
    for (const auto& v : per_heading) {
      json r = json::array(), i = json::array();
      for (int k = 0; k < 6; ++k) {
        r.push_back(v[k].real());
        i.push_back(v[k].imag());
      }
      rh.push_back(r);
      ih.push_back(i);
    }
    re.push_back(rh);
    im.push_back(ih);
  }
  return json{{"re", re}, {"im", im}};
}

json realTable(const std::vector<std::vector<Vec6>>& t) {
  json a = json::array();
  for (const auto& per_heading : t) {
    json h = json::array();
    for (const auto& v : per_heading) h.push_back(vec(v));
    a.push_back(h);
  }
  return a;
}

// ---- reading ----
struct Reader {
  std::string source;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error("hydrodynamic database '" + source + "': key '" + key + "': " + what);
  }

  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, std::string("expected a number, got ") + j.type_name());
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(key, "not a finite number");
    return v;
  }

  const json& array(const json& j, const std::string& key, std::size_t expected_size,
                    bool check_size = true) const {
    if (!j.is_array()) fail(key, std::string("expected an array, got ") + j.type_name());
    if (check_size && j.size() != expected_size) {
      std::ostringstream s;
      s << "expected " << expected_size << " entries, got " << j.size();
      fail(key, s.str());
    }
    return j;
  }

  std::vector<double> numbers(const json& j, const std::string& key) const {
    array(j, key, 0, false);
    std::vector<double> v;
    for (std::size_t i = 0; i < j.size(); ++i) v.push_back(number(j[i], key + "[" + std::to_string(i) + "]"));
    return v;
  }

  Vec3 vec3(const json& j, const std::string& key) const {
    array(j, key, 3);
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = number(j[i], key + "[" + std::to_string(i) + "]");
    return v;
  }

  Vec6 vec6(const json& j, const std::string& key) const {
    array(j, key, 6);
    Vec6 v;
    for (int i = 0; i < 6; ++i) v[i] = number(j[i], key + "[" + std::to_string(i) + "]");
    return v;
  }

  Mat6 mat6(const json& j, const std::string& key) const {
    array(j, key, 6);
    Mat6 m;
    for (int i = 0; i < 6; ++i) {
      const std::string ki = key + "[" + std::to_string(i) + "]";
      array(j[i], ki, 6);
      for (int k = 0; k < 6; ++k) m(i, k) = number(j[i][k], ki + "[" + std::to_string(k) + "]");
    }
    return m;
  }

  std::vector<Mat6> mat6List(const json& j, const std::string& key, std::size_t n) const {
    array(j, key, n);
    std::vector<Mat6> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(mat6(j[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  std::vector<std::vector<Vec6>> realTable(const json& j, const std::string& key, std::size_t nh,
                                           std::size_t nw) const {
    array(j, key, nh);
    std::vector<std::vector<Vec6>> t(nh);
    for (std::size_t h = 0; h < nh; ++h) {
      const std::string kh = key + "[" + std::to_string(h) + "]";
      array(j[h], kh, nw);
      for (std::size_t w = 0; w < nw; ++w) t[h].push_back(vec6(j[h][w], kh + "[" + std::to_string(w) + "]"));
    }
    return t;
  }

  std::vector<std::vector<CVec6>> complexTable(const json& j, const std::string& key, std::size_t nh,
                                               std::size_t nw) const {
    if (!j.is_object()) fail(key, std::string("expected an object {re, im}, got ") + j.type_name());
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() != "re" && it.key() != "im") fail(key, "unknown member '" + it.key() + "' (expected 're' and 'im')");
    }
    if (!j.contains("re")) fail(key, "missing member 're'");
    if (!j.contains("im")) fail(key, "missing member 'im'");
    const auto re = realTable(j["re"], key + ".re", nh, nw);
    const auto im = realTable(j["im"], key + ".im", nh, nw);
    std::vector<std::vector<CVec6>> t(nh, std::vector<CVec6>(nw));
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t w = 0; w < nw; ++w)
        for (int k = 0; k < 6; ++k) t[h][w][k] = Complex(re[h][w][k], im[h][w][k]);
    return t;
  }
};

}  // namespace

std::string databaseToJsonString(const HydroDatabase& db) {
  db.validate();
  json j;
  j["time_convention"] = kTimeConvention;
  j["rho"] = db.density;
  j["g"] = db.gravity;
  if (std::isinf(db.depth)) j["depth"] = "inf";
  else j["depth"] = db.depth;
  j["reference_point"] = vec(db.reference_point);
  j["omega"] = db.omega;
  json headings = json::array();
  for (double b : db.heading) headings.push_back(b * 180.0 / kPi);
  j["heading_deg"] = headings;
  json am = json::array(), bd = json::array();
  for (std::size_t i = 0; i < db.omega.size(); ++i) {
    am.push_back(mat6(db.added_mass[i]));
    bd.push_back(mat6(db.damping[i]));
  }
  j["added_mass"] = am;
  j["damping"] = bd;
  if (db.has_added_mass_inf) j["added_mass_inf"] = mat6(db.added_mass_inf);
  if (db.has_added_mass_zero) j["added_mass_zero"] = mat6(db.added_mass_zero);
  if (!db.excitation.empty()) j["excitation"] = complexTable(db.excitation);
  if (!db.froude_krylov.empty()) j["froude_krylov"] = complexTable(db.froude_krylov);
  if (!db.diffraction.empty()) j["diffraction"] = complexTable(db.diffraction);
  if (!db.rao.empty()) j["rao"] = complexTable(db.rao);
  if (!db.drift_near_field.empty()) j["drift_near_field"] = realTable(db.drift_near_field);
  if (!db.drift_far_field.empty()) j["drift_far_field"] = realTable(db.drift_far_field);
  j["hydrostatics"] = json{{"stiffness", mat6(db.hydrostatic_stiffness)},
                           {"volume", db.volume},
                           {"center_of_buoyancy", vec(db.center_of_buoyancy)}};
  if (!db.mass_matrix.isZero(0.0)) j["mass_matrix"] = mat6(db.mass_matrix);
  // nlohmann::json prints doubles with the shortest representation that reads back to the
  // same bits, so the JSON round trip is exact.
  return j.dump(1);
}

HydroDatabase databaseFromJsonString(const std::string& text, const std::string& source) {
  Reader r{source};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // Byte offset to line number for the message.
    std::size_t line = 1;
    for (std::size_t i = 0; i < std::min<std::size_t>(e.byte, text.size()); ++i)
      if (text[i] == '\n') ++line;
    throw Error("hydrodynamic database '" + source + "': JSON syntax error at line " + std::to_string(line) +
                ": " + e.what());
  } catch (const json::exception& e) {
    // A number beyond double's range (1e999) is json::out_of_range, not a parse_error: found by
    // fuzz/fuzz_database_json, where it escaped as a foreign exception without the file's name.
    throw Error("hydrodynamic database '" + source + "': " + e.what());
  }
  if (!j.is_object()) throw Error("hydrodynamic database '" + source + "': the top level is not a JSON object");
  static const std::set<std::string> known = {
      "time_convention", "rho", "g", "depth", "reference_point", "omega", "heading_deg", "added_mass",
      "damping", "added_mass_inf", "added_mass_zero", "excitation", "froude_krylov", "diffraction", "rao",
      "drift_near_field", "drift_far_field", "hydrostatics", "mass_matrix"};
  for (const char* required : {"time_convention", "rho", "g", "depth", "omega", "heading_deg", "added_mass", "damping"})
    if (!j.contains(required)) r.fail(required, "missing (required)");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key())) r.fail(it.key(), "unknown key");

  if (!j["time_convention"].is_string() || j["time_convention"].get<std::string>() != kTimeConvention)
    r.fail("time_convention", std::string("must be the string \"") + kTimeConvention + "\"");

  HydroDatabase db;
  db.source = source;
  db.density = r.number(j["rho"], "rho");
  db.gravity = r.number(j["g"], "g");
  if (j["depth"].is_string()) {
    if (j["depth"].get<std::string>() != "inf") r.fail("depth", "must be a number or the string \"inf\"");
    db.depth = kInfiniteDepth;
  } else {
    db.depth = r.number(j["depth"], "depth");
  }
  if (j.contains("reference_point")) db.reference_point = r.vec3(j["reference_point"], "reference_point");
  db.omega = r.numbers(j["omega"], "omega");
  for (double d : r.numbers(j["heading_deg"], "heading_deg")) db.heading.push_back(d * kPi / 180.0);
  const std::size_t nw = db.omega.size(), nh = db.heading.size();
  db.added_mass = r.mat6List(j["added_mass"], "added_mass", nw);
  db.damping = r.mat6List(j["damping"], "damping", nw);
  if (j.contains("added_mass_inf")) {
    db.has_added_mass_inf = true;
    db.added_mass_inf = r.mat6(j["added_mass_inf"], "added_mass_inf");
  }
  if (j.contains("added_mass_zero")) {
    db.has_added_mass_zero = true;
    db.added_mass_zero = r.mat6(j["added_mass_zero"], "added_mass_zero");
  }
  if (j.contains("excitation")) db.excitation = r.complexTable(j["excitation"], "excitation", nh, nw);
  if (j.contains("froude_krylov")) db.froude_krylov = r.complexTable(j["froude_krylov"], "froude_krylov", nh, nw);
  if (j.contains("diffraction")) db.diffraction = r.complexTable(j["diffraction"], "diffraction", nh, nw);
  if (j.contains("rao")) db.rao = r.complexTable(j["rao"], "rao", nh, nw);
  if (j.contains("drift_near_field")) db.drift_near_field = r.realTable(j["drift_near_field"], "drift_near_field", nh, nw);
  if (j.contains("drift_far_field")) db.drift_far_field = r.realTable(j["drift_far_field"], "drift_far_field", nh, nw);
  if (j.contains("hydrostatics")) {
    const json& hs = j["hydrostatics"];
    if (!hs.is_object()) r.fail("hydrostatics", "expected an object");
    for (auto it = hs.begin(); it != hs.end(); ++it)
      if (it.key() != "stiffness" && it.key() != "volume" && it.key() != "center_of_buoyancy")
        r.fail("hydrostatics." + it.key(), "unknown key");
    for (const char* k : {"stiffness", "volume", "center_of_buoyancy"})
      if (!hs.contains(k)) r.fail(std::string("hydrostatics.") + k, "missing");
    db.hydrostatic_stiffness = r.mat6(hs["stiffness"], "hydrostatics.stiffness");
    db.volume = r.number(hs["volume"], "hydrostatics.volume");
    db.center_of_buoyancy = r.vec3(hs["center_of_buoyancy"], "hydrostatics.center_of_buoyancy");
  }
  if (j.contains("mass_matrix")) db.mass_matrix = r.mat6(j["mass_matrix"], "mass_matrix");
  db.validate();
  return db;
}

void saveDatabaseJson(const HydroDatabase& db, const std::string& path) {
  const std::string text = databaseToJsonString(db);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot write hydrodynamic database '" + path + "'");
  out << text << '\n';
  if (!out) throw Error("error writing hydrodynamic database '" + path + "'");
}

HydroDatabase loadDatabaseJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open hydrodynamic database '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return databaseFromJsonString(s.str(), path);
}

}  // namespace bhydro
