#include "cli_util.h"

#include <cmath>
#include <sstream>

#include "bhydro/error.h"

namespace bhydro::cli {

std::optional<double> parseNumber(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  while (used < text.size() && std::isspace(static_cast<unsigned char>(text[used]))) ++used;
  if (text.empty() || used != text.size()) return std::nullopt;
  return v;
}

std::vector<double> parseList(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const std::optional<double> v = parseNumber(item);
    if (!v || !std::isfinite(*v)) throw Error(option + ": '" + text + "' is not a comma-separated list of numbers");
    out.push_back(*v);
  }
  if (out.empty()) throw Error(option + ": empty list");
  return out;
}

void checkWaterOptions(double density, double gravity) {
  if (!(density > 0.0) || !std::isfinite(density))
    throw Error("--density must be a positive, finite water density (kg/m^3), got " + std::to_string(density));
  if (!(gravity > 0.0) || !std::isfinite(gravity))
    throw Error("--gravity must be positive and finite (m/s^2), got " + std::to_string(gravity));
}

Vec3 parseVec3(const std::string& text, const std::string& option) {
  const auto v = parseList(text, option);
  if (v.size() != 3) throw Error(option + ": expected three numbers X,Y,Z, got '" + text + "'");
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace bhydro::cli
