// WAMIT output (WAMIT User Manual v7, ch. 4 "Definition of quantities" for the
// nondimensionalisation, ch. 5 "Output files": 5.1 the formatted .out, 5.2 numeric output files
// .1 .2 .3 .4, 5.3 Froude-Krylov and scattering components .3fk .3sc, 5.6 hydrostatics .hst;
// docs/file-formats.md#wamit).
//   .1   PER I J Abar [Bbar]        A = rho L^k Abar, B = rho w L^k Bbar
//   .3   PER BETA I Mod Pha Re Im   X = rho g A L^m Xbar  (Pha in degrees, BETA in degrees)
//   .4   PER BETA I Mod Pha Re Im   xi = (A / L^n) xibar
//   .hst I J Cbar                   C = rho g L^k' Cbar
//   .8 .9 PER BETA1 BETA2 I Mod Pha Re Im   mean drift F = rho g A^2 L^m Fbar (m = 1, 2)
// with k = 3, 4, 5 for (translation, translation), mixed, (rotation, rotation); m = 2 for
// forces, 3 for moments; n = 0 for translations, 1 for rotations; k' = 2, 3, 4.
// Several bodies: the mode indices run 1..6B, mode 6 (b - 1) + i being body b's dof i; each
// body's forces and moments are about the origin of its own coordinate system (XBODY in the .out).
// Numeric files may start with WAMIT's header line ("WAMIT Numeric Output -- Filename ...").
// WAMIT's time factor is exp(+i w t): complex quantities are conjugated to our exp(-i w t).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "bhydro/database_io.h"
#include "bhydro/database_limits.h"
#include "bhydro/error.h"
#include "bhydro/waves.h"
#include "text_util.h"

namespace bhydro {
namespace {

namespace fs = std::filesystem;

// Periods and frequencies are printed with 5 to 7 significant digits, not always the same in
// every file (.3fk/.3sc print one digit fewer than .1): rows are matched to the .1's frequencies
// within this relative tolerance.
constexpr double kFrequencyMatchTolerance = 1e-4;
constexpr double kHeadingMatchToleranceDeg = 1e-3;

[[noreturn]] void failAt(const std::string& file, std::size_t line, const std::string& what) {
  throw Error("WAMIT file '" + file + "', line " + std::to_string(line) + ": " + what);
}

std::string show(double v) {
  std::ostringstream s;
  s.precision(8);
  s << v;
  return s.str();
}

// What the .out says about the run (all optional: NaN / empty when the .out does not say).
struct OutBody {
  std::string name;
  Vec3 xbody = Vec3::Zero();  // origin of the body's coordinates, m (global)
  double phibody = 0.0;       // deg
  double volume = 0.0;        // m^3
  Vec3 cb = Vec3::Zero();     // body coordinates
  bool has_c = false;
  Mat6 c_bar = Mat6::Zero();  // nondimensional restoring coefficients
  bool has_cg = false;
  Vec3 cg = Vec3::Zero();     // body coordinates
  bool has_radii = false;
  Mat3 radii = Mat3::Zero();  // radii of gyration (XPRDCT), m, about the body origin
  bool has_mass = false;
  Mat6 mass = Mat6::Zero();   // "Global body and external mass matrix" (v6 layout)
};

struct OutFile {
  std::string path;
  double gravity = std::numeric_limits<double>::quiet_NaN();
  double ulen = std::numeric_limits<double>::quiet_NaN();
  double depth = std::numeric_limits<double>::quiet_NaN();
  double density = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> gdf_names;
  std::vector<OutBody> bodies;
  std::vector<double> periods;  // "Wave period (sec) =" blocks, s
};

// The numbers after the first `sep` following `key` on a line, up to the first token that is not
// a number ("Gravity:  9.81   Length scale:  2.0" -> {9.81}).
std::vector<double> numbersAfter(const std::string& line, const std::string& key, char sep) {
  auto p = line.find(key);
  if (p == std::string::npos) return {};
  p = line.find(sep, p + key.size() - 1);
  if (p == std::string::npos) return {};
  std::istringstream s(line.substr(p + 1));
  std::vector<double> out;
  std::string token;
  while (s >> token) {
    const auto v = text::numbersIn(token);
    if (v.size() != 1) break;
    out.push_back(v[0]);
  }
  return out;
}

OutFile readOut(const std::string& path) {
  OutFile out;
  out.path = path;
  const auto lines = text::readLines(path);
  auto body = [&](std::size_t n, const char* what) -> OutBody& {
    if (out.bodies.empty()) failAt(path, n + 1, std::string("'") + what + "' before any 'XBODY =' line");
    return out.bodies.back();
  };
  auto need = [&](const std::vector<double>& v, std::size_t count, std::size_t n, const char* what) {
    if (v.size() < count)
      failAt(path, n + 1, std::string("expected ") + std::to_string(count) + " numbers after '" + what + "', found " +
                              std::to_string(v.size()) + ": '" + lines[n] + "'");
  };
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string& l = lines[n];
    const std::string low = text::lower(l);
    if (l.find("Gravity:") != std::string::npos) {
      const auto v = numbersAfter(l, "Gravity:", ':');
      need(v, 1, n, "Gravity:");
      out.gravity = v[0];
    }
    if (l.find("Length scale:") != std::string::npos) {
      const auto v = numbersAfter(l, "Length scale:", ':');
      need(v, 1, n, "Length scale:");
      out.ulen = v[0];
    }
    if (l.find("Water depth:") != std::string::npos) {
      const std::string rest = low.substr(low.find("water depth:") + 12);
      if (rest.find_first_not_of(" \t") != std::string::npos && rest.compare(rest.find_first_not_of(" \t"), 8, "infinite") == 0) {
        out.depth = kInfiniteDepth;
      } else {
        const auto v = text::numbersIn(rest.substr(0, rest.find("water density")));
        need(v, 1, n, "Water depth:");
        out.depth = v[0] > 0 ? v[0] : kInfiniteDepth;
      }
    }
    if (l.find("Water density:") != std::string::npos) {
      const auto v = numbersAfter(l, "Water density:", ':');
      need(v, 1, n, "Water density:");
      out.density = v[0];
    }
    if (low.find(".gdf") != std::string::npos &&
        (l.find("Input from Geometric Data File:") != std::string::npos || l.find("N=") != std::string::npos)) {
      std::istringstream s(l);
      std::string tok, last;
      while (s >> tok) last = tok;
      out.gdf_names.push_back(fs::path(last).stem().string());
    }
    if (l.find("XBODY =") != std::string::npos) {
      std::string t = l;
      for (auto& c : t)
        if (c == '=') c = ' ';
      const auto v = text::numbersIn(t);
      need(v, 3, n, "XBODY =");
      OutBody b;
      b.xbody = Vec3(v[0], v[1], v[2]);
      if (v.size() > 3) b.phibody = v[3];
      out.bodies.push_back(b);
    }
    if (l.find("Volumes (VOLX,VOLY,VOLZ):") != std::string::npos) {
      auto v = numbersAfter(l, "Volumes (VOLX,VOLY,VOLZ):", ':');
      need(v, 3, n, "Volumes (VOLX,VOLY,VOLZ):");
      std::sort(v.begin(), v.begin() + 3);
      body(n, "Volumes").volume = v[1];  // the median of the three estimates
    }
    if (l.find("Center of Buoyancy (Xb,Yb,Zb):") != std::string::npos) {
      const auto v = numbersAfter(l, "Center of Buoyancy (Xb,Yb,Zb):", ':');
      need(v, 3, n, "Center of Buoyancy (Xb,Yb,Zb):");
      body(n, "Center of Buoyancy").cb = Vec3(v[0], v[1], v[2]);
    }
    if (l.find("C(3,3),C(3,4),C(3,5):") != std::string::npos) {
      const auto v = numbersAfter(l, "C(3,3),C(3,4),C(3,5):", ':');
      need(v, 3, n, "C(3,3),C(3,4),C(3,5):");
      OutBody& b = body(n, "C(3,3)");
      b.has_c = true;
      b.c_bar(2, 2) = v[0];
      b.c_bar(2, 3) = b.c_bar(3, 2) = v[1];
      b.c_bar(2, 4) = b.c_bar(4, 2) = v[2];
    }
    if (l.find("C(4,4),C(4,5),C(4,6):") != std::string::npos) {
      const auto v = numbersAfter(l, "C(4,4),C(4,5),C(4,6):", ':');
      need(v, 3, n, "C(4,4),C(4,5),C(4,6):");
      OutBody& b = body(n, "C(4,4)");
      b.c_bar(3, 3) = v[0];
      b.c_bar(3, 4) = b.c_bar(4, 3) = v[1];
      b.c_bar(3, 5) = v[2];  // C(4,6) has no symmetric partner (WAMIT manual 3.1)
    }
    if (l.find("C(5,5),C(5,6):") != std::string::npos) {
      const auto v = numbersAfter(l, "C(5,5),C(5,6):", ':');
      need(v, 2, n, "C(5,5),C(5,6):");
      OutBody& b = body(n, "C(5,5)");
      b.c_bar(4, 4) = v[0];
      b.c_bar(4, 5) = v[1];
    }
    if (l.find("Center of Gravity  (Xg,Yg,Zg):") != std::string::npos ||
        l.find("Center of Gravity (Xg,Yg,Zg):") != std::string::npos) {
      const auto v = numbersAfter(l, "(Xg,Yg,Zg):", ':');
      need(v, 3, n, "Center of Gravity (Xg,Yg,Zg):");
      OutBody& b = body(n, "Center of Gravity");
      b.has_cg = true;
      b.cg = Vec3(v[0], v[1], v[2]);
    }
    if (l.find("Radii of gyration:") != std::string::npos) {
      OutBody& b = body(n, "Radii of gyration");
      for (int r = 0; r < 3; ++r) {
        if (n + r >= lines.size()) failAt(path, n + 1, "'Radii of gyration:' needs three lines");
        const auto v = r == 0 ? numbersAfter(lines[n], "Radii of gyration:", ':') : text::numbersIn(lines[n + r]);
        need(v, 3, n + r, "Radii of gyration:");
        for (int c = 0; c < 3; ++c) b.radii(r, c) = v[c];
      }
      b.has_radii = !b.radii.isZero();
    }
    if (l.find("Global body and external mass matrix:") != std::string::npos) {
      OutBody& b = body(n, "Global body and external mass matrix");
      for (int r = 0; r < 6; ++r) {
        if (n + 1 + r >= lines.size()) failAt(path, n + 1, "the mass matrix needs six lines");
        const auto v = text::numbersIn(lines[n + 1 + r]);
        need(v, 6, n + 1 + r, "Global body and external mass matrix:");
        for (int c = 0; c < 6; ++c) b.mass(r, c) = v[c];
      }
      b.has_mass = !b.mass.isZero();
    }
    if (l.find("Wave period (sec) =") != std::string::npos) {
      const auto v = numbersAfter(l, "Wave period (sec) =", '=');
      need(v, 1, n, "Wave period (sec) =");
      out.periods.push_back(v[0]);
    }
  }
  for (std::size_t b = 0; b < out.bodies.size(); ++b)
    out.bodies[b].name = b < out.gdf_names.size() ? out.gdf_names[b] : "body" + std::to_string(b + 1);
  if (!(out.ulen > 0) && !std::isnan(out.ulen)) failAt(path, 0, "Length scale " + show(out.ulen) + " is not positive");
  if (!(out.gravity > 0) && !std::isnan(out.gravity)) failAt(path, 0, "Gravity " + show(out.gravity) + " is not positive");
  return out;
}

// The resolved parameters of a run.
struct Run {
  double ulen = 1.0, density = kDefaultDensity, gravity = kDefaultGravity, depth = kInfiniteDepth;
  int iper = 1;
  std::vector<Vec3> reference_points;  // per body (empty: origin)
};

// Mode index 1..6B -> 0..6B-1 (growing `modes` as it goes).
int modeIndex(double v, const std::string& file, std::size_t line, int& modes) {
  // The range first: lround of a number beyond long is unspecified. At most
  // limits::kMaxDatabaseModes (6 per body, database_limits.h), as every database reader.
  auto refuse = [&] {
    failAt(file, line, "mode index " + show(v) + " is not 1..6B (B bodies, 6 rigid-body modes each; at most " +
                           std::to_string(limits::kMaxDatabaseBodies) + " bodies, " +
                           std::to_string(limits::kMaxDatabaseModes) + " modes)");
  };
  if (!(v >= 0.5 && v < limits::kMaxDatabaseModes + 0.5)) refuse();
  const int i = static_cast<int>(std::lround(v));
  if (std::abs(v - i) > 1e-9 || i < 1 || i > limits::kMaxDatabaseModes) refuse();
  modes = std::max(modes, i);
  return i - 1;
}

int radiationPower(int i, int j) { return 3 + (i % 6 >= 3) + (j % 6 >= 3); }  // L^k of A and B/w

double perToOmega(double per, const Run& o, const std::string& file, std::size_t line) {
  double w = 0;
  switch (o.iper) {
    case 1: w = 2.0 * kPi / per; break;
    case 2: w = per; break;
    case 3: w = std::sqrt(per * o.gravity / o.ulen); break;
    case 4:
      if (std::isinf(o.depth)) w = std::sqrt(per * o.gravity / o.ulen);
      else w = dispersionOmega(per / o.ulen, o.depth, o.gravity);
      break;
    default: throw Error("WAMIT import: iper must be 1, 2, 3 or 4");
  }
  if (!(w > 0) || !std::isfinite(w)) failAt(file, line, "PER = " + show(per) + " is not a valid frequency");
  return w;
}

// The frequencies of the .1 file; the other files' rows are matched to them.
struct FrequencyTable {
  std::vector<double> omega;
  std::vector<double> per;  // as printed in the .1
  int find(double w) const {
    for (std::size_t k = 0; k < omega.size(); ++k)
      if (std::abs(omega[k] - w) <= kFrequencyMatchTolerance * w) return static_cast<int>(k);
    return -1;
  }
  int add(double w, double p) {
    const int k = find(w);
    if (k >= 0) return k;
    omega.push_back(w);
    per.push_back(p);
    return static_cast<int>(omega.size() - 1);
  }
  int require(double w, double p, const std::string& file, std::size_t line, const std::string& f1) const {
    const int k = find(w);
    if (k >= 0) return k;
    std::size_t best = 0;
    for (std::size_t j = 1; j < omega.size(); ++j)
      if (std::abs(omega[j] - w) < std::abs(omega[best] - w)) best = j;
    failAt(file, line,
           "PER = " + show(p) + " matches no frequency of '" + f1 + "' within a relative " +
               show(kFrequencyMatchTolerance) + " (nearest there: PER = " + show(per[best]) + ")");
  }
};

// The lines of a numeric file: blank lines skipped; the first non-blank line may be WAMIT's
// header (" WAMIT Numeric Output -- Filename ...": text, not starting with a number); every other
// line must be numbers.
template <typename F>
void forEachRow(const std::string& file, F&& row) {
  const auto lines = text::readLines(file);
  std::vector<double> v;
  bool first = true;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    if (lines[n].find_first_not_of(" \t") == std::string::npos) continue;
    const bool numbers = text::parseNumbers(lines[n], v);
    if (!numbers) {
      std::istringstream first_token(lines[n]);
      std::string token;
      first_token >> token;
      if (first && text::numbersIn(token).empty()) {
        first = false;
        continue;  // header line
      }
      failAt(file, n + 1, "not a line of numbers: '" + lines[n] + "'");
    }
    first = false;
    row(v, n + 1);
  }
}

struct Headings {
  std::vector<double> deg;  // in order of appearance
  int index(double d) {
    for (std::size_t k = 0; k < deg.size(); ++k)
      if (std::abs(deg[k] - d) <= kHeadingMatchToleranceDeg) return static_cast<int>(k);
    deg.push_back(d);
    return static_cast<int>(deg.size() - 1);
  }
  int find(double d) const {
    for (std::size_t k = 0; k < deg.size(); ++k)
      if (std::abs(deg[k] - d) <= kHeadingMatchToleranceDeg) return static_cast<int>(k);
    return -1;
  }
};

// Rows of the .3-type files: [(frequency, heading)] -> mode -> value.
using ComplexRows = std::map<std::pair<int, int>, std::map<int, Complex>>;

void readComplexFile(const std::string& file, const std::string& f1, const Run& o, const FrequencyTable& freqs,
                     Headings& headings, ComplexRows& rows, bool rao, int& modes) {
  forEachRow(file, [&](const std::vector<double>& v, std::size_t line) {
    if (v.size() != 7)
      failAt(file, line, "expected 7 numbers (PER BETA I Mod Pha Re Im), found " + std::to_string(v.size()));
    if (o.iper == 1 && v[0] <= 0) return;  // zero/infinite-period limits carry no excitation
    const int iw = freqs.require(perToOmega(v[0], o, file, line), v[0], file, line, f1);
    const int i = modeIndex(v[2], file, line, modes);
    // Excitation: X = rho g A L^m Xbar; RAO: xi = A / L^n xibar. Conjugate for exp(-i w t).
    const bool rotation = i % 6 >= 3;
    const double scale = rao ? std::pow(o.ulen, -(rotation ? 1 : 0)) : o.density * o.gravity * std::pow(o.ulen, rotation ? 3 : 2);
    rows[{iw, headings.index(v[1])}][i] = Complex(v[5], -v[6]) * scale;
  });
}

// WAMIT's IPEROUT (what the numeric files' PER column holds) as the .out says it: the .out heads
// each period's results with "Wave period (sec) = T" whatever IPEROUT (WAMIT User Manual v7,
// 5.1), so the meaning of PER is the one (1 period, 2 rad/s, 3 K L, 4 k L, manual 4.2) that lands
// every PER of the .1 on a period of the .out, within the printed digits (7 significant; 2e-4
// relative allows the .1's and the .out's rounding and ULEN's). Period first: a run whose
// periods happen to equal its frequencies keeps WAMIT's default. 0 when the .out has no period.
int iperoutFromOut(const std::string& f1, const OutFile& out, Run run) {
  std::vector<double> omega_out;
  for (double t : out.periods)
    if (t > 0 && std::isfinite(t)) omega_out.push_back(2.0 * kPi / t);
  if (omega_out.empty() || !text::fileExists(f1)) return 0;
  std::vector<double> per;
  forEachRow(f1, [&](const std::vector<double>& v, std::size_t) {
    if (v.size() == 5) per.push_back(v[0]);  // limit rows (no damping) keep their -1 / 0 flags
  });
  if (per.empty()) return 0;
  for (int iper : {1, 2, 3, 4}) {
    if (iper == 4 && std::isinf(run.depth)) continue;  // k L = K L in deep water: 3 says it
    run.iper = iper;
    const bool every = std::all_of(per.begin(), per.end(), [&](double p) {
      if (!(p > 0)) return false;
      const double w = perToOmega(p, run, f1, 0);
      return std::any_of(omega_out.begin(), omega_out.end(), [&](double wo) { return std::abs(w - wo) <= 2e-4 * wo; });
    });
    if (every) return iper;
  }
  throw Error("WAMIT '" + f1 + "': its PER column (first " + show(per.front()) + ") matches none of the periods of '" +
              out.path + "' read as a period, a frequency, K L or k L (IPEROUT 1-4)");
}

MultiBodyDatabase readNumericFiles(const std::string& base, const Run& o, int bodies_expected) {
  if (!(o.ulen > 0) || !(o.density > 0) || !(o.gravity > 0)) throw Error("WAMIT import: ulen, density, gravity must be > 0");
  const std::string f1 = base + ".1";
  if (!text::fileExists(f1)) throw Error("WAMIT import: '" + f1 + "' not found");

  MultiBodyDatabase db;
  db.source = fs::exists(base + ".out") ? base + ".out" : f1;
  db.density = o.density;
  db.gravity = o.gravity;
  db.depth = o.depth;

  // ---- .1: added mass and damping ----
  int modes = 0;
  FrequencyTable freqs;
  struct Entry { int iw, i, j; double a, b; };
  std::vector<Entry> ab;
  std::vector<Entry> a_zero, a_inf;
  forEachRow(f1, [&](const std::vector<double>& v, std::size_t line) {
    if (v.size() != 4 && v.size() != 5)
      failAt(f1, line, "expected 4 or 5 numbers (PER I J A [B]), found " + std::to_string(v.size()));
    const int i = modeIndex(v[1], f1, line, modes), j = modeIndex(v[2], f1, line, modes);
    const double sA = o.density * std::pow(o.ulen, radiationPower(i, j));
    if (v.size() == 4) {
      // Limit rows: PER = -1 zero frequency, PER = 0 infinite frequency.
      if (v[0] == -1.0) a_zero.push_back({0, i, j, v[3] * sA, 0});
      else if (v[0] == 0.0) a_inf.push_back({0, i, j, v[3] * sA, 0});
      else failAt(f1, line, "a row without damping must have PER = -1 (zero frequency) or 0 (infinite frequency), found " + show(v[0]));
      return;
    }
    const double w = perToOmega(v[0], o, f1, line);
    ab.push_back({freqs.add(w, v[0]), i, j, v[3] * sA, v[4] * sA * w});
  });
  if (freqs.omega.empty()) throw Error("WAMIT file '" + f1 + "': no frequency with added mass and damping");

  // ---- excitation, its parts, RAOs ----
  Headings headings;
  ComplexRows ex, fk, sc, rao;
  const std::string f3 = text::fileExists(base + ".3") ? base + ".3" : base + ".2";
  const bool have_ex = text::fileExists(f3), have_fk = text::fileExists(base + ".3fk"),
             have_sc = text::fileExists(base + ".3sc"), have_rao = text::fileExists(base + ".4");
  if (have_ex) readComplexFile(f3, f1, o, freqs, headings, ex, false, modes);
  if (have_fk) readComplexFile(base + ".3fk", f1, o, freqs, headings, fk, false, modes);
  if (have_sc) readComplexFile(base + ".3sc", f1, o, freqs, headings, sc, false, modes);
  if (have_rao) readComplexFile(base + ".4", f1, o, freqs, headings, rao, true, modes);

  const int bodies = bodies_expected > 0 ? bodies_expected : std::max(1, (modes + 5) / 6);
  if (modes > 6 * bodies)
    throw Error("WAMIT import '" + base + "': mode index " + std::to_string(modes) + " in the numeric files, but the .out lists " +
                std::to_string(bodies) + " bodies (modes 1.." + std::to_string(6 * bodies) + ")");
  const Eigen::Index n = 6 * bodies;
  for (int b = 0; b < bodies; ++b) {
    MultiBodyDatabase::Body body;
    body.name = "body" + std::to_string(b + 1);
    if (static_cast<std::size_t>(b) < o.reference_points.size()) body.reference_point = o.reference_points[b];
    body.cg = body.reference_point;
    db.bodies.push_back(body);
  }

  // Frequencies ascending (WAMIT lists periods, usually descending).
  std::vector<int> order(freqs.omega.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return freqs.omega[a] < freqs.omega[b]; });
  std::vector<int> position(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = static_cast<int>(k);
  for (int k : order) db.omega.push_back(freqs.omega[k]);
  db.added_mass.assign(order.size(), Eigen::MatrixXd::Zero(n, n));
  db.damping.assign(order.size(), Eigen::MatrixXd::Zero(n, n));
  for (const auto& e : ab) {
    db.added_mass[position[e.iw]](e.i, e.j) = e.a;
    db.damping[position[e.iw]](e.i, e.j) = e.b;
  }
  auto limit = [&](const std::vector<Entry>& rows, bool& has, Eigen::MatrixXd& m) {
    if (rows.empty()) return;
    has = true;
    m = Eigen::MatrixXd::Zero(n, n);
    for (const auto& e : rows) m(e.i, e.j) = e.a;
  };
  limit(a_zero, db.has_added_mass_zero, db.added_mass_zero);
  limit(a_inf, db.has_added_mass_inf, db.added_mass_inf);

  std::vector<int> heading_order(headings.deg.size());
  for (std::size_t k = 0; k < heading_order.size(); ++k) heading_order[k] = static_cast<int>(k);
  std::sort(heading_order.begin(), heading_order.end(), [&](int a, int b) { return headings.deg[a] < headings.deg[b]; });
  for (int h : heading_order) db.heading.push_back(headings.deg[h] * kPi / 180.0);
  auto table = [&](const ComplexRows& r) {
    std::vector<std::vector<Eigen::VectorXcd>> t(heading_order.size(),
                                                 std::vector<Eigen::VectorXcd>(order.size(), Eigen::VectorXcd::Zero(n)));
    for (std::size_t ih = 0; ih < heading_order.size(); ++ih)
      for (std::size_t iw = 0; iw < order.size(); ++iw) {
        auto it = r.find({order[iw], heading_order[ih]});
        if (it == r.end()) continue;  // modes, periods or headings the run did not output: zero
        for (const auto& [mode, value] : it->second) t[ih][iw][mode] = value;
      }
    return t;
  };
  if (have_ex) db.excitation = table(ex);
  if (have_fk) db.froude_krylov = table(fk);
  if (have_sc) db.diffraction = table(sc);
  if (have_rao) db.rao = table(rao);

  // ---- mean drift: .8 momentum (far field), .9 pressure integration (near field) ----
  // Rows PER BETA1 BETA2 I Mod Pha Re Im; F = rho g A^2 L^m Fbar with m = 1 for forces, 2 for
  // moments (WAMIT manual 4.8). Only the unidirectional rows BETA1 = BETA2 (Re part) are kept.
  auto drift = [&](const std::string& file) {
    std::vector<std::vector<Eigen::VectorXd>> t;
    if (!text::fileExists(file)) return t;
    t.assign(heading_order.size(), std::vector<Eigen::VectorXd>(order.size(), Eigen::VectorXd::Zero(n)));
    forEachRow(file, [&](const std::vector<double>& v, std::size_t line) {
      if (v.size() != 8) failAt(file, line, "expected 8 numbers (PER BETA1 BETA2 I Mod Pha Re Im), found " + std::to_string(v.size()));
      if (o.iper == 1 && v[0] <= 0) return;
      if (std::abs(v[1] - v[2]) > kHeadingMatchToleranceDeg) return;  // bidirectional pair
      const int iw = freqs.require(perToOmega(v[0], o, file, line), v[0], file, line, f1);
      const int ih = headings.find(v[1]);
      if (ih < 0) failAt(file, line, "heading " + show(v[1]) + " deg is not in the excitation files");
      const std::size_t h = static_cast<std::size_t>(std::find(heading_order.begin(), heading_order.end(), ih) - heading_order.begin());
      const int i = modeIndex(v[3], file, line, modes);
      if (i >= n) failAt(file, line, "mode index " + std::to_string(i + 1) + " beyond the " + std::to_string(bodies) + " bodies");
      t[h][position[iw]][i] = v[6] * o.density * o.gravity * std::pow(o.ulen, i % 6 >= 3 ? 2 : 1);
    });
    return t;
  };
  db.drift_far_field = drift(base + ".8");
  db.drift_near_field = drift(base + ".9");

  // ---- .hst (each body's diagonal block) ----
  const std::string fh = base + ".hst";
  if (text::fileExists(fh)) {
    forEachRow(fh, [&](const std::vector<double>& v, std::size_t line) {
      if (v.size() != 3) failAt(fh, line, "expected 3 numbers (I J C), found " + std::to_string(v.size()));
      const int i = modeIndex(v[0], fh, line, modes), j = modeIndex(v[1], fh, line, modes);
      if (i >= n || j >= n) failAt(fh, line, "mode index beyond the " + std::to_string(bodies) + " bodies");
      if (i / 6 != j / 6) return;  // no hydrostatic coupling between bodies
      db.bodies[i / 6].hydrostatic_stiffness(i % 6, j % 6) =
          v[2] * o.density * o.gravity * std::pow(o.ulen, 2 + (i % 6 >= 3) + (j % 6 >= 3));
    });
  }
  return db;
}

std::string baseOf(const std::string& path) {
  const std::string ext = text::lower(fs::path(path).extension().string());
  for (const char* e : {".1", ".2", ".3", ".3fk", ".3sc", ".4", ".8", ".9", ".hst", ".out"})
    if (ext == e) return (fs::path(path).parent_path() / fs::path(path).stem()).string();
  return path;
}

}  // namespace

HydroDatabase importWamit(const std::string& base_in, const WamitOptions& o) {
  Run run;
  run.ulen = o.ulen;
  run.density = o.density;
  run.gravity = o.gravity;
  run.depth = o.depth;
  run.iper = o.iper;
  run.reference_points = {o.reference_point};
  MultiBodyDatabase db = readNumericFiles(baseOf(base_in), run, 0);
  db.validate();
  return selectBody(db);
}

MultiBodyDatabase readWamit(const std::string& path, const DatabaseOverrides& ov) {
  const std::string base = baseOf(path);
  Run run;
  OutFile out;
  const bool have_out = text::fileExists(base + ".out");
  std::vector<std::string> warnings;
  if (have_out) {
    out = readOut(base + ".out");
    if (!std::isnan(out.ulen)) run.ulen = out.ulen;
    if (!std::isnan(out.gravity)) run.gravity = out.gravity;
    if (!std::isnan(out.depth)) run.depth = out.depth;
    if (!std::isnan(out.density)) run.density = out.density;
    for (const auto& b : out.bodies) {
      run.reference_points.push_back(b.xbody);
      if (b.phibody != 0.0)
        warnings.push_back("WAMIT '" + out.path + "': body '" + b.name + "' has PHIBODY = " + show(b.phibody) +
                           " deg; its coefficients are in its own rotated axes");
    }
  } else if (!fs::exists(base + ".1")) {
    throw Error("WAMIT import: neither '" + base + ".out' nor '" + base + ".1' found");
  }
  if (!std::isnan(ov.length_scale)) run.ulen = ov.length_scale;
  if (!std::isnan(ov.density)) run.density = ov.density;
  else if (std::isnan(out.density))
    warnings.push_back("WAMIT output is nondimensional and holds no density: rho = " + show(run.density) +
                       " kg/m^3 assumed (set the database's 'density')");
  if (!std::isnan(ov.depth)) run.depth = ov.depth > 0 ? ov.depth : kInfiniteDepth;
  if (ov.has_reference_point) {
    if (run.reference_points.size() > 1)
      throw Error("WAMIT '" + base + "': a reference_point cannot be given for a file of " +
                  std::to_string(run.reference_points.size()) + " bodies (their XBODY are in the .out)");
    run.reference_points = {ov.reference_point};
  }
  if (!have_out && !fs::exists(base + ".1")) throw Error("WAMIT import: '" + base + ".1' not found");
  if (have_out)
    if (const int iper = iperoutFromOut(base + ".1", out, run); iper > 0) run.iper = iper;
  MultiBodyDatabase db = readNumericFiles(base, run, have_out && !out.bodies.empty() ? static_cast<int>(out.bodies.size()) : 0);
  db.warnings = warnings;
  // Hydrostatics and mass properties of the .out, per body (a .hst, if present, wins).
  const double rho_g = run.density * run.gravity;
  for (std::size_t b = 0; b < out.bodies.size() && b < db.bodies.size(); ++b) {
    const OutBody& ob = out.bodies[b];
    auto& body = db.bodies[b];
    body.name = ob.name;
    body.volume = ob.volume;
    body.center_of_buoyancy = ob.xbody + ob.cb;
    body.cg = ob.xbody + (ob.has_cg ? ob.cg : Vec3::Zero());
    if (ob.has_c && body.hydrostatic_stiffness.isZero())
      for (int i = 2; i < 6; ++i)
        for (int j = 2; j < 6; ++j)
          body.hydrostatic_stiffness(i, j) = ob.c_bar(i, j) * rho_g * std::pow(run.ulen, 2 + (i >= 3) + (j >= 3));
    if (ob.has_mass) {
      body.mass_matrix = ob.mass;
    } else if (ob.has_radii && ob.volume > 0) {
      // A freely floating body: m = rho V; I_ij = m r_ij |r_ij| about the body origin (WAMIT
      // manual 4.3, XPRDCT); the static moments m (x_g) about that origin.
      const double m = run.density * ob.volume;
      Mat3 cx;
      const Vec3 g = ob.has_cg ? ob.cg : Vec3::Zero();
      cx << 0, -g.z(), g.y(), g.z(), 0, -g.x(), -g.y(), g.x(), 0;
      body.mass_matrix.topLeftCorner<3, 3>() = m * Mat3::Identity();
      body.mass_matrix.topRightCorner<3, 3>() = -m * cx;
      body.mass_matrix.bottomLeftCorner<3, 3>() = m * cx;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) body.mass_matrix(3 + r, 3 + c) = m * ob.radii(r, c) * std::abs(ob.radii(r, c));
    }
  }
  db.validate();
  return db;
}

}  // namespace bhydro
