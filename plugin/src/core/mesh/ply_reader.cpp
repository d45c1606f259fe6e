// PLY polygon files (Turk 1994, "The PLY polygon file format"; the header grammar as in Paul
// Bourke's copy of that note): a header of `format`, `element NAME COUNT` and `property TYPE NAME`
// / `property list COUNT_TYPE ITEM_TYPE NAME` lines up to `end_header`, then each element's
// instances in header order, in ASCII (whitespace-separated numbers) or binary (packed values
// of the stated types, little or big endian).
#include "ply_reader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <vector>

#include "bhydro/error.h"

namespace bhydro {
namespace {

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct TypeName {
  const char* name;
  Type type;
};
// Both spellings of the note (char, uchar, ...) and of later writers (int8, uint8, ...).
constexpr TypeName kTypes[] = {{"char", Type::kInt8},      {"int8", Type::kInt8},       {"uchar", Type::kUint8},
                               {"uint8", Type::kUint8},    {"short", Type::kInt16},     {"int16", Type::kInt16},
                               {"ushort", Type::kUint16},  {"uint16", Type::kUint16},   {"int", Type::kInt32},
                               {"int32", Type::kInt32},    {"uint", Type::kUint32},     {"uint32", Type::kUint32},
                               {"float", Type::kFloat32},  {"float32", Type::kFloat32}, {"double", Type::kFloat64},
                               {"float64", Type::kFloat64}};

std::size_t sizeOf(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kUint8: return 1;
    case Type::kInt16:
    case Type::kUint16: return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32: return 4;
    case Type::kFloat64: return 8;
  }
  return 1;
}

bool isInteger(Type t) { return t != Type::kFloat32 && t != Type::kFloat64; }

// The range of an integer type (for ASCII values, which carry no type of their own).
void rangeOf(Type t, double& lo, double& hi) {
  switch (t) {
    case Type::kInt8: lo = -128.0, hi = 127.0; return;
    case Type::kUint8: lo = 0.0, hi = 255.0; return;
    case Type::kInt16: lo = -32768.0, hi = 32767.0; return;
    case Type::kUint16: lo = 0.0, hi = 65535.0; return;
    case Type::kInt32: lo = -2147483648.0, hi = 2147483647.0; return;
    case Type::kUint32: lo = 0.0, hi = 4294967295.0; return;
    default: lo = -HUGE_VAL, hi = HUGE_VAL; return;
  }
}

struct Property {
  std::string name;
  Type type = Type::kFloat32;  // the value's type, or a list's item type
  bool list = false;
  Type count_type = Type::kUint8;  // a list's count type
};

struct Element {
  std::string name;
  double count = 0.0;
  std::vector<Property> properties;
};

enum class Format { kAscii, kLittleEndian, kBigEndian };

std::string show(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

// Reads the values of the body one after another, in the file's format.
class BodyReader {
 public:
  BodyReader(const std::string& bytes, std::size_t start, Format format, const std::string& name)
      : bytes_(bytes), pos_(start), format_(format), name_(name) {}

  // The next value of type t, as a double; `what` names it in errors ("vertex 3 property 'x'").
  double next(Type t, const std::string& what) { return format_ == Format::kAscii ? nextAscii(t, what) : nextBinary(t, what); }

 private:
  [[noreturn]] void fail(const std::string& what, const std::string& why) const {
    throw Error("mesh file '" + name_ + "': PLY " + what + ": " + why);
  }

  double nextAscii(Type t, const std::string& what) {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    if (pos_ >= bytes_.size()) fail(what, "the file ends before this value");
    const std::size_t begin = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    const std::string token = bytes_.substr(begin, std::min<std::size_t>(pos_ - begin, 64));
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (pos_ - begin > 64 || end != token.c_str() + token.size() || token.empty())
      fail(what, "'" + token + "' is not a number");
    if (isInteger(t)) {
      double lo = 0.0, hi = 0.0;
      rangeOf(t, lo, hi);
      if (!(v == std::floor(v)) || v < lo || v > hi)
        fail(what, "value " + token + " is not an integer of the property's type (" + show(lo) + " .. " + show(hi) + ")");
    }
    return v;
  }

  double nextBinary(Type t, const std::string& what) {
    const std::size_t n = sizeOf(t);
    if (bytes_.size() - pos_ < n) fail(what, "the file ends inside this value");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    // Values are stored in the file's byte order; x86 and every target of this project is
    // little endian, so big-endian files are reversed.
    if (format_ == Format::kBigEndian) std::reverse(b, b + n);
    switch (t) {
      case Type::kInt8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case Type::kUint8: return b[0];
      case Type::kInt16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::kUint16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::kInt32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::kUint32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::kFloat32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::kFloat64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0.0;
  }

  const std::string& bytes_;
  std::size_t pos_;
  Format format_;
  const std::string& name_;
};

}  // namespace

bool looksLikePly(const std::string& bytes) {
  return bytes.rfind("ply\n", 0) == 0 || bytes.rfind("ply\r\n", 0) == 0;
}

TriangleMesh parsePly(const std::string& bytes, const std::string& name) {
  const std::string where = "mesh file '" + name + "'";
  if (!looksLikePly(bytes)) throw Error(where + " is not a PLY file: its first line is not 'ply'");
  // ---- Header ----
  Format format = Format::kAscii;
  bool have_format = false;
  std::vector<Element> elements;
  // The header ends at its end_header line; without one nothing after the magic line is trusted
  // (assimp 5.2.4 looped on such a file, issue 15).
  std::size_t header_end = std::string::npos;
  for (std::size_t at = bytes.find("\nend_header"); at != std::string::npos; at = bytes.find("\nend_header", at + 1)) {
    const std::size_t after = at + 11;
    if (after == bytes.size()) header_end = after;  // the last line of a file without a body
    if (after < bytes.size() && bytes[after] == '\n') header_end = after + 1;
    if (after + 1 < bytes.size() && bytes[after] == '\r' && bytes[after + 1] == '\n') header_end = after + 2;
    if (header_end != std::string::npos) break;
  }
  if (header_end == std::string::npos) throw Error(where + ": PLY header has no end_header line");
  std::size_t pos = bytes.find('\n') + 1;
  int line_number = 1;
  while (pos < header_end) {
    const std::size_t eol = bytes.find('\n', pos);
    std::string line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto fail = [&](const std::string& why) -> void {
      throw Error(where + ": PLY header line " + std::to_string(line_number) + " '" + line.substr(0, 80) + "' " + why);
    };
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header") break;
    if (word.empty() || word == "comment" || word == "obj_info") continue;
    if (word == "format") {
      std::string f, version;
      words >> f >> version;
      if (f == "ascii") format = Format::kAscii;
      else if (f == "binary_little_endian") format = Format::kLittleEndian;
      else if (f == "binary_big_endian") format = Format::kBigEndian;
      else fail("names no known format (ascii, binary_little_endian, binary_big_endian)");
      have_format = true;
    } else if (word == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      char* end = nullptr;
      e.count = std::strtod(count.c_str(), &end);
      if (e.name.empty() || count.empty() || end != count.c_str() + count.size() || !(e.count >= 0.0) ||
          e.count != std::floor(e.count))
        fail("has no valid element count");
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) fail("comes before any element");
      Property p;
      std::string type;
      words >> type;
      auto typeOf = [&](const std::string& t, Type& out) {
        for (const auto& k : kTypes)
          if (t == k.name) {
            out = k.type;
            return;
          }
        fail("has an unknown type '" + t.substr(0, 20) + "'");
      };
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        p.list = true;
        typeOf(count_type, p.count_type);
        typeOf(item_type, p.type);
        if (!isInteger(p.count_type)) fail("has a list count of a floating type");
      } else {
        typeOf(type, p.type);
      }
      words >> p.name;
      if (p.name.empty()) fail("has no property name");
      elements.back().properties.push_back(p);
    } else {
      fail("is not a PLY header line (format, element, property, comment, end_header)");
    }
  }
  if (!have_format) throw Error(where + ": PLY header has no format line");
  // Each element needs at least one byte per property in binary and two ("0 ") in ASCII: counts
  // whose minimum size exceeds the file are refused before anything is allocated for them (a
  // header claiming 2^31 vertices in a file of a few hundred bytes, issue 15).
  const double body = double(bytes.size() - header_end);
  double needed = 0.0;
  for (const auto& e : elements) {
    const double least = e.count * double(std::max<std::size_t>(1, e.properties.size())) * (format == Format::kAscii ? 2.0 : 1.0);
    needed += least;
    if (needed > body) {
      std::ostringstream s;
      s << where << ": its PLY header claims " << show(e.count) << " " << e.name << " element(s), which need at least "
        << show(least) << " bytes, but the file holds only " << show(body) << " bytes after the header";
      throw Error(s.str());
    }
  }
  // ---- Body ----
  TriangleMesh mesh;
  mesh.name = name;
  BodyReader in(bytes, header_end, format, name);
  bool have_vertices = false;
  for (const auto& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int xyz[3] = {-1, -1, -1}, rgb[3] = {-1, -1, -1}, indices = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if (is_vertex && !p.list) {
        const char* axes[3] = {"x", "y", "z"};
        const char* colours[3] = {"red", "green", "blue"};
        for (int c = 0; c < 3; ++c) {
          if (p.name == axes[c]) xyz[c] = int(k);
          if (p.name == colours[c]) rgb[c] = int(k);
        }
      }
      if (is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = int(k);
    }
    if (is_vertex) {
      if (have_vertices) throw Error(where + ": PLY header has two vertex elements");
      for (int c = 0; c < 3; ++c)
        if (xyz[c] < 0) throw Error(where + ": PLY vertex element has no property '" + std::string(1, char('x' + c)) + "'");
      have_vertices = true;
    }
    if (is_face && indices < 0) throw Error(where + ": PLY face element has no vertex_indices list");
    const bool colours = is_vertex && rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0;
    const std::size_t count = static_cast<std::size_t>(e.count);
    if (is_vertex) mesh.vertices.reserve(count);
    if (colours) mesh.vertex_colors.reserve(count);
    std::vector<double> values(e.properties.size());
    std::vector<double> polygon;
    for (std::size_t i = 0; i < count; ++i) {
      polygon.clear();
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        const auto what = [&] { return e.name + " " + std::to_string(i) + " property '" + p.name + "'"; };
        if (!p.list) {
          values[k] = in.next(p.type, what());
          continue;
        }
        const double n = in.next(p.count_type, what() + " (list count)");
        if (!(n >= 0.0)) throw Error(where + ": PLY " + what() + " has a negative list count " + show(n));
        // At least one byte an item: a count beyond the bytes left is caught by the reads
        // themselves, one item at a time, before anything is allocated for it.
        const bool keep = int(k) == indices;
        for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) {
          const double v = in.next(p.type, what() + " item " + std::to_string(j));
          if (keep) polygon.push_back(v);
        }
      }
      if (is_vertex) {
        mesh.vertices.emplace_back(values[xyz[0]], values[xyz[1]], values[xyz[2]]);
        if (colours) {
          std::array<float, 3> c{};
          for (int j = 0; j < 3; ++j) {
            const Property& p = e.properties[rgb[j]];
            c[j] = float(isInteger(p.type) ? values[rgb[j]] / 255.0 : values[rgb[j]]);
          }
          mesh.vertex_colors.push_back(c);
        }
      }
      if (is_face) {
        if (polygon.empty()) throw Error(where + ": PLY face " + std::to_string(i) + " has no vertex indices");
        for (double v : polygon)
          if (!(v >= 0.0) || v != std::floor(v) || v >= 2147483647.0)
            throw Error(where + ": PLY face " + std::to_string(i) + " has the vertex index " + show(v) +
                        ", which is not a vertex number");
        // A polygon as the fan of triangles (v0, v_j, v_j+1); points and lines have none.
        for (std::size_t j = 1; j + 1 < polygon.size(); ++j)
          mesh.triangles.push_back({int(polygon[0]), int(polygon[j]), int(polygon[j + 1])});
      }
    }
  }
  if (!have_vertices) throw Error(where + ": PLY header has no vertex element");
  const double nv = double(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      if (mesh.triangles[t][c] >= nv)
        throw Error(where + ": PLY face index " + std::to_string(mesh.triangles[t][c]) + " (triangle " +
                    std::to_string(t) + ") is past the " + show(nv) + " vertices");
  return mesh;
}

}  // namespace bhydro
