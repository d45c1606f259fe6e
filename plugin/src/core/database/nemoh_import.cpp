// NEMOH results (NEMOH documentation, "Input/Output" (gitlab.com/lheea/Nemoh, doc/input-output.rst)
// for v3; WEC-Sim's readNEMOH for the v2 layout; docs/file-formats.md#nemoh):
//   Results/RadiationCoefficients.tec  one Tecplot zone per motion dof j ("Motion of body 1 in
//       DoF j"), rows: w  A_1j B_1j  A_2j B_2j ... (force dof i = 1..6)
//   Results/ExcitationForce.tec, DiffractionForce.tec, FKForce.tec  one zone per heading
//       ("... beta = 30.0 deg"), rows: w |F_1| ang(F_1) ... |F_6| ang(F_6)
//   Mesh/KH.dat (6 x 6 stiffness), Mesh/Hydrostatics.dat (XF = .. , YF, ZF, Displacement = ..)
//   Nemoh.cal: rho, g, depth (0 = infinite) after "--- Environment"; rotation point of the dofs.
// NEMOH, like bullet-hydro, uses exp(-i w t) and the incident wave exp(i (k x cos b + k y sin b)):
// values are taken as they are, X = |F| exp(i ang). The first column is w (rad/s) unless the
// header says Hz (f) or s (period T); NEMOH v3 writes FKForce.tec in rad/s always.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "bhydro/database_io.h"
#include "bhydro/database_limits.h"
#include "bhydro/error.h"
#include "text_util.h"

namespace bhydro {
namespace {


namespace fs = std::filesystem;

[[noreturn]] void failAt(const std::string& file, std::size_t line, const std::string& what) {
  throw Error("NEMOH file '" + file + "', line " + std::to_string(line) + ": " + what);
}

enum class FreqUnit { kRadPerSecond, kHertz, kPeriod };

FreqUnit unitFromHeader(const std::string& header) {
  const std::string h = text::lower(header);
  if (h.find("rad/s") != std::string::npos) return FreqUnit::kRadPerSecond;
  if (h.find("(hz)") != std::string::npos) return FreqUnit::kHertz;
  if (h.find("(s)") != std::string::npos) return FreqUnit::kPeriod;
  return FreqUnit::kRadPerSecond;
}

double toOmega(double x, FreqUnit u) {
  switch (u) {
    case FreqUnit::kHertz: return 2 * kPi * x;
    case FreqUnit::kPeriod: return 2 * kPi / x;
    default: return x;
  }
}

// The number after `key` in a zone title, e.g. "DoF 3" or "beta =   30.0000 deg".
bool numberAfter(const std::string& line, const std::string& key, double& out) {
  const std::string l = text::lower(line);
  const auto p = l.find(text::lower(key));
  if (p == std::string::npos) return false;
  std::string rest = line.substr(p + key.size());
  for (auto& c : rest)
    if (c == '=' || c == ',' || c == '"') c = ' ';
  const auto nums = text::numbersIn(rest);
  if (nums.empty()) return false;
  out = nums[0];
  return true;
}

struct Zone {
  std::string title;
  std::size_t line = 0;
  std::vector<std::pair<std::size_t, std::vector<double>>> rows;
};

// Zones of a Tecplot ASCII file, with the header (VARIABLES ...) text.
std::vector<Zone> readZones(const std::string& file, std::string* header) {
  const auto lines = text::readLines(file);
  std::vector<Zone> zones;
  std::vector<double> v;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string l = text::lower(lines[n]);
    const auto first = l.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    if (l.compare(first, 4, "zone") == 0) {
      zones.push_back({lines[n], n + 1, {}});
      continue;
    }
    if (text::parseNumbers(lines[n], v)) {
      if (zones.empty()) failAt(file, n + 1, "numbers before the first zone");
      zones.back().rows.push_back({n + 1, v});
    } else if (zones.empty() && header) {
      *header += lines[n] + "\n";
    }
  }
  if (zones.empty()) throw Error("NEMOH file '" + file + "': no Tecplot zone");
  return zones;
}

int findFrequency(const std::vector<double>& omega, double w) {
  for (std::size_t k = 0; k < omega.size(); ++k)
    if (std::abs(omega[k] - w) <= 1e-4 * std::max(1.0, w)) return static_cast<int>(k);
  return -1;
}

// A force file: per heading (deg) and frequency index, the complex 6B-vector (rows: w, then
// |F|, phase for each of the 6B force components).
std::vector<std::vector<Eigen::VectorXcd>> readForces(const std::string& file, const std::vector<double>& omega,
                                                      std::vector<double>& headings_deg, NemohOptions::PhaseUnit unit,
                                                      bool always_rad_per_s, Eigen::Index n) {
  std::string header;
  const auto zones = readZones(file, &header);
  const FreqUnit fu = always_rad_per_s ? FreqUnit::kRadPerSecond : unitFromHeader(header);
  bool degrees = unit == NemohOptions::PhaseUnit::kDegrees;
  if (unit == NemohOptions::PhaseUnit::kAuto) {
    degrees = text::lower(header).find("deg") != std::string::npos &&
              text::lower(header).find("ang") != std::string::npos;
    for (const auto& z : zones)
      for (const auto& r : z.rows)
        for (std::size_t k = 2; k < r.second.size(); k += 2)
          if (std::abs(r.second[k]) > kPi + 1e-3) degrees = true;
  }
  std::vector<std::vector<Eigen::VectorXcd>> t;
  const bool first_file = headings_deg.empty();
  for (std::size_t iz = 0; iz < zones.size(); ++iz) {
    const auto& z = zones[iz];
    double beta = 0;
    if (!numberAfter(z.title, "beta", beta)) failAt(file, z.line, "zone title without 'beta = <deg>': '" + z.title + "'");
    if (first_file) headings_deg.push_back(beta);
    else if (iz >= headings_deg.size() || std::abs(headings_deg[iz] - beta) > 1e-6)
      failAt(file, z.line, "heading " + std::to_string(beta) + " deg differs from the other force files");
    std::vector<Eigen::VectorXcd> per_w(omega.size(), Eigen::VectorXcd::Zero(n));
    std::vector<bool> seen(omega.size(), false);
    for (const auto& [line, v] : z.rows) {
      if (static_cast<Eigen::Index>(v.size()) < 1 + 2 * n)
        failAt(file, line, "expected w and " + std::to_string(n) + " (|F|, phase) pairs, found " + std::to_string(v.size()) + " numbers");
      const int iw = findFrequency(omega, toOmega(v[0], fu));
      if (iw < 0) failAt(file, line, "frequency " + std::to_string(v[0]) + " not in RadiationCoefficients.tec");
      for (Eigen::Index i = 0; i < n; ++i) {
        const double ph = degrees ? v[2 + 2 * i] * kPi / 180.0 : v[2 + 2 * i];
        per_w[iw][i] = std::polar(v[1 + 2 * i], ph);
      }
      seen[iw] = true;
    }
    for (std::size_t k = 0; k < seen.size(); ++k)
      if (!seen[k]) failAt(file, z.line, "zone lacks frequency " + std::to_string(omega[k]) + " rad/s");
    t.push_back(per_w);
  }
  return t;
}

std::string findDir(const fs::path& parent, const char* a, const char* b) {
  if (fs::is_directory(parent / a)) return (parent / a).string();
  if (fs::is_directory(parent / b)) return (parent / b).string();
  return "";
}

}  // namespace

MultiBodyDatabase readNemoh(const std::string& dir, const NemohOptions& o) {
  fs::path root = dir, results;
  if (fs::is_regular_file(root) && text::lower(root.filename().string()) == "nemoh.cal") root = root.parent_path();
  if (fs::is_regular_file(root / "RadiationCoefficients.tec")) {
    results = root;
    root = root.parent_path();
  } else {
    const std::string r = findDir(root, "Results", "results");
    if (r.empty()) throw Error("NEMOH import: '" + dir + "' holds neither Results/ nor RadiationCoefficients.tec");
    results = r;
  }
  MultiBodyDatabase db;
  db.source = results.string();
  db.density = o.density;
  db.gravity = o.gravity;
  db.depth = o.depth;

  // ---- Nemoh.cal: environment, bodies (mesh name, rotation point of the dofs) ----
  // "--- Description of floating bodies ---", "<B> ! Number of bodies", then per body
  // "--- Body b ---", its mesh file, its node and panel counts, "<n> ! Number of degrees of
  // freedom" and n lines "<type> nx ny nz x y z" (type 1 translation, 2 rotation about (x, y, z)).
  std::vector<std::string> names;
  std::vector<Vec3> rotation_points;
  const fs::path cal = root / "Nemoh.cal";
  if (fs::is_regular_file(cal)) {
    const auto lines = text::readLines(cal.string());
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const std::string l = text::lower(lines[n]);
      if (l.find("environment") != std::string::npos && n + 3 < lines.size()) {
        const auto rho = text::numbersIn(lines[n + 1]), g = text::numbersIn(lines[n + 2]), h = text::numbersIn(lines[n + 3]);
        if (rho.empty() || g.empty() || h.empty()) failAt(cal.string(), n + 2, "expected rho, g and depth after the Environment header");
        db.density = rho[0];
        db.gravity = g[0];
        db.depth = h[0] == 0.0 ? kInfiniteDepth : h[0];
      }
      if (l.find("---") != std::string::npos && l.find("body") != std::string::npos && l.find("bodies") == std::string::npos) {
        // "--- Body b ---": the mesh file is the next line's first token.
        std::string mesh;
        if (n + 1 < lines.size()) {
          std::istringstream s(lines[n + 1]);
          s >> mesh;
        }
        names.push_back(mesh.empty() ? "body" + std::to_string(names.size() + 1) : fs::path(mesh).stem().string());
        rotation_points.push_back(Vec3::Zero());
        bool found = false;
        for (std::size_t k = n + 2; k < lines.size() && !found; ++k) {
          const std::string lk = text::lower(lines[k]);
          if (lk.find("---") != std::string::npos) break;
          const auto v = text::numbersIn(lines[k]);
          if (v.size() >= 7 && v[0] == 2.0) {
            rotation_points.back() = Vec3(v[4], v[5], v[6]);
            found = true;
          }
        }
      }
    }
  }
  if (!o.reference_point.isZero(0.0) && rotation_points.size() <= 1) rotation_points = {o.reference_point};

  // ---- radiation: zones "Motion of body b in DoF j", rows w, (A, B) for the 6B force dofs ----
  const std::string frad = (results / "RadiationCoefficients.tec").string();
  if (!text::fileExists(frad)) throw Error("NEMOH import: '" + frad + "' not found");
  std::string header;
  const auto zones = readZones(frad, &header);
  const FreqUnit fu = unitFromHeader(header);
  struct Row { double w; std::vector<double> a, b; std::size_t line; };
  std::map<int, std::vector<Row>> motion;  // radiating mode 6 (b-1) + j -> rows
  int bodies_in_file = 0;
  for (const auto& z : zones) {
    double dof = 0, body = 1;
    if (!numberAfter(z.title, "dof", dof)) failAt(frad, z.line, "zone title without 'DoF <n>': '" + z.title + "'");
    numberAfter(z.title, "body", body);
    // Both checked as numbers before they become ints: a fuzzed "body 1766944015" made 6 b
    // overflow (the fifth session's fuzz finding). At most limits::kMaxDatabaseBodies bodies
    // (database_limits.h), as every database reader.
    if (!(dof >= 0.5 && dof < 6.5)) failAt(frad, z.line, "DoF " + std::to_string(dof) + " is not 1..6");
    if (!(body >= 0.5 && body < limits::kMaxDatabaseBodies + 0.5))
      failAt(frad, z.line, "body " + std::to_string(body) + " is not 1.." + std::to_string(limits::kMaxDatabaseBodies));
    const int j = static_cast<int>(std::lround(dof)) - 1, b = static_cast<int>(std::lround(body)) - 1;
    bodies_in_file = std::max(bodies_in_file, b + 1);
    for (const auto& [line, v] : z.rows) {
      if (v.size() < 13 || (v.size() - 1) % 12 != 0)
        failAt(frad, line, "expected w and 6B (A, B) pairs, found " + std::to_string(v.size()) + " numbers");
      Row r{toOmega(v[0], fu), {}, {}, line};
      for (std::size_t i = 0; 2 * i + 2 < v.size(); ++i) {
        r.a.push_back(v[1 + 2 * i]);
        r.b.push_back(v[2 + 2 * i]);
      }
      motion[6 * b + j].push_back(r);
    }
  }
  const int B = bodies_in_file;
  const Eigen::Index n = 6 * B;
  if (!names.empty() && static_cast<int>(names.size()) != B)
    throw Error("NEMOH import: '" + cal.string() + "' describes " + std::to_string(names.size()) + " bodies, '" + frad +
                "' " + std::to_string(B));
  for (int m = 0; m < n; ++m)
    if (!motion.count(m))
      throw Error("NEMOH file '" + frad + "': no zone for the motion of body " + std::to_string(m / 6 + 1) + " in DoF " +
                  std::to_string(m % 6 + 1));
  std::vector<double> omega;
  for (const auto& r : motion[0]) omega.push_back(r.w);
  std::sort(omega.begin(), omega.end());
  db.omega = omega;
  db.added_mass.assign(omega.size(), Eigen::MatrixXd::Zero(n, n));
  db.damping.assign(omega.size(), Eigen::MatrixXd::Zero(n, n));
  for (const auto& [j, rows] : motion) {
    if (rows.size() != omega.size()) throw Error("NEMOH file '" + frad + "': DoF zones have different frequency counts");
    for (const auto& r : rows) {
      const int iw = findFrequency(omega, r.w);
      if (iw < 0) failAt(frad, r.line, "frequency " + std::to_string(r.w) + " differs from the first zone's");
      if (static_cast<Eigen::Index>(r.a.size()) != n)
        failAt(frad, r.line, "has " + std::to_string(r.a.size()) + " force dofs, expected 6 x " + std::to_string(B) + " bodies");
      for (Eigen::Index i = 0; i < n; ++i) {
        db.added_mass[iw](i, j) = r.a[i];  // A_ij: force i due to motion j
        db.damping[iw](i, j) = r.b[i];
      }
    }
  }
  for (int b = 0; b < B; ++b) {
    MultiBodyDatabase::Body body;
    body.name = b < static_cast<int>(names.size()) ? names[b] : "body" + std::to_string(b + 1);
    if (b < static_cast<int>(rotation_points.size())) body.reference_point = rotation_points[b];
    body.cg = body.reference_point;
    db.bodies.push_back(body);
  }

  // ---- forces ----
  std::vector<double> headings_deg;
  const fs::path fex = results / "ExcitationForce.tec", fdi = results / "DiffractionForce.tec",
                 ffk = results / "FKForce.tec";
  if (fs::is_regular_file(fex)) db.excitation = readForces(fex.string(), omega, headings_deg, o.phase_unit, false, n);
  if (fs::is_regular_file(fdi)) db.diffraction = readForces(fdi.string(), omega, headings_deg, o.phase_unit, false, n);
  if (fs::is_regular_file(ffk)) db.froude_krylov = readForces(ffk.string(), omega, headings_deg, o.phase_unit, true, n);
  for (double d : headings_deg) db.heading.push_back(d * kPi / 180.0);
  if (db.excitation.empty() && !db.diffraction.empty() && !db.froude_krylov.empty()) {
    db.excitation = db.diffraction;
    for (std::size_t h = 0; h < db.excitation.size(); ++h)
      for (std::size_t w = 0; w < omega.size(); ++w) db.excitation[h][w] += db.froude_krylov[h][w];
  }

  // ---- hydrostatics: Mesh/KH.dat (one body) or KH_<b>.dat per body (b from 0, NEMOH v3) ----
  const std::string mesh = findDir(root, "Mesh", "mesh");
  if (!mesh.empty()) {
    const bool zero_based = text::fileExists(mesh + "/KH_0.dat") || text::fileExists(mesh + "/Hydrostatics_0.dat");
    for (int b = 0; b < B; ++b) {
      auto& body = db.bodies[b];
      const std::string suffix = B == 1 && text::fileExists(mesh + "/KH.dat") ? "" : "_" + std::to_string(zero_based ? b : b + 1);
      const std::string kh = mesh + "/KH" + suffix + ".dat";
      if (text::fileExists(kh)) {
        const auto lines = text::readLines(kh);
        int row = 0;
        std::vector<double> v;
        for (std::size_t k = 0; k < lines.size() && row < 6; ++k) {
          if (!text::parseNumbers(lines[k], v)) continue;
          if (v.size() < 6) failAt(kh, k + 1, "expected 6 numbers, found " + std::to_string(v.size()));
          for (int j = 0; j < 6; ++j) body.hydrostatic_stiffness(row, j) = v[j];
          ++row;
        }
        if (row != 6) throw Error("NEMOH file '" + kh + "': expected 6 rows, found " + std::to_string(row));
      }
      const std::string hs = mesh + "/Hydrostatics" + suffix + ".dat";
      if (text::fileExists(hs)) {
        for (const auto& line : text::readLines(hs)) {
          const std::string l = text::lower(line);
          const auto first = l.find_first_not_of(" \t");
          if (first == std::string::npos) continue;
          const auto nums = text::numbersIn(line);
          if (nums.empty()) continue;
          if (l.compare(first, 2, "xf") == 0) body.center_of_buoyancy.x() = nums[0];
          else if (l.compare(first, 2, "yf") == 0) body.center_of_buoyancy.y() = nums[0];
          else if (l.compare(first, 2, "zf") == 0) body.center_of_buoyancy.z() = nums[0];
          else if (l.compare(first, 12, "displacement") == 0) body.volume = nums[0];
        }
      }
    }
  }
  db.validate();
  return db;
}

HydroDatabase importNemoh(const std::string& dir, const NemohOptions& o) { return selectBody(readNemoh(dir, o)); }

}  // namespace bhydro
