// ANSYS AQWA-LINE listing (.LIS) reader (docs/file-formats.md#aqwa-lis).
//
// The listing is a line printer report: sections open with spaced-out banners
// ("* * * * H Y D R O D Y N A M I C   P A R A M E T E R S   F O R   S T R U C T U R E   1 * * * *"),
// pages with a '1' in column 1 (Fortran carriage control), tables in fixed-width columns with
// E-notation. The reader is one pass over the lines with a small state: the current section, the
// current structure and the current wave frequency of a hydrodynamic-parameters page.
#include "bhydro/aqwa_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "bhydro/error.h"
#include "bhydro/database_limits.h"
#include "bhydro/memory_readers.h"
#include "bhydro/waves.h"
#include "text_util.h"

namespace bhydro {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A whitespace-separated token and the column it starts at.
struct Token {
  std::string text;
  std::size_t column = 0;
};

std::vector<Token> tokenize(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    out.push_back({line.substr(start, i - start), start});
  }
  return out;
}

bool toNumber(const std::string& s, double& v) {
  const char* b = s.c_str();
  char* e = nullptr;
  v = std::strtod(b, &e);
  return e != b && *e == '\0' && std::isfinite(v);
}

// Half a unit of the last printed digit of a number as AQWA prints it ("0.253" -> 5e-4,
// "1.27E+01" -> 5e-2): how far the printed value may be from the one AQWA computed with.
double printedHalfUnit(const std::string& s) {
  const auto dot = s.find('.');
  const auto exp_at = s.find_first_of("eEdD");
  int decimals = 0;
  if (dot != std::string::npos) {
    const auto end = exp_at == std::string::npos ? s.size() : exp_at;
    decimals = static_cast<int>(end - dot - 1);
  }
  int exponent = 0;
  if (exp_at != std::string::npos) exponent = std::atoi(s.c_str() + exp_at + 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

// The integer after the spaced-out "S T R U C T U R E" of a banner, 0 when there is none.
int structureNumber(const std::string& line) {
  const std::string key = "S T R U C T U R E";
  const auto at = line.find(key);
  if (at == std::string::npos) return 0;
  std::size_t i = at + key.size();
  while (i < line.size() && line[i] == ' ') ++i;
  if (i >= line.size() || !std::isdigit(static_cast<unsigned char>(line[i]))) return 0;
  int s = 0;  // digits read with a cap, not atoi (whose overflow is undefined)
  for (; i < line.size() && std::isdigit(static_cast<unsigned char>(line[i])) && s <= 1000000; ++i) s = 10 * s + (line[i] - '0');
  return s;
}

enum class Section { kOther, kGlobal, kMass, kFrequencyTable, kHydrostatics, kHydrodynamic, kLowHigh, kDrift };

// Section banners (the structure-only banner "* * * * F O R   S T R U C T U R E   1 * * * *"
// keeps the section).
std::optional<Section> bannerSection(const std::string& line) {
  if (!contains(line, "* * * *")) return std::nullopt;
  if (contains(line, "G L O B A L   P A R A M E T E R S")) return Section::kGlobal;
  if (contains(line, "M A S S   A N D   I N E R T I A")) return Section::kMass;
  if (contains(line, "W A V E   F R E Q U E N C I E S")) return Section::kFrequencyTable;
  if (contains(line, "H Y D R O S T A T I C   P R O P E R T I E S")) return Section::kHydrostatics;
  if (contains(line, "L O W   &   H I G H")) return Section::kLowHigh;
  if (contains(line, "H Y D R O D Y N A M I C   P A R A M E T E R S")) return Section::kHydrodynamic;
  if (contains(line, "D R I F T")) return Section::kDrift;
  std::string rest = line;
  for (const std::string& filler : {std::string("*"), std::string("F O R   S T R U C T U R E")}) {
    for (auto p = rest.find(filler); p != std::string::npos; p = rest.find(filler)) rest.erase(p, filler.size());
  }
  for (char& c : rest)
    if (std::isdigit(static_cast<unsigned char>(c))) c = ' ';
  if (trim(rest).empty()) return std::nullopt;  // "F O R   S T R U C T U R E   n" only
  return Section::kOther;
}

// Which excitation table a title line opens (the checks in this order: the total's title
// contains the others').
enum class ForceTable { kNone, kTotal, kFroudeKrylov, kDiffraction, kRao };
ForceTable forceTableTitle(const std::string& trimmed) {
  if (!contains(trimmed, "VARIATION WITH WAVE PERIOD/FREQUENCY")) return ForceTable::kNone;
  if (startsWith(trimmed, "FROUDE KRYLOV + DIFFRACTION FORCES")) return ForceTable::kTotal;
  if (startsWith(trimmed, "FROUDE KRYLOV FORCES")) return ForceTable::kFroudeKrylov;
  if (startsWith(trimmed, "DIFFRACTION FORCES")) return ForceTable::kDiffraction;
  if (startsWith(trimmed, "R.A.O.S")) return ForceTable::kRao;  // not VEL / ACC R.A.O.S
  return ForceTable::kNone;
}

const char* const kDofLabels[6] = {"X", "Y", "Z", "RX", "RY", "RZ"};
const char* const kDriftDofNames[6] = {"SURGE", "SWAY", "HEAVE", "ROLL", "PITCH", "YAW"};

struct StructureData {
  bool has_mass = false;
  double mass = 0.0;
  bool has_cg = false;
  Vec3 cg = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
  double volume = 0.0;
  Vec3 cob = Vec3::Zero();
  Mat6 stiffness = Mat6::Zero();
};

// A [heading][frequency] table of 6-vectors per structure with what has been filled.
struct ForceData {
  std::map<int, std::vector<std::vector<CVec6>>> value;        // structure -> [h][w]
  std::map<int, std::vector<std::vector<int>>> filled;         // dof bits filled
  bool any() const { return !value.empty(); }
};

class LisReader {
 public:
  // `path` names the file in the messages; `lines` are its contents (text::readLines).
  LisReader(std::string path, std::vector<std::string> lines) : path_(std::move(path)), lines_(std::move(lines)) {}

  MultiBodyDatabase read() {
    for (line_ = 0; line_ < lines_.size(); ++line_) step();
    return assemble();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { failAt(line_, what); }
  [[noreturn]] void failAt(std::size_t line, const std::string& what) const {
    throw Error("AQWA listing '" + path_ + "', line " + std::to_string(line + 1) + ": " + what);
  }
  static std::string quoted(const std::string& s) { return "'" + trim(s) + "'"; }

  double valueAfterEquals(const std::string& line) const {
    const auto eq = line.rfind('=');
    double v = 0;
    if (eq == std::string::npos) fail("expected '= value' in " + quoted(line));
    const auto toks = tokenize(line.substr(eq + 1));
    if (toks.empty() || !toNumber(toks[0].text, v)) fail("expected a number after '=' in " + quoted(line));
    return v;
  }

  int currentStructure() const {
    if (structure_ <= 0) fail("a table before any 'S T R U C T U R E' banner");
    return structure_;
  }

  void step() {
    const std::string& line = lines_[line_];
    const std::string t = trim(line);
    if (const int s = structureNumber(line); s > 0) {
      // At most limits::kMaxDatabaseBodies (database_limits.h), as every database reader: the
      // matrices are 6B x 6B per frequency, and a fuzzed "S T R U C T U R E  1910" asked for 2.3 GB.
      if (s > limits::kMaxDatabaseBodies)
        fail("structure number " + std::to_string(s) + " is more than the " + std::to_string(limits::kMaxDatabaseBodies) +
             " structures a listing may hold");
      structure_ = s;
      structure_count_ = std::max(structure_count_, s);
    }
    if (const auto sec = bannerSection(line)) {
      section_ = *sec;
      page_frequency_.reset();
      return;
    }
    if (contains(line, "Unit System")) return unitSystem(line);
    switch (section_) {
      case Section::kGlobal:
        if (startsWith(t, "WATER  DEPTH")) depth_ = valueAfterEquals(line) * length_;
        else if (startsWith(t, "DENSITY  OF  WATER")) density_ = valueAfterEquals(line) * mass_ / std::pow(length_, 3);
        else if (startsWith(t, "ACCELERATION  DUE  TO GRAVITY")) gravity_ = valueAfterEquals(line) * length_;
        return;
      case Section::kMass: return massLine(t);
      case Section::kFrequencyTable: return frequencyTable(t);
      case Section::kHydrostatics: return hydrostaticsLine(line, t);
      case Section::kHydrodynamic:
      case Section::kLowHigh: return hydrodynamicLine(line, t);
      case Section::kDrift: return driftLine(t);
      case Section::kOther: return;
    }
  }

  // "* Hydrodynamic Solver Unit System : Metric: kg, m [N]" (or tonne, m [kN]).
  void unitSystem(const std::string& line) {
    const std::string units = trim(line.substr(line.find(':') + 1));
    if (contains(units, "kg") && contains(units, " m")) {
      mass_ = 1.0;
    } else if (contains(units, "tonne") && contains(units, " m")) {
      mass_ = 1000.0;  // forces in kN, masses in tonnes
    } else {
      fail("unit system " + quoted(units) + " is not supported (expected 'Metric: kg, m [N]' or 'Metric: tonne, m [kN]')");
    }
    if (contains(units, " km")) fail("unit system " + quoted(units) + " is not supported (lengths in km)");
  }

  // MASS AND INERTIA PROPERTIES: the "T O T A L" row (elements, mass, weight), the centre of
  // gravity and the 3 x 3 inertia matrix about it (the first row on the INERTIA MATRIX line, the
  // other two on the following non-blank lines).
  void massLine(const std::string& t) {
    if (startsWith(t, "T O T A L")) {
      const auto v = text::numbersIn(t.substr(9));
      if (v.size() < 2) fail("expected the element count, mass and weight in " + quoted(t));
      StructureData& s = data(currentStructure());
      s.mass = v[1] * mass_;
      s.has_mass = true;
    } else if (startsWith(t, "CENTRE OF GRAVITY")) {
      const auto v = text::numbersIn(t);
      if (v.size() != 3) fail("expected 3 coordinates in " + quoted(t));
      StructureData& s = data(currentStructure());
      s.cg = Vec3(v[0], v[1], v[2]) * length_;
      s.has_cg = true;
    } else if (startsWith(t, "INERTIA MATRIX")) {
      StructureData& s = data(currentStructure());
      std::vector<double> row = text::numbersIn(t);
      for (int r = 0; r < 3; ++r) {
        if (r > 0) {
          ++line_;
          while (line_ < lines_.size() && trim(lines_[line_]).empty()) ++line_;
          if (line_ >= lines_.size()) fail("the inertia matrix ends with the file");
          if (!text::parseNumbers(lines_[line_], row)) row.clear();
        }
        if (row.size() != 3) fail("inertia matrix row " + std::to_string(r + 1) + ": expected 3 numbers, found " + quoted(lines_[line_]));
        for (int c = 0; c < 3; ++c) s.inertia(r, c) = row[c] * mass_ * length_ * length_;
      }
    }
  }

  // WAVE FREQUENCIES/PERIODS AND DIRECTIONS: the frequency table (STRUCTURE, NUMBER, FREQUENCY
  // (RAD/SEC), (HERTZ), PERIOD, ...) and the direction table (STRUCTURE, DIRECTIONS 1 2 ...).
  void frequencyTable(const std::string& t) {
    if (!startsWith(t, "STRUCTURE")) return;
    const bool directions = contains(t, "DIRECTIONS");
    if (!directions && !contains(t, "FREQUENCY")) return;
    if ((directions && !heading_deg_.empty()) || (!directions && !omega_.empty())) return;  // printed again
    // Data rows follow the next dashed line; a dashed line ends them.
    std::size_t i = line_ + 1;
    while (i < lines_.size() && !startsWith(trim(lines_[i]), "---")) ++i;
    for (++i; i < lines_.size(); ++i) {
      const std::string& row = lines_[i];
      const std::string rt = trim(row);
      if (startsWith(rt, "---")) break;
      if (rt.empty()) continue;
      if (rt == "1") {
        // A page break inside the table: the page repeats the banner and the column headers.
        while (i < lines_.size() && !startsWith(trim(lines_[i]), "STRUCTURE")) ++i;
        while (i < lines_.size() && !startsWith(trim(lines_[i]), "---")) ++i;
        continue;
      }
      auto toks = tokenize(row);
      std::vector<double> v;
      std::vector<std::string> printed;
      for (const auto& tok : toks) {
        double x;
        if (toNumber(tok.text, x)) v.push_back(x), printed.push_back(tok.text);
      }
      if (directions) {
        // The structure number is in the STRUCTURE column (before column 10); directions after.
        std::size_t first = (!toks.empty() && toks[0].column < 10) ? 1 : 0;
        if (v.size() < first) failAt(i, "direction row " + quoted(row) + " holds no number");
        for (std::size_t k = first; k < v.size(); ++k) heading_deg_.push_back(v[k]);
        continue;
      }
      // The frequency column is the number followed by its value in hertz and its period.
      bool found = false;
      for (std::size_t k = 0; k + 2 < v.size() && !found; ++k) {
        if (!(v[k] > 0)) continue;
        const double hz = v[k] / (2 * kPi), period = 2 * kPi / v[k];
        if (std::abs(v[k + 1] - hz) <= 0.02 * hz + printedHalfUnit(printed[k + 1]) &&
            std::abs(v[k + 2] - period) <= 0.02 * period + printedHalfUnit(printed[k + 2])) {
          omega_.push_back(v[k] * 1.0);
          omega_tolerance_ = std::max(omega_tolerance_, printedHalfUnit(printed[k]));
          found = true;
        }
      }
      if (!found) failAt(i, "frequency table row " + quoted(row) + ": no FREQUENCY (RAD/SEC), HERTZ, PERIOD columns");
    }
    if (directions) {
      if (heading_deg_.empty()) fail("the direction table lists no direction");
      std::vector<double> sorted = heading_deg_;
      std::sort(sorted.begin(), sorted.end());
      sorted.erase(std::unique(sorted.begin(), sorted.end(), [](double a, double b) { return std::abs(a - b) < 1e-6; }),
                   sorted.end());
      heading_deg_ = sorted;
    } else {
      if (omega_.empty()) fail("the frequency table lists no frequency");
      for (std::size_t k = 1; k < omega_.size(); ++k)
        if (!(omega_[k] > omega_[k - 1]))
          fail("the frequency table is not strictly increasing (" + std::to_string(omega_[k - 1]) + " then " +
               std::to_string(omega_[k]) + " rad/s)");
    }
    line_ = i;
  }

  // HYDROSTATIC PROPERTIES: displacement, centre of buoyancy and the total hydrostatic stiffness
  // (rows HEAVE(Z), ROLL(RX), PITCH(RY), columns Z RX RY RZ, about the structure's CG).
  void hydrostaticsLine(const std::string& line, const std::string& t) {
    if (startsWith(t, "MESH BASED DISPLACEMENT")) {
      data(currentStructure()).volume = valueAfterEquals(line) * std::pow(length_, 3);
    } else if (contains(t, "BX =") || contains(t, "BY =") || contains(t, "BZ =")) {
      const int axis = contains(t, "BX =") ? 0 : contains(t, "BY =") ? 1 : 2;
      data(currentStructure()).cob(axis) = valueAfterEquals(line) * length_;
    } else if (startsWith(t, "HEAVE(") || startsWith(t, "ROLL (") || startsWith(t, "PITCH(")) {
      const int row = startsWith(t, "HEAVE(") ? 2 : startsWith(t, "ROLL (") ? 3 : 4;
      const auto eq = t.find('=');
      std::vector<double> v;
      if (eq == std::string::npos || !text::parseNumbers(t.substr(eq + 1), v) || v.size() < 3 || v.size() > 4)
        fail("hydrostatic stiffness row " + quoted(t) + ": expected 3 or 4 numbers (Z RX RY [RZ]) after '='");
      // Units: N/m (Z), N/rad and N m/rad: mass * length^k / s^2 with k = 0, 1, 2.
      for (std::size_t c = 0; c < v.size(); ++c) {
        const int col = 2 + static_cast<int>(c);
        const int rotations = (row >= 3) + (col >= 3);
        data(currentStructure()).stiffness(row, col) = v[c] * mass_ * std::pow(length_, rotations);
      }
    }
  }

  // HYDRODYNAMIC PARAMETERS pages: the wave frequency of the page, its ADDED MASS and DAMPING
  // tables (own and coupling) and the excitation tables.
  void hydrodynamicLine(const std::string& line, const std::string& t) {
    // "WAVE PERIOD = 157.079   WAVE FREQUENCY =  0.0400" or, on the low & high frequency pages,
    // "WAVE FREQUENCY =    0.0018(RAD/S)     ENCOUNTER FREQUENCY =    0.0018(RAD/S)".
    if (const auto key = line.find("WAVE FREQUENCY"); key != std::string::npos && line.find('=', key) != std::string::npos) {
      const std::string rest = trim(line.substr(line.find('=', key) + 1));
      const std::string printed = rest.substr(0, rest.find_first_of(" (\t"));
      double w = 0;
      if (!toNumber(printed, w) || !(w >= 0)) fail("wave frequency in " + quoted(t) + " is not a number");
      page_frequency_ = w;
      page_frequency_printed_ = printed;
      return;
    }
    if (const ForceTable kind = forceTableTitle(t); kind != ForceTable::kNone) {
      if (section_ == Section::kHydrodynamic) forceTable(kind);
      return;
    }
    const bool added_mass = t == "ADDED  MASS" || t == "ADDED MASS" || (contains(t, "ADDED MASS") && contains(t, "STR#"));
    const bool damping = t == "DAMPING" || (contains(t, "DAMPING") && contains(t, "STR#"));
    if (!added_mass && !damping) return;
    const int force_on = currentStructure();
    int motion_of = force_on;
    if (const auto at = t.rfind("STR#"); at != std::string::npos) {
      motion_of = std::atoi(t.c_str() + at + 4);
      if (motion_of <= 0) fail("no structure number after 'STR#' in " + quoted(t));
    }
    if (!page_frequency_) fail(std::string(added_mass ? "ADDED MASS" : "DAMPING") + " table before any 'WAVE FREQUENCY ='");
    const Mat6 m = dofTable(added_mass ? "ADDED MASS" : "DAMPING");
    // A: mass * length^k, B: mass * length^k / s, k = number of rotational indices.
    Mat6 scaled;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) scaled(r, c) = m(r, c) * mass_ * std::pow(length_, 2 - (r < 3) - (c < 3));
    const auto key = std::make_pair(force_on, motion_of);
    if (section_ == Section::kLowHigh) {
      if (!added_mass) return;  // the limits' damping is 0 (w = 0) or not used (w = inf)
      if (omega_.empty()) fail("low & high frequency added mass before the frequency table");
      if (*page_frequency_ < omega_.front()) added_mass_zero_[key] = scaled;
      else if (*page_frequency_ > omega_.back()) added_mass_inf_[key] = scaled;
      else fail("low & high frequency page at w = " + page_frequency_printed_ + " rad/s lies inside the frequency range");
      return;
    }
    const std::size_t w = frequencyIndex(*page_frequency_, page_frequency_printed_);
    auto& table = added_mass ? added_mass_[key] : damping_[key];
    if (table.empty()) table.assign(omega_.size(), std::nullopt);
    table[w] = scaled;
  }

  // Six rows labelled X Y Z RX RY RZ of six numbers each, after the title at line_.
  Mat6 dofTable(const std::string& what) {
    Mat6 m = Mat6::Zero();
    int row = 0;
    const std::size_t title = line_;
    for (++line_; line_ < lines_.size() && row < 6; ++line_) {
      const std::string t = trim(lines_[line_]);
      if (t.empty() || startsWith(t, "---")) continue;
      if (t == "1") fail(what + " table ends with the page after " + std::to_string(row) + " of 6 rows");
      const auto toks = tokenize(t);
      double first = 0;
      if (toks.size() < 2 || toks[0].text != kDofLabels[row] || !toNumber(toks[1].text, first)) {
        // The column header "X Y Z RX RY RZ" before the first row.
        if (row == 0 && !toks.empty() && toks[0].text == "X" && toks.size() >= 2 && !toNumber(toks[1].text, first)) continue;
        fail(what + " table (title line " + std::to_string(title + 1) + "): expected row '" + kDofLabels[row] +
             "' with 6 numbers, found " + quoted(t));
      }
      if (toks.size() != 7) fail(what + " row '" + kDofLabels[row] + "': expected 6 numbers, found " + quoted(t));
      for (int c = 0; c < 6; ++c)
        if (!toNumber(toks[c + 1].text, m(row, c)))
          fail(what + " row '" + kDofLabels[row] + "', column " + std::to_string(c + 1) + ": " + quoted(toks[c + 1].text) + " is not a number");
      ++row;
    }
    --line_;
    if (row < 6) fail(what + " table ends with the file after " + std::to_string(row) + " of 6 rows");
    return m;
  }

  // The entry of `table` nearest the printed value `v`; an error unless it lies within the printed
  // digits of both (`table_tolerance`: half a unit of the table's own last digit).
  std::size_t nearestIndex(const std::vector<double>& table, double table_tolerance, double v, const std::string& printed,
                           const std::string& what, const std::string& unit) const {
    if (table.empty()) fail("a " + what + "-dependent table before the " + what + " table");
    std::size_t best = 0;
    for (std::size_t k = 1; k < table.size(); ++k)
      if (std::abs(table[k] - v) < std::abs(table[best] - v)) best = k;
    if (std::abs(table[best] - v) > 1.01 * (printedHalfUnit(printed) + table_tolerance) + 1e-9) {
      std::ostringstream s;
      s << what << " " << printed << " " << unit << " is not in the " << what << " table (nearest " << table[best] << ")";
      fail(s.str());
    }
    return best;
  }
  std::size_t frequencyIndex(double w, const std::string& printed) const {
    return nearestIndex(omega_, omega_tolerance_, w, printed, "frequency", "rad/s");
  }
  std::size_t headingIndex(double deg, const std::string& printed) const {
    return nearestIndex(heading_deg_, 0.0, deg, printed, "direction", "deg");
  }

  // PERIOD FREQ [DIRECTION] then AMP PHASE for X Y Z RX RY RZ; the direction is printed on the
  // first row of each direction's block.
  void forceTable(ForceTable kind) {
    const int s = currentStructure();
    ForceData& table = kind == ForceTable::kTotal ? total_
                       : kind == ForceTable::kFroudeKrylov ? froude_krylov_
                       : kind == ForceTable::kDiffraction ? diffraction_ : rao_;
    if (omega_.empty() || heading_deg_.empty()) fail("an excitation table before the frequency and direction tables");
    auto& value = table.value[s];
    auto& filled = table.filled[s];
    if (value.empty()) {
      value.assign(heading_deg_.size(), std::vector<CVec6>(omega_.size(), CVec6::Zero()));
      filled.assign(heading_deg_.size(), std::vector<int>(omega_.size(), 0));
    }
    std::optional<std::size_t> heading;
    bool started = false;
    std::size_t i = line_ + 1;
    for (; i < lines_.size(); ++i) {
      const std::string t = trim(lines_[i]);
      if (t.empty()) continue;
      const auto toks = tokenize(t);
      std::vector<double> v(toks.size());
      bool numeric = true;
      for (std::size_t k = 0; k < toks.size() && numeric; ++k) numeric = toNumber(toks[k].text, v[k]);
      if (!numeric || t == "1") {
        if (started || t == "1") break;
        if (i > line_ + 12) failAt(i, "excitation table without rows");
        continue;  // the column headers
      }
      started = true;
      std::size_t at = 2;
      if (toks.size() == 15) {
        heading = headingIndex(v[2], toks[2].text);
        at = 3;
      } else if (toks.size() != 14) {
        failAt(i, "excitation row " + quoted(t) + ": expected 14 or 15 numbers (PERIOD FREQ [DIRECTION] 6 x AMP PHASE), found " +
                      std::to_string(toks.size()));
      }
      if (!heading) failAt(i, "excitation row " + quoted(t) + " before any DIRECTION");
      line_ = i;
      const std::size_t w = frequencyIndex(v[1], toks[1].text);
      const double k = solveDispersion(omega_[w], depth_, gravity_);
      const double beta = heading_deg_[*heading] * kDeg;
      const Vec3& cg = data(s).cg;
      // AQWA's phase is a lag behind the wave crest at the structure's CG: f(t) = |F| cos(w t - phi)
      // = Re{|F| e^{i phi} e^{-i w t}} (ANSYS Aqwa Reference Manual, "Phase angle"). Our wave has its
      // crest at the origin: eta = Re{e^{i(k x cos b + k y sin b - w t)}} = e^{i k.x_G} times AQWA's.
      const Complex to_origin = std::polar(1.0, k * (cg.x() * std::cos(beta) + cg.y() * std::sin(beta)));
      CVec6 f;
      for (int d = 0; d < 6; ++d) {
        const double amp = v[at + 2 * d], phase = v[at + 2 * d + 1];
        if (amp < 0) failAt(i, "excitation row " + quoted(t) + ": negative amplitude " + toks[at + 2 * d].text);
        // Forces in mass units * m/s^2 per m (moments * m); RAOs: m/m and deg/m for rotations.
        const double unit = kind == ForceTable::kRao ? (d < 3 ? 1.0 : kDeg) : mass_ * (d < 3 ? 1.0 : length_);
        f(d) = std::polar(amp * unit, phase * kDeg) * to_origin;
      }
      value[*heading][w] = f;
      filled[*heading][w] = 1;
    }
    line_ = i - 1;
  }

  // WAVE-DRIFT LOADS: a header holding "(RADIANS/SEC)" followed by the directions of the block,
  // a line naming the dof (SURGE(X), SWAY(Y), ..., YAW(RZ)), then one row per frequency:
  // the frequency and the mean load per direction (per unit wave amplitude squared).
  void driftLine(const std::string& t) {
    if (t == "1") return;  // a page break (a '1' in column 1), not a row
    if (const auto at = t.find("(RADIANS/SEC)"); at != std::string::npos) {
      drift_headings_.clear();
      for (const auto& tok : tokenize(t.substr(at + 13))) {
        double d;
        if (!toNumber(tok.text, d)) fail("drift header " + quoted(t) + ": " + quoted(tok.text) + " is not a direction");
        drift_headings_.push_back(headingIndex(d, tok.text));
      }
      drift_dof_ = -1;
      return;
    }
    const auto toks = tokenize(t);
    if (!toks.empty() && (toks.size() == 1 || toks[1].text[0] == '(')) {
      std::string word = toks[0].text.substr(0, toks[0].text.find('('));
      std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return std::toupper(c); });
      for (int d = 0; d < 6; ++d)
        if (word == kDriftDofNames[d]) {
          drift_dof_ = d;
          return;
        }
    }
    std::vector<double> v;
    if (drift_dof_ < 0 || !text::parseNumbers(t, v)) return;
    if (drift_headings_.empty()) fail("drift row " + quoted(t) + " before the '(RADIANS/SEC)' header of its directions");
    if (v.size() != drift_headings_.size() + 1)
      fail("drift row " + quoted(t) + ": expected the frequency and " + std::to_string(drift_headings_.size()) + " values");
    const std::size_t w = frequencyIndex(v[0], toks[0].text);
    auto& table = drift_[currentStructure()];
    if (table.empty()) table.assign(heading_deg_.size(), std::vector<Vec6>(omega_.size(), Vec6::Zero()));
    for (std::size_t h = 0; h < drift_headings_.size(); ++h)
      table[drift_headings_[h]][w](drift_dof_) = v[h + 1] * mass_ * (drift_dof_ < 3 ? 1.0 : length_) / length_;
    drift_dofs_seen_ |= 1 << drift_dof_;
  }

  StructureData& data(int s) { return structures_[s]; }

  MultiBodyDatabase assemble() {
    MultiBodyDatabase db;
    db.source = path_;
    if (structure_count_ == 0) throw Error("AQWA listing '" + path_ + "': no 'S T R U C T U R E' banner (not an AQWA-LINE listing?)");
    if (omega_.empty()) throw Error("AQWA listing '" + path_ + "': no 'W A V E   F R E Q U E N C I E S' table");
    if (heading_deg_.empty()) throw Error("AQWA listing '" + path_ + "': no wave DIRECTIONS table");
    if (!std::isfinite(density_) || !std::isfinite(gravity_) || !std::isfinite(depth_))
      throw Error("AQWA listing '" + path_ + "': no 'G L O B A L   P A R A M E T E R S' (water depth, density, gravity)");
    db.density = density_;
    db.gravity = gravity_;
    db.depth = depth_;
    db.omega = omega_;
    for (double d : heading_deg_) db.heading.push_back(d * kDeg);
    const int nb = structure_count_;
    const auto n = static_cast<Eigen::Index>(6 * nb);
    for (int s = 1; s <= nb; ++s) {
      StructureData& sd = data(s);
      MultiBodyDatabase::Body body;
      body.name = "structure" + std::to_string(s);
      if (!sd.has_cg) db.warnings.push_back("structure " + std::to_string(s) + ": no CENTRE OF GRAVITY; the origin is assumed");
      body.cg = sd.cg;
      body.reference_point = sd.cg;  // AQWA's tables are "WITH RESPECT TO STRUCTURE COG"
      body.volume = sd.volume;
      body.center_of_buoyancy = sd.cob;
      // AQWA prints the heave, roll and pitch rows in full (columns Z RX RY RZ); the others are 0.
      body.hydrostatic_stiffness = sd.stiffness;
      if (sd.has_mass) {
        body.mass_matrix.topLeftCorner<3, 3>() = sd.mass * Mat3::Identity();
        body.mass_matrix.bottomRightCorner<3, 3>() = sd.inertia;  // about the CG = reference point
      }
      db.bodies.push_back(body);
    }
    auto full = [&](const std::map<std::pair<int, int>, std::vector<std::optional<Mat6>>>& blocks, const char* what) {
      std::vector<Eigen::MatrixXd> out(omega_.size(), Eigen::MatrixXd::Zero(n, n));
      for (int a = 1; a <= nb; ++a) {
        const auto own = blocks.find({a, a});
        if (own == blocks.end())
          throw Error("AQWA listing '" + path_ + "': no " + what + " table for structure " + std::to_string(a));
      }
      for (const auto& [key, per_w] : blocks) {
        const auto [a, b] = key;
        if (a > nb || b > nb || a < 1 || b < 1)
          throw Error("AQWA listing '" + path_ + "': " + what + " table for structure " + std::to_string(b) + " of a file of " +
                      std::to_string(nb) + " structures");
        for (std::size_t w = 0; w < omega_.size(); ++w) {
          if (!per_w[w])
            throw Error("AQWA listing '" + path_ + "': no " + what + " table for the force on structure " + std::to_string(a) +
                        " due to structure " + std::to_string(b) + " at w = " + std::to_string(omega_[w]) + " rad/s");
          out[w].block<6, 6>(6 * (a - 1), 6 * (b - 1)) = *per_w[w];
        }
      }
      return out;
    };
    db.added_mass = full(added_mass_, "ADDED MASS");
    db.damping = full(damping_, "DAMPING");
    if (nb > 1) {
      bool coupled = false;
      for (const auto& [key, _] : added_mass_) coupled = coupled || key.first != key.second;
      if (!coupled) db.warnings.push_back("no coupling ADDED MASS / DAMPING tables (STR#): the structures are taken as not interacting");
    }
    auto limit = [&](const std::map<std::pair<int, int>, Mat6>& blocks, bool& has, Eigen::MatrixXd& out) {
      if (blocks.empty()) return;
      has = true;
      out = Eigen::MatrixXd::Zero(n, n);
      for (const auto& [key, m] : blocks) out.block<6, 6>(6 * (key.first - 1), 6 * (key.second - 1)) = m;
    };
    limit(added_mass_zero_, db.has_added_mass_zero, db.added_mass_zero);
    limit(added_mass_inf_, db.has_added_mass_inf, db.added_mass_inf);

    auto forces = [&](const ForceData& t, const char* what) {
      std::vector<std::vector<Eigen::VectorXcd>> out;
      if (!t.any()) return out;
      out.assign(heading_deg_.size(), std::vector<Eigen::VectorXcd>(omega_.size(), Eigen::VectorXcd::Zero(n)));
      for (int s = 1; s <= nb; ++s) {
        const auto it = t.value.find(s);
        if (it == t.value.end())
          throw Error("AQWA listing '" + path_ + "': no " + what + " table for structure " + std::to_string(s));
        const auto& filled = t.filled.at(s);
        for (std::size_t h = 0; h < heading_deg_.size(); ++h)
          for (std::size_t w = 0; w < omega_.size(); ++w) {
            if (!filled[h][w])
              throw Error("AQWA listing '" + path_ + "': " + what + " of structure " + std::to_string(s) + " has no row for direction " +
                          std::to_string(heading_deg_[h]) + " deg at w = " + std::to_string(omega_[w]) + " rad/s");
            out[h][w].segment<6>(6 * (s - 1)) = it->second[h][w];
          }
      }
      return out;
    };
    db.froude_krylov = forces(froude_krylov_, "FROUDE KRYLOV FORCES");
    db.diffraction = forces(diffraction_, "DIFFRACTION FORCES");
    db.excitation = forces(total_, "FROUDE KRYLOV + DIFFRACTION FORCES");
    db.rao = forces(rao_, "R.A.O.S");
    if (db.excitation.empty() && !db.froude_krylov.empty() && !db.diffraction.empty()) {
      db.excitation = db.froude_krylov;
      for (std::size_t h = 0; h < db.excitation.size(); ++h)
        for (std::size_t w = 0; w < omega_.size(); ++w) db.excitation[h][w] += db.diffraction[h][w];
    }
    if (db.excitation.empty()) db.warnings.push_back("no wave excitation tables (FROUDE KRYLOV + DIFFRACTION FORCES)");
    if (!drift_.empty()) {
      // AQWA-LINE's default drift is the far field (momentum) surge, sway and yaw; a table with
      // heave, roll or pitch is the near field (pressure integration).
      const bool near_field = (drift_dofs_seen_ & 0b011100) != 0;
      auto& out = near_field ? db.drift_near_field : db.drift_far_field;
      out.assign(heading_deg_.size(), std::vector<Eigen::VectorXd>(omega_.size(), Eigen::VectorXd::Zero(n)));
      for (const auto& [s, table] : drift_)
        for (std::size_t h = 0; h < heading_deg_.size(); ++h)
          for (std::size_t w = 0; w < omega_.size(); ++w) out[h][w].segment<6>(6 * (s - 1)) = table[h][w];
    }
    db.validate();
    return db;
  }

  std::string path_;
  std::vector<std::string> lines_;
  std::size_t line_ = 0;
  Section section_ = Section::kOther;
  int structure_ = 0;
  int structure_count_ = 0;
  double mass_ = 1.0;    // kg per mass unit of the file
  double length_ = 1.0;  // m per length unit of the file
  double depth_ = std::numeric_limits<double>::quiet_NaN();
  double density_ = std::numeric_limits<double>::quiet_NaN();
  double gravity_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> omega_, heading_deg_;
  double omega_tolerance_ = 0.0;  // half a unit of the frequency table's last printed digit
  std::map<int, StructureData> structures_;
  std::optional<double> page_frequency_;
  std::string page_frequency_printed_;
  std::map<std::pair<int, int>, std::vector<std::optional<Mat6>>> added_mass_, damping_;
  std::map<std::pair<int, int>, Mat6> added_mass_zero_, added_mass_inf_;
  ForceData total_, froude_krylov_, diffraction_, rao_;
  std::vector<std::size_t> drift_headings_;
  int drift_dof_ = -1;
  int drift_dofs_seen_ = 0;
  std::map<int, std::vector<std::vector<Vec6>>> drift_;
};

}  // namespace

MultiBodyDatabase readAqwaLis(const std::string& path) { return LisReader(path, text::readLines(path)).read(); }

MultiBodyDatabase readAqwaLisFromMemory(const std::string& bytes, const std::string& name) {
  return LisReader(name, text::splitLines(bytes)).read();
}

}  // namespace bhydro
