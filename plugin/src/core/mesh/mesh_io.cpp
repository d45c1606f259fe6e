#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "bhydro/error.h"
#include "bhydro/mesh.h"

namespace bhydro {
namespace {

// A PLY header states its element counts (Turk 1994, "The PLY polygon file format"); assimp
// allocates them before reading, so a header claiming 2^31 vertices in a small file would
// exhaust memory. Each element needs at least one byte per property in binary and two
// ("0 ") in ASCII: counts whose minimum size exceeds the file are refused here.
void checkPlyHeaderAgainstFileSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return;
  bool ascii = false;
  struct Element {
    std::string name;
    double count = 0.0;
    int properties = 0;
  };
  std::vector<Element> elements;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header") break;
    if (word == "format") {
      std::string f;
      words >> f;
      ascii = f == "ascii";
    } else if (word == "element") {
      Element e;
      words >> e.name >> e.count;
      if (!words || !(e.count >= 0.0))
        throw Error("mesh file '" + path + "': PLY header line '" + line + "' has no valid element count");
      elements.push_back(e);
    } else if (word == "property" && !elements.empty()) {
      ++elements.back().properties;
    }
  }
  if (!in) throw Error("mesh file '" + path + "': PLY header has no end_header line");
  const double header_end = double(in.tellg());
  std::error_code ec;
  const double body = double(std::filesystem::file_size(path, ec)) - header_end;
  double needed = 0.0;
  for (const auto& e : elements) {
    const double least = e.count * std::max(1, e.properties) * (ascii ? 2.0 : 1.0);
    needed += least;
    if (needed > body) {
      std::ostringstream s;
      s << "mesh file '" << path << "': its PLY header claims " << std::setprecision(12) << e.count << " "
        << e.name << " element(s), which need at least " << least << " bytes, but the file holds only " << body
        << " bytes after the header";
      throw Error(s.str());
    }
  }
}

// assimp 5.2.4's PLY importer lets faces with no vertex index through (a malformed ASCII body,
// its vertex lines longer than the header says) and sets the mesh's primitive types from the
// header rather than from the faces; ValidateDataStructure accepts both, and Triangulate then
// stops the process on an assertion ("numOut != pMesh->mNumFaces", found by fuzz/fuzz_mesh_ply).
// So the faces are checked here, and each mesh's primitive types recomputed from them, before
// any other post-processing step runs.
void checkFacesAndPrimitiveTypes(const std::string& path, const aiScene* scene) {
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    aiMesh* am = scene->mMeshes[m];
    unsigned types = 0;
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const unsigned n = am->mFaces[f].mNumIndices;
      if (n == 0) {
        std::ostringstream s;
        s << "mesh file '" << path << "': face " << f << " of mesh " << m << " has no vertex indices";
        throw Error(s.str());
      }
      types |= n == 1 ? aiPrimitiveType_POINT : n == 2 ? aiPrimitiveType_LINE : n == 3 ? aiPrimitiveType_TRIANGLE
                                                                                      : aiPrimitiveType_POLYGON;
    }
    am->mPrimitiveTypes = types;
  }
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, MeshReport* report, const MeshValidationOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("mesh file '" + path + "' not found");
  if (std::filesystem::is_directory(path, ec)) throw Error("mesh file '" + path + "' is a directory");
  checkPlyHeaderAgainstFileSize(path);
  Assimp::Importer importer;
  // Node transforms are baked in; no welding here (validateMesh welds with our tolerance).
  // aiProcess_ValidateDataStructure runs first and rejects what the importer let through (a
  // face index past the vertex array of a malformed PLY, found by fuzz/fuzz_mesh_ply), which
  // the later steps would otherwise read out of bounds.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (scene) {
    checkFacesAndPrimitiveTypes(path, scene);
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_PreTransformVertices);
  }
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "no triangle mesh in the file";
    throw Error("mesh file '" + path + "' could not be read as a mesh: " + why);
  }
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  if (faces > options.max_triangles) {
    std::ostringstream s;
    s << "mesh file '" << path << "' has " << faces << " faces, more than the limit of " << options.max_triangles
      << " triangles (docs/cli.md, \"Limits\")";
    throw Error(s.str());
  }
  TriangleMesh mesh;
  mesh.name = path;
  bool any_color = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    if (am->HasVertexColors(0) || (scene->mMaterials && am->mMaterialIndex < scene->mNumMaterials)) any_color = true;
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const int base = static_cast<int>(mesh.vertices.size());
    aiColor4D diffuse(0.7f, 0.7f, 0.7f, 1.0f);
    if (scene->mMaterials && am->mMaterialIndex < scene->mNumMaterials)
      scene->mMaterials[am->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
      if (any_color) {
        if (am->HasVertexColors(0)) {
          const aiColor4D& c = am->mColors[0][v];
          mesh.vertex_colors.push_back({c.r, c.g, c.b});
        } else {
          mesh.vertex_colors.push_back({diffuse.r, diffuse.g, diffuse.b});
        }
      }
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw Error("mesh file '" + path + "' has no triangles");
  MeshReport r = validateMesh(mesh, options);
  if (report) *report = r;
  return mesh;
}

void saveObj(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write mesh file '" + path + "'");
  out << "# bullet-hydro mesh: " << mesh.name << "\n";
  out << "# " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
      << " triangles; z up, calm water at z = 0\n";
  out << std::setprecision(12);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  if (!out) throw Error("failed writing mesh file '" + path + "'");
}

}  // namespace bhydro
