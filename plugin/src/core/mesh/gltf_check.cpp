// glTF structure checks before assimp (gltf_check.h). The rules are those of the Khronos glTF
// 2.0 specification (sections 3.6 "Buffers and Buffer Views", 3.6.2 "Accessors", 3.7.2
// "Meshes", 3.5 "Scenes" and "Nodes", 4.4 "GLB File Format Specification"); glTF 1.0 files
// (collections as objects keyed by id, byteStride on the accessor, KHR_binary_glTF's 20-byte
// header) are checked by the same rules.
#include "gltf_check.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "bhydro/error.h"
#include "bhydro/limits.h"

namespace bhydro {
namespace {

using nlohmann::json;

std::string show(double v) {
  std::ostringstream s;
  s << std::setprecision(15) << v;
  return s.str();
}

std::uint32_t le32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// The bytes a data: URI decodes to (RFC 2397; base64 per RFC 4648: 3 bytes for every 4
// characters of the alphabet, padding aside), or its raw length without ";base64".
double dataUriBytes(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return 0.0;
  if (uri.rfind(";base64", comma) == std::string::npos) return double(uri.size() - comma - 1);
  std::size_t chars = 0;
  for (std::size_t i = comma + 1; i < uri.size(); ++i)
    if (std::isalnum(static_cast<unsigned char>(uri[i])) || uri[i] == '+' || uri[i] == '/') ++chars;
  return std::floor(double(chars) * 3.0 / 4.0);
}

// The bytes of a data: URI: base64 decoded (RFC 4648, characters outside the alphabet skipped,
// as dataUriBytes counts them), or the raw text after the comma without ";base64".
std::string dataUriData(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return "";
  if (uri.rfind(";base64", comma) == std::string::npos) return uri.substr(comma + 1);
  static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((uri.size() - comma) * 3 / 4);
  unsigned acc = 0;
  int bits = 0;
  for (std::size_t i = comma + 1; i < uri.size(); ++i) {
    const std::size_t v = alphabet.find(uri[i]);
    if (v == std::string::npos) continue;
    acc = ((acc << 6) | unsigned(v)) & 0xffffffu;
    bits += 6;
    if (bits >= 8) bits -= 8, out.push_back(char((acc >> bits) & 0xff));
  }
  return out;
}

class GltfChecker {
 public:
  GltfChecker(const std::string& name, const std::string& directory) : name_(name), directory_(directory) {}

  void check(const std::string& bytes) {
    bytes_ = &bytes;
    std::string text = bytes;
    readContainer(bytes, text);
    json doc;
    try {
      doc = json::parse(text);
    } catch (const json::exception& e) {
      fail("is not valid glTF JSON: " + std::string(e.what()));
    }
    if (!doc.is_object()) fail("is not a glTF document: its JSON is not an object");
    doc_ = &doc;
    checkBuffers();
    checkBufferViews();
    checkAccessors();
    checkMeshes();
    checkNodesAndScenes();
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw Error("mesh file '" + name_ + "' " + why); }
  [[noreturn]] void failAt(const std::string& what, const std::string& why) const {
    throw Error("mesh file '" + name_ + "': glTF " + what + " " + why);
  }

  // The GLB container (spec 4.4): "glTF", version, total length, then chunks of (length, type,
  // data); the first is JSON, an optional second BIN. glTF 1.0's binary (KHR_binary_glTF):
  // "glTF", 1, length, content length, content format 0, the JSON, the body.
  void readContainer(const std::string& bytes, std::string& text) {
    if (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0) return;
    if (bytes.size() < 20) fail("is a binary glTF shorter than its 12-byte header and first chunk header");
    const std::uint32_t version = le32(bytes, 4), length = le32(bytes, 8);
    if (length > bytes.size())
      fail("is a binary glTF whose header states " + std::to_string(length) + " bytes, more than the file's " +
           std::to_string(bytes.size()));
    if (version == 1) {
      const std::uint32_t content = le32(bytes, 12);
      if (double(content) > double(length) - 20.0)
        fail("is a binary glTF 1.0 whose content length " + std::to_string(content) + " exceeds the file");
      text = bytes.substr(20, content);
      bin_bytes_ = double(length) - 20.0 - double(content);
      bin_at_ = 20 + std::size_t(content);
      has_bin_ = true;
      return;
    }
    if (version != 2) fail("is a binary glTF of version " + std::to_string(version) + " (1 and 2 are read)");
    const std::uint32_t json_length = le32(bytes, 12), json_type = le32(bytes, 16);
    if (json_type != 0x4E4F534Au) fail("is a binary glTF whose first chunk is not JSON");
    if (double(json_length) > double(length) - 20.0)
      fail("is a binary glTF whose JSON chunk of " + std::to_string(json_length) + " bytes runs past the file's " +
           std::to_string(length));
    text = bytes.substr(20, json_length);
    const double bin_at = 20.0 + double(json_length);
    if (bin_at + 8.0 <= double(length)) {
      const std::uint32_t bin_length = le32(bytes, std::size_t(bin_at)), bin_type = le32(bytes, std::size_t(bin_at) + 4);
      if (bin_type == 0x004E4942u) {
        if (bin_at + 8.0 + double(bin_length) > double(length))
          fail("is a binary glTF whose BIN chunk of " + std::to_string(bin_length) + " bytes runs past the file");
        bin_bytes_ = bin_length;
        bin_at_ = std::size_t(bin_at) + 8;
        has_bin_ = true;
      }
    }
  }

  // A collection of the document ("buffers", ...): an array (2.0) or an object keyed by id
  // (1.0); each member as (its id for messages and references, the object).
  std::vector<std::pair<std::string, const json*>> members(const char* key) const {
    std::vector<std::pair<std::string, const json*>> out;
    const auto it = doc_->find(key);
    if (it == doc_->end()) return out;
    if (it->is_array()) {
      for (std::size_t i = 0; i < it->size(); ++i) out.emplace_back(std::to_string(i), &(*it)[i]);
    } else if (it->is_object()) {
      for (auto m = it->begin(); m != it->end(); ++m) out.emplace_back(m.key(), &m.value());
    } else {
      fail("has a '" + std::string(key) + "' that is neither an array nor an object");
    }
    for (const auto& m : out)
      if (!m.second->is_object()) failAt(singular(key) + " " + m.first, "is not an object");
    return out;
  }

  static std::string singular(const std::string& key) { return key.substr(0, key.size() - 1); }

  // The id a reference names (an index in 2.0, a string in 1.0), checked to exist in `ids`.
  std::string reference(const json& ref, const std::map<std::string, const json*>& ids, const std::string& what,
                        const char* target) const {
    std::string id;
    if (ref.is_number_unsigned()) id = std::to_string(ref.get<std::uint64_t>());
    else if (ref.is_string()) id = ref.get<std::string>();
    else failAt(what, "is not a reference to a " + std::string(target) + ": " + ref.dump().substr(0, 40));
    if (ids.find(id) == ids.end())
      failAt(what, "refers to " + std::string(target) + " " + id.substr(0, 40) + ", which the file does not have (" +
                       std::to_string(ids.size()) + " of them)");
    return id;
  }

  // A non-negative integer field (default `fallback` when absent; -1: required).
  double count(const json& object, const char* key, double fallback, const std::string& what) const {
    const auto it = object.find(key);
    if (it == object.end()) {
      if (fallback < 0.0) failAt(what, "has no '" + std::string(key) + "'");
      return fallback;
    }
    if (!it->is_number() || !(it->get<double>() >= 0.0) || it->get<double>() != std::floor(it->get<double>()) ||
        it->get<double>() > 9.007199254740992e15)
      failAt(what, "has '" + std::string(key) + "' " + it->dump().substr(0, 40) + ", not a non-negative integer");
    return it->get<double>();
  }

  // The members of a collection by id, built once.
  const std::map<std::string, const json*>& byId(const char* key) {
    const auto it = ids_.find(key);
    if (it != ids_.end()) return it->second;
    const auto list = members(key);
    return ids_[key] = std::map<std::string, const json*>(list.begin(), list.end());
  }

  void checkBuffers() {
    for (const auto& [id, buffer] : members("buffers")) {
      const std::string what = "buffer " + id;
      const double length = count(*buffer, "byteLength", -1.0, what);
      double available = 0.0;
      std::string holder;
      const auto uri = buffer->find("uri");
      if (uri == buffer->end() || id == "binary_glTF") {
        if (!has_bin_) failAt(what, "has no uri and the file has no binary chunk");
        available = bin_bytes_, holder = "the binary chunk";
        buffer_source_[id] = {BufferSource::kBinaryChunk, ""};
      } else {
        if (!uri->is_string()) failAt(what, "has a uri that is not a string");
        const std::string u = uri->get<std::string>();
        if (u.rfind("data:", 0) == 0) {
          available = dataUriBytes(u), holder = "its data URI";
          buffer_source_[id] = {BufferSource::kDataUri, u};
        } else {
          if (directory_.empty())
            failAt(what, "is the side file '" + u.substr(0, 80) + "', which a mesh read from memory cannot have");
          const std::filesystem::path side = std::filesystem::path(directory_) / u;
          std::error_code ec;
          if (!std::filesystem::is_regular_file(side, ec))
            failAt(what, "is the side file '" + side.string() + "', which is not found");
          available = double(std::filesystem::file_size(side, ec)), holder = "the side file '" + side.string() + "'";
          buffer_source_[id] = {BufferSource::kSideFile, side.string()};
        }
      }
      if (length > available)
        failAt(what, "has byteLength " + show(length) + ", more than the " + show(available) + " bytes of " + holder);
      buffer_bytes_[id] = length;
    }
  }

  void checkBufferViews() {
    const auto& buffers = byId("buffers");
    for (const auto& [id, view] : members("bufferViews")) {
      const std::string what = "bufferView " + id;
      if (view->find("buffer") == view->end()) failAt(what, "has no 'buffer'");
      const std::string buffer = reference((*view)["buffer"], buffers, what + " 'buffer'", "buffer");
      const double offset = count(*view, "byteOffset", 0.0, what), length = count(*view, "byteLength", -1.0, what);
      if (offset + length > buffer_bytes_[buffer])
        failAt(what, "spans bytes " + show(offset) + " to " + show(offset + length) + ", past the " +
                         show(buffer_bytes_[buffer]) + " bytes of buffer " + buffer);
      const double stride = count(*view, "byteStride", 0.0, what);
      if (view->find("byteStride") != view->end() && (stride < 4.0 || stride > 252.0))
        failAt(what, "has byteStride " + show(stride) + ", outside 4..252");
      view_bytes_[id] = length;
      view_stride_[id] = stride;
      view_buffer_[id] = buffer;
      view_offset_[id] = offset;
    }
  }

  static double componentBytes(double type) {
    if (type == 5120 || type == 5121) return 1;  // BYTE, UNSIGNED_BYTE
    if (type == 5122 || type == 5123) return 2;  // SHORT, UNSIGNED_SHORT
    if (type == 5125 || type == 5126) return 4;  // UNSIGNED_INT, FLOAT
    return 0;
  }

  static double components(const std::string& type) {
    const std::map<std::string, double> n{{"SCALAR", 1}, {"VEC2", 2},  {"VEC3", 3}, {"VEC4", 4},
                                          {"MAT2", 4},   {"MAT3", 9},  {"MAT4", 16}};
    const auto it = n.find(type);
    return it == n.end() ? 0 : it->second;
  }

  // byteOffset + stride (count - 1) + element size within the view named by object["bufferView"].
  void checkRange(const json& object, double n, double element, double accessor_stride, const std::string& what) {
    const auto& views = byId("bufferViews");
    const std::string view = reference(object["bufferView"], views, what + " 'bufferView'", "bufferView");
    const double offset = count(object, "byteOffset", 0.0, what);
    double stride = view_stride_[view] > 0.0 ? view_stride_[view] : accessor_stride > 0.0 ? accessor_stride : element;
    if (stride < element)
      failAt(what, "has elements of " + show(element) + " bytes but a stride of " + show(stride) + " in bufferView " + view);
    const double end = n > 0.0 ? offset + stride * (n - 1.0) + element : offset;
    if (end > view_bytes_[view])
      failAt(what, "needs " + show(n) + " element(s) of " + show(element) + " bytes (stride " + show(stride) +
                       ") from byteOffset " + show(offset) + ", up to byte " + show(end) + ", past the " +
                       show(view_bytes_[view]) + " bytes of bufferView " + view);
  }

  void checkAccessors() {
    // A mesh of at most kMaxMeshTriangles triangles has at most three times as many vertices
    // and indices; no accessor assimp reads for it needs more.
    const double max_count = 3.0 * double(limits::kMaxMeshTriangles);
    for (const auto& [id, accessor] : members("accessors")) {
      const std::string what = "accessor " + id;
      const double n = count(*accessor, "count", -1.0, what);
      if (n > max_count)
        failAt(what, "has count " + show(n) + ", more than the " + show(max_count) +
                         " a mesh within the triangle limit needs (docs/cli.md, \"Limits\")");
      const double component = componentBytes(count(*accessor, "componentType", -1.0, what));
      if (component == 0.0) failAt(what, "has componentType " + (*accessor)["componentType"].dump() + ", not a glTF one");
      const auto type = accessor->find("type");
      const double k = type != accessor->end() && type->is_string() ? components(type->get<std::string>()) : 0.0;
      if (k == 0.0)
        failAt(what, "has type " + (type == accessor->end() ? std::string("(none)") : type->dump().substr(0, 40)) +
                         ", not SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3 or MAT4");
      accessor_count_[id] = n;
      accessor_component_[id] = (*accessor)["componentType"].get<double>();
      accessor_type_[id] = type->get<std::string>();
      const double element = k * component;
      if (accessor->find("bufferView") != accessor->end())
        checkRange(*accessor, n, element, count(*accessor, "byteStride", 0.0, what), what);
      const auto sparse = accessor->find("sparse");
      if (sparse == accessor->end()) continue;
      if (!sparse->is_object()) failAt(what, "has a 'sparse' that is not an object");
      const double m = count(*sparse, "count", -1.0, what + " sparse");
      if (m > n) failAt(what, "has sparse count " + show(m) + ", more than its count " + show(n));
      for (const char* part : {"indices", "values"}) {
        const auto p = sparse->find(part);
        const std::string where = what + " sparse " + part;
        if (p == sparse->end() || !p->is_object() || p->find("bufferView") == p->end())
          failAt(where, "has no bufferView");
        const double size =
            std::string(part) == "values" ? element : componentBytes(count(*p, "componentType", -1.0, where));
        if (size == 0.0) failAt(where, "has an unknown componentType");
        checkRange(*p, m, size, 0.0, where);
      }
    }
  }

  // An accessor reference of a primitive, with the type and component types it must have
  // (empty / empty list: any).
  std::string primitiveAccessor(const json& ref, const std::string& what, const std::vector<std::string>& types,
                                const std::vector<double>& component_types) {
    const std::string id = reference(ref, byId("accessors"), what, "accessor");
    bool type_ok = types.empty(), component_ok = component_types.empty();
    for (const auto& t : types) type_ok = type_ok || accessor_type_[id] == t;
    for (double c : component_types) component_ok = component_ok || accessor_component_[id] == c;
    if (!type_ok || !component_ok)
      failAt(what, "is accessor " + id + " of type " + accessor_type_[id] + " and componentType " +
                       show(accessor_component_[id]) + ", which glTF does not allow there");
    return id;
  }

  void checkMeshes() {
    for (const auto& [id, mesh] : members("meshes")) {
      const auto primitives = mesh->find("primitives");
      if (primitives == mesh->end() || !primitives->is_array()) failAt("mesh " + id, "has no primitives array");
      for (std::size_t p = 0; p < primitives->size(); ++p) {
        const json& primitive = (*primitives)[p];
        const std::string what = "mesh " + id + " primitive " + std::to_string(p);
        if (!primitive.is_object()) failAt(what, "is not an object");
        const auto attributes = primitive.find("attributes");
        if (attributes == primitive.end() || !attributes->is_object()) failAt(what, "has no attributes object");
        // The cause of the fuzz finding: no POSITION, so no vertex count (gltf_check.h).
        if (attributes->find("POSITION") == attributes->end())
          failAt(what, "has no POSITION attribute (its attributes: " + attributes->dump().substr(0, 80) + ")");
        const std::string position =
            primitiveAccessor((*attributes)["POSITION"], what + " attribute POSITION", {"VEC3"}, {5126});
        const double vertices = accessor_count_[position];
        checkAttributes(*attributes, what, vertices);
        // Morph targets are attribute sets of the same vertices.
        const auto targets = primitive.find("targets");
        if (targets != primitive.end()) {
          if (!targets->is_array()) failAt(what, "has targets that are not an array");
          for (std::size_t t = 0; t < targets->size(); ++t) {
            if (!(*targets)[t].is_object()) failAt(what + " target " + std::to_string(t), "is not an object");
            checkAttributes((*targets)[t], what + " target " + std::to_string(t), vertices);
          }
        }
        double corners = vertices;
        if (primitive.find("indices") != primitive.end()) {
          const std::string indices =
              primitiveAccessor(primitive["indices"], what + " indices", {"SCALAR"}, {5121, 5123, 5125});
          corners = accessor_count_[indices];
        }
        // Spec 3.7.2.1, "mode": 0 POINTS, 1 LINES, 2 LINE_LOOP, 3 LINE_STRIP, 4 TRIANGLES,
        // 5 TRIANGLE_STRIP, 6 TRIANGLE_FAN. assimp builds strips, loops and fans as
        // "count - 1" or "count - 2" faces in unsigned arithmetic and writes faces[0] first.
        const double mode = count(primitive, "mode", 4.0, what);
        if (mode > 6.0) failAt(what, "has mode " + show(mode) + ", not 0..6");
        const double least = (mode == 2.0 || mode == 3.0) ? 2.0 : (mode == 5.0 || mode == 6.0) ? 3.0 : 0.0;
        if (corners < least)
          failAt(what, "has mode " + show(mode) + " with " + show(corners) + " " +
                           (primitive.find("indices") != primitive.end() ? "indices" : "vertices") + ", fewer than its " +
                           show(least));
        // The second fuzz finding (fifth session): an indexed LINE_LOOP whose indices pass the
        // vertex count (here read from the vertex bytes: the index view's byteOffset misspelt)
        // makes assimp 5.2.5's loop builder skip faces it has already counted, and a later step
        // reads a face that was never written (a null read inside Importer::ReadFile). The index
        // values are not checked here (that would decode every buffer); a hull needs triangles
        // (modes 4-6) and loops carry none, so an indexed loop is refused by name.
        if (mode == 2.0 && primitive.find("indices") != primitive.end())
          failAt(what, "is an indexed LINE_LOOP (mode 2), which assimp 5.2 cannot read safely; a hull needs "
                       "triangles (mode 4, 5 or 6)");
        // Every index below POSITION's count (spec 3.7.2.1: indices "MUST NOT" reference a vertex
        // beyond the attribute accessors' count): assimp 5.2 indexes its vertex arrays with them
        // unchecked in every mode (the LINE_LOOP above was one case of it).
        if (primitive.find("indices") != primitive.end())
          checkIndexValues(reference(primitive["indices"], byId("accessors"), what + " indices", "accessor"), vertices,
                           what);
      }
    }
  }

  // The bytes of a buffer (checked by checkBuffers to hold its byteLength), decoded once.
  const std::string& bufferData(const std::string& id) {
    const auto cached = buffer_data_.find(id);
    if (cached != buffer_data_.end()) return cached->second;
    const auto& [kind, where] = buffer_source_[id];
    std::string data;
    if (kind == BufferSource::kBinaryChunk) {
      data = bytes_->substr(bin_at_, std::size_t(bin_bytes_));
    } else if (kind == BufferSource::kDataUri) {
      data = dataUriData(where);
    } else {
      std::ifstream in(where, std::ios::binary);
      data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return buffer_data_[id] = std::move(data);
  }

  // Reads `n` unsigned little-endian indices of `component` type (5121, 5123, 5125) from the
  // bufferView named by `object`, at its byteOffset with the view's stride, and refuses the
  // first one that is not below `vertices`. The ranges were checked by checkRange.
  void checkIndicesIn(const json& object, double n, double component, double vertices, const std::string& what,
                      const std::string& accessor) {
    const std::string view = reference(object["bufferView"], byId("bufferViews"), what + " 'bufferView'", "bufferView");
    const std::string& data = bufferData(view_buffer_[view]);
    const double size = componentBytes(component);
    const double stride = view_stride_[view] > 0.0 ? view_stride_[view] : size;
    const double start = view_offset_[view] + count(object, "byteOffset", 0.0, what);
    for (double i = 0; i < n; ++i) {
      const double at = start + i * stride;
      if (at + size > double(data.size()))
        failAt(what, "needs index bytes up to " + show(at + size) + ", past the " + show(double(data.size())) +
                         " bytes its buffer holds");
      std::uint32_t value = 0;
      for (int b = int(size) - 1; b >= 0; --b) value = (value << 8) | static_cast<unsigned char>(data[std::size_t(at) + b]);
      if (double(value) >= vertices)
        failAt(what, "has index " + std::to_string(value) + " at element " + show(i) + " of accessor " + accessor +
                         ", not below the " + show(vertices) + " vertices of its POSITION accessor");
    }
  }

  void checkIndexValues(const std::string& accessor_id, double vertices, const std::string& what) {
    const json& accessor = *byId("accessors").at(accessor_id);
    const std::string where = what + " indices";
    const double n = accessor_count_[accessor_id], component = accessor_component_[accessor_id];
    if (accessor.find("bufferView") != accessor.end())
      checkIndicesIn(accessor, n, component, vertices, where, accessor_id);
    else if (n > 0.0 && vertices < 1.0)  // no bufferView: every index is 0 (spec 3.6.2.3)
      failAt(where, "has index 0 at element 0 of accessor " + accessor_id + ", not below the 0 vertices of its POSITION accessor");
    // Sparse substitutes: their values are indices too (same componentType as the accessor).
    const auto sparse = accessor.find("sparse");
    if (sparse != accessor.end())
      checkIndicesIn((*sparse)["values"], count(*sparse, "count", -1.0, where + " sparse"), component, vertices,
                     where + " sparse values", accessor_id);
  }

  // Every attribute an accessor as long as POSITION (spec 3.7.2.1: "All attribute accessors
  // for a given primitive MUST have the same count"; assimp reads each for POSITION's count).
  void checkAttributes(const json& attributes, const std::string& what, double vertices) {
    for (auto a = attributes.begin(); a != attributes.end(); ++a) {
      const std::string where = what + " attribute " + a.key().substr(0, 40);
      std::vector<std::string> types;
      std::vector<double> component_types;
      if (a.key() == "POSITION" || a.key() == "NORMAL") types = {"VEC3"}, component_types = {5126};
      if (a.key() == "TANGENT") types = {"VEC4"}, component_types = {5126};
      const std::string id = primitiveAccessor(a.value(), where, types, component_types);
      if (accessor_count_[id] != vertices)
        failAt(where, "is accessor " + id + " of " + show(accessor_count_[id]) + " elements, but POSITION has " +
                          show(vertices));
    }
  }

  void checkNodesAndScenes() {
    const auto node_list = members("nodes");
    const auto& nodes = byId("nodes");
    const auto& meshes = byId("meshes");
    std::map<std::string, std::vector<std::string>> children;
    std::map<std::string, std::string> parent;
    for (const auto& [id, node] : node_list) {
      const std::string what = "node " + id;
      if (node->find("mesh") != node->end()) reference((*node)["mesh"], meshes, what + " 'mesh'", "mesh");
      const auto meshes_1 = node->find("meshes");  // glTF 1.0: a list of mesh ids
      if (meshes_1 != node->end()) {
        if (!meshes_1->is_array()) failAt(what, "has 'meshes' that is not an array");
        for (const auto& m : *meshes_1) reference(m, meshes, what + " 'meshes'", "mesh");
      }
      const auto kids = node->find("children");
      if (kids == node->end()) continue;
      if (!kids->is_array()) failAt(what, "has children that are not an array");
      for (const auto& k : *kids) {
        const std::string child = reference(k, nodes, what + " child", "node");
        if (parent.count(child))
          failAt("node " + child, "is a child of node " + parent[child] + " and of node " + id + " (glTF: one parent)");
        parent[child] = id;
        children[id].push_back(child);
      }
    }
    // With one parent each, a cycle is a chain of parents that comes back to a node of the same
    // walk (0: not seen, 1: on this walk, 2: leads to a root).
    std::map<std::string, int> state;
    for (const auto& entry : node_list) {
      std::vector<std::string> walk;
      std::string at = entry.first;
      while (state[at] == 0) {
        state[at] = 1;
        walk.push_back(at);
        if (!parent.count(at)) break;
        at = parent[at];
      }
      if (state[at] == 1 && parent.count(at))
        failAt("node " + at, "is its own ancestor (a cycle of children)");
      for (const auto& w : walk) state[w] = 2;
    }
    const auto scene_list = members("scenes");
    for (const auto& [id, scene] : scene_list) {
      const auto roots = scene->find("nodes");
      if (roots == scene->end()) continue;
      if (!roots->is_array()) failAt("scene " + id, "has nodes that are not an array");
      for (const auto& r : *roots) reference(r, nodes, "scene " + id + " node", "node");
    }
    const auto scene = doc_->find("scene");
    if (scene != doc_->end()) reference(*scene, byId("scenes"), "'scene'", "scene");
  }

  struct BufferSource {
    enum Kind { kBinaryChunk, kDataUri, kSideFile } kind = kBinaryChunk;
    std::string where;  // the data: URI or the side file's path
  };

  const std::string& name_;
  const std::string& directory_;
  const std::string* bytes_ = nullptr;
  const json* doc_ = nullptr;
  bool has_bin_ = false;
  double bin_bytes_ = 0.0;
  std::size_t bin_at_ = 0;  // where the binary chunk's data start in bytes_
  std::map<std::string, BufferSource> buffer_source_;
  std::map<std::string, std::string> buffer_data_, view_buffer_;
  std::map<std::string, double> view_offset_;
  std::map<std::string, double> buffer_bytes_, view_bytes_, view_stride_, accessor_count_, accessor_component_;
  std::map<std::string, std::string> accessor_type_;
  std::map<std::string, std::map<std::string, const json*>> ids_;
};

}  // namespace

bool looksLikeGltf(const std::string& bytes) {
  if (bytes.compare(0, 4, "glTF") == 0) return true;
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  return first != std::string::npos && bytes[first] == '{' && bytes.find("\"asset\"") != std::string::npos;
}

void checkGltfStructure(const std::string& bytes, const std::string& name, const std::string& directory) {
  GltfChecker(name, directory).check(bytes);
}

}  // namespace bhydro
