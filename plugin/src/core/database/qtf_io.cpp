// Difference-frequency QTF files (bhydro/qtf_io.h; docs/file-formats.md, "QTF").
#include "bhydro/qtf_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "bhydro/error.h"
#include "text_util.h"

namespace bhydro {

using nlohmann::json;

namespace {

[[noreturn]] void failAtLine(const std::string& file, std::size_t line, const std::string& what) {
  throw Error("QTF file '" + file + "', line " + std::to_string(line) + ": " + what);
}

std::string show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::ofstream openForWriting(const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot write QTF file '" + path + "'");
  return out;
}

// The grid of values met in a file, matched to 1e-6 relative (text files round them).
struct Grid {
  std::vector<double> values;
  std::size_t index(double v) {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (std::abs(values[i] - v) <= 1e-6 * std::max(1.0, std::abs(v))) return i;
    values.push_back(v);
    return values.size() - 1;
  }
};

// The rows of a numeric QTF file, each: w_i, w_j (rad/s), beta (rad), dof (0..5), T (SI, ours).
struct QtfRow {
  std::size_t line;
  double wi, wj, beta;
  int dof;
  Complex value;
};

// Builds the table from the rows: every (heading, dof) that appears must give every pair (i, j)
// or its mirror (j, i), which is filled by T(w_j, w_i) = conj(T(w_i, w_j)); dofs absent are zero.
DifferenceQtf tableFromRows(const std::vector<QtfRow>& rows, const std::string& file) {
  if (rows.empty()) throw Error("QTF file '" + file + "' has no unidirectional rows (BETA_i = BETA_j)");
  Grid w_grid, b_grid;
  for (const QtfRow& r : rows) {
    w_grid.index(r.wi);
    w_grid.index(r.wj);
    b_grid.index(r.beta);
  }
  std::vector<double> omega = w_grid.values, heading = b_grid.values;
  std::sort(omega.begin(), omega.end());
  std::sort(heading.begin(), heading.end());
  Grid w_sorted{omega}, b_sorted{heading};
  DifferenceQtf q = emptyDifferenceQtf(omega, heading);
  q.source = file;
  const std::size_t n = omega.size();
  // given[h][dof][i * n + j]: the line that set it (0 when none).
  std::vector<std::vector<std::vector<std::size_t>>> given(
      heading.size(), std::vector<std::vector<std::size_t>>(6, std::vector<std::size_t>()));
  for (const QtfRow& r : rows) {
    const std::size_t h = b_sorted.index(r.beta), i = w_sorted.index(r.wi), j = w_sorted.index(r.wj);
    auto& seen = given[h][std::size_t(r.dof)];
    if (seen.empty()) seen.assign(n * n, 0);
    if (seen[i * n + j] != 0)
      failAtLine(file, r.line, "repeats the pair w = " + show(omega[i]) + ", " + show(omega[j]) + " rad/s, heading " +
                                   show(heading[h] * 180 / kPi) + " deg, dof " + std::to_string(r.dof + 1) +
                                   " (first on line " + std::to_string(seen[i * n + j]) + ")");
    seen[i * n + j] = r.line;
    q.values[h][i][j][r.dof] = r.value;
  }
  for (std::size_t h = 0; h < heading.size(); ++h)
    for (int d = 0; d < 6; ++d) {
      const auto& seen = given[h][std::size_t(d)];
      if (seen.empty()) continue;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
          if (seen[i * n + j] != 0) continue;
          if (seen[j * n + i] == 0)
            throw Error("QTF file '" + file + "': no value for w_i = " + show(omega[i]) + ", w_j = " + show(omega[j]) +
                        " rad/s (nor the mirror pair), heading " + show(heading[h] * 180 / kPi) + " deg, dof " +
                        std::to_string(d + 1));
          q.values[h][i][j][d] = std::conj(q.values[h][j][i][d]);
        }
    }
  q.validate(1e-4);  // the files round to a few digits
  return q;
}

// Reads the 9-number rows (A B BETA1 BETA2 I Mod Pha Re Im) of a WAMIT or NEMOH QTF file;
// `first_line_header`: the first line may be text (NEMOH).
template <class RowFn>
void forEachQtfLine(const std::string& file, bool first_line_header, RowFn fn) {
  const std::vector<std::string> lines = text::readLines(file);
  std::vector<double> v;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& s = lines[k];
    if (s.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!text::parseNumbers(s, v)) {
      if (k == 0 && first_line_header) continue;
      failAtLine(file, k + 1, "is not a row of numbers: '" + s.substr(0, 80) + "'");
    }
    if (v.size() != 9)
      failAtLine(file, k + 1, "expected 9 numbers (w_i w_j beta_i beta_j dof Mod Pha Re Im), found " + std::to_string(v.size()));
    for (double x : v)
      if (!std::isfinite(x)) failAtLine(file, k + 1, "holds a value that is not finite");
    const double dof = v[4];
    if (dof != std::floor(dof) || dof < 1 || dof > 6)
      failAtLine(file, k + 1, "dof (5th column) " + show(dof) + " is not 1..6");
    // Mod must be |Re + i Im|: a shifted or mistyped column shows here.
    const double modulus = std::hypot(v[7], v[8]);
    if (std::abs(v[5] - modulus) > 1e-3 * std::max({std::abs(v[5]), modulus, 1e-12}) + 1e-12)
      failAtLine(file, k + 1, "Mod " + show(v[5]) + " is not |Re + i Im| = " + show(modulus));
    fn(v, k + 1);
  }
}

void writeRow(std::FILE* f, double a, double b, double beta_deg, int dof, Complex c) {
  std::fprintf(f, "%.10e %.10e %.8f %.8f %d %.10e %.8f %.10e %.10e\n", a, b, beta_deg, beta_deg, dof, std::abs(c),
               std::arg(c) * 180.0 / kPi, c.real(), c.imag());
}

std::FILE* openFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw Error("cannot write QTF file '" + path + "'");
  return f;
}

void closeFile(std::FILE* f, const std::string& path) {
  if (std::fclose(f) != 0) throw Error("cannot write QTF file '" + path + "'");
}

double wamitScale(const Wamit12dOptions& o, int dof) {
  return o.density * o.gravity * std::pow(o.ulen, dof >= 3 ? 2 : 1);
}

}  // namespace

// ---- JSON ----

std::string differenceQtfToJsonString(const DifferenceQtf& q) {
  q.validate();
  json j;
  j["format"] = "bhydro-qtf";
  j["version"] = 1;
  j["density"] = q.density;
  j["gravity"] = q.gravity;
  j["reference_point"] = {q.reference_point.x(), q.reference_point.y(), q.reference_point.z()};
  j["omega"] = q.omega;
  json headings = json::array();
  for (double b : q.heading) headings.push_back(b * 180.0 / kPi);
  j["heading_deg"] = headings;
  json re = json::array(), im = json::array();
  for (const auto& per_heading : q.values) {
    json rh = json::array(), ih = json::array();
    for (const auto& row : per_heading) {
      json rr = json::array(), ir = json::array();
      for (const CVec6& t : row) {
        json a = json::array(), b = json::array();
        for (int d = 0; d < 6; ++d) {
          a.push_back(t[d].real());
          b.push_back(t[d].imag());
        }
        rr.push_back(a);
        ir.push_back(b);
      }
      rh.push_back(rr);
      ih.push_back(ir);
    }
    re.push_back(rh);
    im.push_back(ih);
  }
  j["re"] = re;
  j["im"] = im;
  return j.dump();
}

DifferenceQtf differenceQtfFromJsonString(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error("QTF file '" + source + "': not JSON (" + e.what() + ")");
  }
  auto need = [&](const char* key) -> const json& {
    if (!j.is_object() || !j.contains(key)) throw Error("QTF file '" + source + "': needs \"" + key + "\"");
    return j[key];
  };
  if (!need("format").is_string() || need("format").get<std::string>() != "bhydro-qtf")
    throw Error("QTF file '" + source + "': \"format\" must be \"bhydro-qtf\"");
  DifferenceQtf q;
  q.source = source;
  try {
    q.density = need("density").get<double>();
    q.gravity = need("gravity").get<double>();
    const std::vector<double> r = need("reference_point").get<std::vector<double>>();
    if (r.size() != 3) throw Error("QTF file '" + source + "': \"reference_point\" must hold 3 numbers");
    q.reference_point = Vec3(r[0], r[1], r[2]);
    q.omega = need("omega").get<std::vector<double>>();
    for (double b : need("heading_deg").get<std::vector<double>>()) q.heading.push_back(b * kPi / 180.0);
    const auto re = need("re").get<std::vector<std::vector<std::vector<std::vector<double>>>>>();
    const auto im = need("im").get<std::vector<std::vector<std::vector<std::vector<double>>>>>();
    const std::size_t n = q.omega.size();
    auto sized = [&](const auto& t, const char* key) {
      bool ok = t.size() == q.heading.size();
      for (const auto& h : t) {
        ok = ok && h.size() == n;
        for (const auto& row : h) {
          ok = ok && row.size() == n;
          for (const auto& v : row) ok = ok && v.size() == 6;
        }
      }
      if (!ok)
        throw Error("QTF file '" + source + "': \"" + key + "\" must be [" + std::to_string(q.heading.size()) + "][" +
                    std::to_string(n) + "][" + std::to_string(n) + "][6]");
    };
    sized(re, "re");
    sized(im, "im");
    q.values = emptyDifferenceQtf(q.omega, q.heading).values;
    for (std::size_t h = 0; h < q.heading.size(); ++h)
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < n; ++k)
          for (int d = 0; d < 6; ++d) q.values[h][i][k][d] = Complex(re[h][i][k][std::size_t(d)], im[h][i][k][std::size_t(d)]);
  } catch (const json::exception& e) {
    throw Error("QTF file '" + source + "': " + e.what());
  }
  q.validate();
  return q;
}

// ---- WAMIT .12d ----

void saveWamit12d(const DifferenceQtf& q, const std::string& path, const Wamit12dOptions& o) {
  q.validate();
  std::FILE* f = openFile(path);
  for (std::size_t h = 0; h < q.heading.size(); ++h)
    for (std::size_t i = 0; i < q.omega.size(); ++i)
      for (std::size_t j = 0; j < q.omega.size(); ++j)
        for (int d = 0; d < 6; ++d)
          // Our exp(-i w t) value is the conjugate of WAMIT's exp(+i w t) one.
          writeRow(f, 2 * kPi / q.omega[i], 2 * kPi / q.omega[j], q.heading[h] * 180.0 / kPi, d + 1,
                   std::conj(q.values[h][i][j][d]) / wamitScale(o, d));
  closeFile(f, path);
}

DifferenceQtf loadWamit12d(const std::string& path, const Wamit12dOptions& o) {
  if (!(o.ulen > 0) || !(o.density > 0) || !(o.gravity > 0))
    throw Error("WAMIT .12d '" + path + "': ULEN, density and gravity must be > 0");
  std::vector<QtfRow> rows;
  forEachQtfLine(path, false, [&](const std::vector<double>& v, std::size_t line) {
    if (!(v[0] > 0)) failAtLine(path, line, "period PER_i " + show(v[0]) + " s must be > 0");
    if (!(v[1] > 0)) failAtLine(path, line, "period PER_j " + show(v[1]) + " s must be > 0");
    if (std::abs(v[2] - v[3]) > 1e-6) return;  // bidirectional pair
    const int dof = int(v[4]) - 1;
    rows.push_back({line, 2 * kPi / v[0], 2 * kPi / v[1], v[2] * kPi / 180.0, dof,
                    std::conj(Complex(v[7], v[8])) * wamitScale(o, dof)});
  });
  DifferenceQtf q = tableFromRows(rows, path);
  q.density = o.density;
  q.gravity = o.gravity;
  return q;
}

// ---- NEMOH v3 ----

void saveNemohQtf(const DifferenceQtf& q, const std::string& path) {
  q.validate();
  std::FILE* f = openFile(path);
  std::fprintf(f, "  w1[rad/s]  w2[rad/s]  beta1[deg]  beta2[deg]  DOF  MOD[F/rho g]  PHASE[deg]  Re[F/rho g]  Im[F/rho g]\n");
  const double rho_g = q.density * q.gravity;
  for (std::size_t h = 0; h < q.heading.size(); ++h)
    for (int d = 0; d < 6; ++d)
      for (std::size_t i = 0; i < q.omega.size(); ++i)
        for (std::size_t j = 0; j <= i; ++j)
          writeRow(f, q.omega[i], q.omega[j], q.heading[h] * 180.0 / kPi, d + 1, q.values[h][i][j][d] / rho_g);
  closeFile(f, path);
}

DifferenceQtf loadNemohQtf(const std::string& path, double density, double gravity) {
  if (!(density > 0) || !(gravity > 0)) throw Error("NEMOH QTF '" + path + "': density and gravity must be > 0");
  std::vector<QtfRow> rows;
  forEachQtfLine(path, true, [&](const std::vector<double>& v, std::size_t line) {
    if (!(v[0] > 0)) failAtLine(path, line, "frequency w1 " + show(v[0]) + " rad/s must be > 0");
    if (!(v[1] > 0)) failAtLine(path, line, "frequency w2 " + show(v[1]) + " rad/s must be > 0");
    if (std::abs(v[2] - v[3]) > 1e-6) return;  // bidirectional pair
    rows.push_back({line, v[0], v[1], v[2] * kPi / 180.0, int(v[4]) - 1, Complex(v[7], v[8]) * density * gravity});
  });
  DifferenceQtf q = tableFromRows(rows, path);
  q.density = density;
  q.gravity = gravity;
  return q;
}

// ---- by extension ----

namespace {
std::string extensionOf(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  return dot == std::string::npos ? "" : text::lower(path.substr(dot));
}
}  // namespace

DifferenceQtf loadDifferenceQtf(const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == ".json") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open QTF file '" + path + "'");
    std::stringstream s;
    s << in.rdbuf();
    return differenceQtfFromJsonString(s.str(), path);
  }
  if (ext == ".12d") return loadWamit12d(path);
  if (ext == ".dat") return loadNemohQtf(path);
  if (ext == ".h5" || ext == ".hdf5") return loadDifferenceQtfBemio(path);
  throw Error("QTF file '" + path + "': unknown extension '" + ext + "' (.json, WAMIT .12d, NEMOH .dat or BEMIO .h5)");
}

void saveDifferenceQtf(const DifferenceQtf& q, const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == ".json") {
    std::ofstream out = openForWriting(path);
    out << differenceQtfToJsonString(q);
    if (!out) throw Error("cannot write QTF file '" + path + "'");
    return;
  }
  if (ext == ".12d") return saveWamit12d(q, path);
  if (ext == ".dat") return saveNemohQtf(q, path);
  if (ext == ".h5" || ext == ".hdf5") return saveDifferenceQtfBemio(q, path);
  throw Error("QTF file '" + path + "': unknown extension '" + ext + "' (.json, WAMIT .12d, NEMOH .dat or BEMIO .h5)");
}

}  // namespace bhydro
