#include "cli_util.h"

#include <cmath>
#include <sstream>

#include <CLI/CLI.hpp>
#include <iostream>

#include "bhydro/error.h"
#include "bhydro/hydrostatics.h"
#include "bhydro/scene.h"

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

void MeshTransformOptions::addTo(CLI::App& app) {
  app.add_option("--translate", translate, "Move the mesh by X,Y,Z (m), applied last (a mesh about its CG: the CG's position)");
  app.add_option("--rotate", rotate, "Rotate the mesh by roll,pitch,yaw (degrees, R = Rz Ry Rx), after --scale");
  app.add_option("--scale", scale, "Scale the mesh uniformly (e.g. 0.001 for millimetres), applied first");
}

void MeshTransformOptions::apply(TriangleMesh& mesh) const {
  if (!(scale > 0)) throw Error("--scale must be positive, got " + std::to_string(scale));
  const Vec3 t = translate.empty() ? Vec3::Zero() : parseVec3(translate, "--translate");
  const Vec3 r = rotate.empty() ? Vec3::Zero() : parseVec3(rotate, "--rotate");
  applyMeshTransform(mesh, scale, r, t);
}

void warnAboutWaterplane(const TriangleMesh& mesh, double mass, double density, const std::string& what) {
  Vec3 lo, hi;
  mesh.boundingBox(lo, hi);
  if (hi.z() <= 0.0)
    std::cerr << "bhydro: warning: " << what << " is entirely submerged (top at z = " << hi.z()
              << " m): the calm waterplane z = 0 does not cut it; a mesh in body coordinates needs --translate\n";
  else if (lo.z() >= 0.0)
    std::cerr << "bhydro: warning: " << what << " is entirely above the calm water (bottom at z = " << lo.z()
              << " m); a mesh in body coordinates needs --translate\n";
  if (mass > 0.0) {
    const double displaced = density * computeHydrostatics(mesh, Vec3::Zero(), density, kDefaultGravity).volume;
    if (std::abs(displaced - mass) > 0.5 * mass)
      std::cerr << "bhydro: warning: " << what << " displaces " << displaced << " kg at z = 0 but its mass is " << mass
                << " kg: is the mesh placed right (--translate)?\n";
  }
}

}  // namespace bhydro::cli
