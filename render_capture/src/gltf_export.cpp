#include "bhydro_render_capture/gltf_export.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bhydro/error.h"

namespace bhydro::render {
namespace {

using json = nlohmann::json;

// glTF 2.0 (Khronos, 2017): a GLB is a 12-byte header, a JSON chunk and a BIN chunk, every
// chunk 4-byte aligned. Component type 5126 is FLOAT; buffer view target 34962 ARRAY_BUFFER.
constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126;

class GlbBuilder {
 public:
  // Appends floats as one buffer view and accessor of `type` ("SCALAR", "VEC3", "VEC4");
  // returns the accessor index. With min/max: the per-component bounds (glTF requires them for
  // POSITION and animation inputs).
  int addAccessor(const std::vector<float>& data, const char* type, int components, bool bounds) {
    const std::size_t offset = bin_.size();
    bin_.resize(offset + data.size() * sizeof(float));
    std::memcpy(bin_.data() + offset, data.data(), data.size() * sizeof(float));
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(float)}};
    gltf_["bufferViews"].push_back(view);
    json accessor = {{"bufferView", int(gltf_["bufferViews"].size()) - 1},
                     {"componentType", kFloat},
                     {"count", data.size() / components},
                     {"type", type}};
    if (bounds) {
      std::vector<float> lo(components, 1e30f), hi(components, -1e30f);
      for (std::size_t i = 0; i < data.size(); ++i) {
        lo[i % components] = std::min(lo[i % components], data[i]);
        hi[i % components] = std::max(hi[i % components], data[i]);
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    gltf_["accessors"].push_back(accessor);
    return int(gltf_["accessors"].size()) - 1;
  }

  // A flat-shaded mesh (three vertices of its own per triangle) with one material; returns the
  // mesh index.
  int addMesh(const std::string& name, const TriangleMesh& mesh, const std::array<float, 3>& display_color) {
    std::vector<float> positions, normals;
    positions.reserve(mesh.triangles.size() * 9);
    normals.reserve(mesh.triangles.size() * 9);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Vec3 n = mesh.areaNormal(t).normalized();
      for (int c = 0; c < 3; ++c) {
        const Vec3& p = mesh.vertices[mesh.triangles[t][c]];
        for (int k = 0; k < 3; ++k) {
          positions.push_back(float(p[k]));
          normals.push_back(std::isfinite(n[k]) ? float(n[k]) : 0.0f);
        }
      }
    }
    const int position = addAccessor(positions, "VEC3", 3, true);
    const int normal = addAccessor(normals, "VEC3", 3, false);
    // Scene colours are display values; glTF's base colour is linear (gamma 2, as the renderer).
    json material = {{"name", name},
                     {"pbrMetallicRoughness",
                      {{"baseColorFactor",
                        {display_color[0] * display_color[0], display_color[1] * display_color[1],
                         display_color[2] * display_color[2], 1.0}},
                       {"metallicFactor", 0.0},
                       {"roughnessFactor", 0.8}}}};
    gltf_["materials"].push_back(material);
    json primitive = {{"attributes", {{"POSITION", position}, {"NORMAL", normal}}},
                      {"material", int(gltf_["materials"].size()) - 1},
                      {"mode", 4}};
    gltf_["meshes"].push_back({{"name", name}, {"primitives", json::array({primitive})}});
    return int(gltf_["meshes"].size()) - 1;
  }

  int addNode(json node) {
    gltf_["nodes"].push_back(std::move(node));
    return int(gltf_["nodes"].size()) - 1;
  }
  json& doc() { return gltf_; }

  std::vector<std::uint8_t> finish() {
    while (bin_.size() % 4) bin_.push_back(0);
    gltf_["buffers"] = json::array({{{"byteLength", bin_.size()}}});
    std::string text = gltf_.dump();
    while (text.size() % 4) text.push_back(' ');
    std::vector<std::uint8_t> out;
    auto u32 = [&](std::uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
    };
    u32(kGlbMagic);
    u32(2);
    u32(std::uint32_t(12 + 8 + text.size() + 8 + bin_.size()));
    u32(std::uint32_t(text.size()));
    u32(kChunkJson);
    out.insert(out.end(), text.begin(), text.end());
    u32(std::uint32_t(bin_.size()));
    u32(kChunkBin);
    out.insert(out.end(), bin_.begin(), bin_.end());
    return out;
  }

 private:
  json gltf_ = {{"asset", {{"version", "2.0"}, {"generator", "bhydro export"}}}};
  std::vector<std::uint8_t> bin_;
};

json translation(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
json rotation(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }  // glTF: x, y, z, w

}  // namespace

GlbExportReport writeRunGlb(const std::string& path, const SceneLook& look, const RunRecording& run,
                            const std::vector<BodyState>& initial) {
  GlbBuilder glb;
  GlbExportReport report;
  // The key frames: the initial state when the recording starts after it, then every row.
  std::vector<double> times;
  std::vector<const std::vector<BodyState>*> rows;
  if (initial.size() == look.bodies.size() && run.time.front() > 0.0) {
    times.push_back(0.0);
    rows.push_back(&initial);
  }
  for (std::size_t r = 0; r < run.time.size(); ++r) {
    times.push_back(run.time[r]);
    rows.push_back(&run.states[r]);
  }
  // The root turns z up (the project's axes) into y up (glTF's): -90 degrees about x.
  json root = {{"name", look.title.empty() ? "bhydro" : look.title},
               {"rotation", {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}},
               {"children", json::array()}};
  const int root_index = glb.addNode(root);
  std::vector<int> body_nodes;
  for (std::size_t b = 0; b < look.bodies.size(); ++b) {
    const BodyLook& body = look.bodies[b];
    const int mesh = glb.addMesh(body.name, *body.hull, body.color);
    const BodyState& s = rows.front()->at(b);
    body_nodes.push_back(glb.addNode({{"name", body.name},
                                      {"mesh", mesh},
                                      {"translation", translation(s.pose.position)},
                                      {"rotation", rotation(s.pose.orientation)}}));
  }
  for (const StaticLook& s : look.statics) {
    const int mesh = glb.addMesh(s.name, *s.mesh, s.color);
    body_nodes.push_back(
        glb.addNode({{"name", s.name}, {"mesh", mesh}, {"translation", translation(s.pose.position)},
                     {"rotation", rotation(s.pose.orientation)}}));
  }
  for (int n : body_nodes) glb.doc()["nodes"][root_index]["children"].push_back(n);
  glb.doc()["scenes"] = json::array({{{"name", "bhydro run"}, {"nodes", json::array({root_index})}}});
  glb.doc()["scene"] = 0;

  if (!look.bodies.empty()) {
    std::vector<float> t(times.begin(), times.end());
    const int input = glb.addAccessor(t, "SCALAR", 1, true);
    json animation = {{"name", "run"}, {"samplers", json::array()}, {"channels", json::array()}};
    for (std::size_t b = 0; b < look.bodies.size(); ++b) {
      std::vector<float> p, q;
      for (const auto* row : rows) {
        const BodyState& s = row->at(b);
        for (int k = 0; k < 3; ++k) p.push_back(float(s.pose.position[k]));
        // Consecutive quaternions on one hemisphere, so that the linear (slerp) interpolation
        // of a viewer takes the short way.
        Quat o = s.pose.orientation;
        if (q.size() >= 4 && q[q.size() - 1] * o.w() + q[q.size() - 4] * o.x() + q[q.size() - 3] * o.y() +
                                     q[q.size() - 2] * o.z() < 0.0)
          o.coeffs() = -o.coeffs();
        for (double c : {o.x(), o.y(), o.z(), o.w()}) q.push_back(float(c));
      }
      const int translations = glb.addAccessor(p, "VEC3", 3, false);
      const int rotations = glb.addAccessor(q, "VEC4", 4, false);
      auto& samplers = animation["samplers"];
      samplers.push_back({{"input", input}, {"output", translations}, {"interpolation", "LINEAR"}});
      animation["channels"].push_back(
          {{"sampler", int(samplers.size()) - 1}, {"target", {{"node", body_nodes[b]}, {"path", "translation"}}}});
      samplers.push_back({{"input", input}, {"output", rotations}, {"interpolation", "LINEAR"}});
      animation["channels"].push_back(
          {{"sampler", int(samplers.size()) - 1}, {"target", {{"node", body_nodes[b]}, {"path", "rotation"}}}});
    }
    glb.doc()["animations"] = json::array({animation});
  }
  report.nodes = int(glb.doc()["nodes"].size());
  report.meshes = int(glb.doc()["meshes"].size());
  report.keyframes = int(times.size());
  report.duration_s = times.back() - times.front();
  const std::vector<std::uint8_t> bytes = glb.finish();
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("export '" + path + "': cannot be written");
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out) throw Error("export '" + path + "': writing failed");
  report.bytes = bytes.size();
  return report;
}

}  // namespace bhydro::render
