// The renderer draws frame descriptions and never the physics (issue 14): no file in render/
// includes a Bullet header or the Bullet adapter's headers, or names the Simulation or a Bullet
// type, and the render library links the physics core only. Comments may mention them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The source without its // comments (a comment explaining the design may name the Simulation).
std::string withoutLineComments(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    const auto c = line.find("//");
    out += (c == std::string::npos ? line : line.substr(0, c)) + "\n";
  }
  return out;
}

// What a renderer source must not contain: "line N: ..." per finding.
std::vector<std::string> findings(const std::string& text) {
  static const std::vector<std::pair<std::regex, std::string>> rules = {
      {std::regex(R"(#\s*include\s*[<"]\s*(bt\w*\.h|Bullet\w*|LinearMath/|BulletDynamics/|BulletCollision/))"),
       "includes a Bullet header"},
      {std::regex(R"(#\s*include\s*[<"]bhydro/(scene|hydro_world|froude_krylov_model|joints|damage_contacts|csv_recorder)\.h)"),
       "includes a header of the Bullet adapter"},
      {std::regex(R"(\bSimulation\b)"), "names the Simulation"},
      {std::regex(R"(\bbt[A-Z]\w*)"), "names a Bullet type"},
      {std::regex(R"(\bFloatingBody\b|\bHydroWorld\b)"), "names a Bullet adapter type"},
  };
  std::vector<std::string> found;
  std::istringstream in(withoutLineComments(text));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    for (const auto& [re, what] : rules)
      if (std::regex_search(line, re)) found.push_back("line " + std::to_string(n) + " " + what + ": " + line);
  return found;
}

TEST(RenderSources, TheCheckFindsWhatItLooksFor) {
  // The rules themselves: each of these lines must be caught, the comment and the clean code not.
  EXPECT_FALSE(findings("#include <btBulletDynamicsCommon.h>\n").empty());
  EXPECT_FALSE(findings("#include \"BulletCollision/btShape.h\"\n").empty());
  EXPECT_EQ(findings("#include \"bhydro/scene.h\"\n").size(), 1u);
  EXPECT_EQ(findings("void draw(const Simulation& sim);\n").size(), 1u);
  EXPECT_EQ(findings("btRigidBody* body = nullptr;\n").size(), 1u);
  EXPECT_EQ(findings("const FloatingBody& b = x;\n").size(), 1u);
  EXPECT_TRUE(findings("// frames, never the Simulation\nFrame frame;\n#include \"bhydro/waves.h\"\n").empty());
}

TEST(RenderSources, NoBulletAndNoSimulationInRender) {
  const fs::path root = fs::path(BHYDRO_SOURCE_DIR) / "render";
  ASSERT_TRUE(fs::is_directory(root)) << root;
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp" && ext != ".hpp" && ext != ".inl")) continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    ++files;
    for (const auto& f : findings(text.str())) ADD_FAILURE() << entry.path().string() << " " << f;
  }
  EXPECT_GE(files, 10);  // the renderer's sources were found at all
}

TEST(RenderSources, RenderLibraryLinksThePhysicsCoreOnly) {
  std::ifstream in(fs::path(BHYDRO_SOURCE_DIR) / "render" / "CMakeLists.txt");
  std::stringstream text;
  text << in.rdbuf();
  const std::string cmake = text.str();
  const std::regex link(R"(target_link_libraries\s*\(\s*bhydro_render\s([^)]*)\))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(cmake, m, link)) << "render/CMakeLists.txt links bhydro_render nowhere";
  // bhydro (the Bullet adapter) must not be there; bhydro_core is.
  EXPECT_FALSE(std::regex_search(m[1].str(), std::regex(R"((^|\s)(bhydro|BulletHydroDeps::Bullet)(\s|$))")))
      << m[1].str();
  EXPECT_NE(m[1].str().find("bhydro_core"), std::string::npos) << m[1].str();
}

}  // namespace
