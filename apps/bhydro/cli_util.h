// Small parsing helpers shared by the bhydro sub-commands.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bhydro/mesh.h"
#include "bhydro/types.h"

namespace CLI {
class App;
}

namespace bhydro::cli {

// "X,Y,Z" -> vector; throws bhydro::Error naming `option` on anything else.
Vec3 parseVec3(const std::string& text, const std::string& option);
// --density and --gravity: positive and finite, an Error naming the option otherwise.
void checkWaterOptions(double density, double gravity);
// The whole of `text` as a number (std::stod's forms, inf and nan included), or nothing.
std::optional<double> parseNumber(const std::string& text);
// "a,b,c" -> numbers.
std::vector<double> parseList(const std::string& text, const std::string& option);

// --translate X,Y,Z / --rotate R,P,Y (degrees) / --scale S: a mesh given in body coordinates (e.g.
// about its CG, as WEC-Sim's STL files are) placed in the mesh frame: scale, rotate, translate.
struct MeshTransformOptions {
  std::string translate, rotate;
  double scale = 1.0;
  void addTo(CLI::App& app);
  void apply(TriangleMesh& mesh) const;
};
// Warns on stderr when the calm waterplane z = 0 does not cut the hull as expected: entirely
// submerged or entirely above the water, or (mass > 0) a displacement far from the mass.
void warnAboutWaterplane(const TriangleMesh& mesh, double mass, double density, const std::string& what);

}  // namespace bhydro::cli
