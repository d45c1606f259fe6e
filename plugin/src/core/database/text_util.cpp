#include "text_util.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "bhydro/error.h"

namespace bhydro::text {

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open '" + path + "'");
  std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return splitLines(contents);
}

std::vector<std::string> splitLines(const std::string& contents) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < contents.size()) {
    std::size_t end = contents.find('\n', start);
    if (end == std::string::npos) end = contents.size();
    std::string line = contents.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

namespace {
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> t;
  std::string cur;
  for (char c : line) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
      if (!cur.empty()) t.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) t.push_back(cur);
  return t;
}

bool toNumber(std::string s, double& v) {
  for (auto& c : s)
    if (c == 'D' || c == 'd') c = 'E';
  const char* b = s.c_str();
  char* e = nullptr;
  v = std::strtod(b, &e);
  return e != b && *e == '\0';
}
}  // namespace

bool parseNumbers(const std::string& line, std::vector<double>& out) {
  out.clear();
  for (const auto& t : tokens(line)) {
    double v;
    if (!toNumber(t, v)) return false;
    out.push_back(v);
  }
  return !out.empty();
}

std::vector<double> numbersIn(const std::string& line) {
  std::vector<double> out;
  for (const auto& t : tokens(line)) {
    double v;
    if (toNumber(t, v)) out.push_back(v);
  }
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool fileExists(const std::string& path) { return std::filesystem::is_regular_file(path); }

}  // namespace bhydro::text
