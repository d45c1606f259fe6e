// Line-oriented reading of the text outputs of WAMIT and NEMOH (internal to bhydro_core).
#pragma once

#include <string>
#include <vector>

namespace bhydro::text {

// All lines of a file (without line ends). Throws bhydro::Error naming the file if unreadable.
std::vector<std::string> readLines(const std::string& path);
// The lines of a file's contents, as readLines gives them: split at '\n', a '\r' before it
// dropped, no empty last line for a final '\n'.
std::vector<std::string> splitLines(const std::string& contents);
// Parses every whitespace- or comma-separated token as a number (Fortran 1.0D+00 accepted).
// False, with `out` unspecified, if some token is not a number or the line is empty.
bool parseNumbers(const std::string& line, std::vector<double>& out);
// All numbers found in a line, skipping the tokens that are not numbers ("XF = 1.2 - XG = 0").
std::vector<double> numbersIn(const std::string& line);
std::string lower(std::string s);
bool fileExists(const std::string& path);

}  // namespace bhydro::text
