// Small parsing helpers shared by the bhydro sub-commands.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bhydro/types.h"

namespace bhydro::cli {

// "X,Y,Z" -> vector; throws bhydro::Error naming `option` on anything else.
Vec3 parseVec3(const std::string& text, const std::string& option);
// --density and --gravity: positive and finite, an Error naming the option otherwise.
void checkWaterOptions(double density, double gravity);
// The whole of `text` as a number (std::stod's forms, inf and nan included), or nothing.
std::optional<double> parseNumber(const std::string& text);
// "a,b,c" -> numbers.
std::vector<double> parseList(const std::string& text, const std::string& option);

}  // namespace bhydro::cli
