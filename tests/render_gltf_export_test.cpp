// bhydro export (render_capture/src/gltf_export.cpp): the animated glTF 2.0 binary of a run
// loads back with assimp with one node per body and static body under the root, their meshes,
// and one animation with a translation and a rotation per body over the run's duration; the
// key frames are the recorded poses.
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>
#include <functional>

#include "bhydro/scene.h"
#include "bhydro_render_capture/frame_capture.h"
#include "bhydro_render_capture/gltf_export.h"
#include "test_support.h"

namespace bhydro::render {
namespace {

const char* kScene = R"({
  "waves": {"type": "regular", "amplitude": 0.3, "period": 3.0},
  "dt": 0.02,
  "duration": 2.0,
  "output_interval": 0.1,
  "bodies": [
    {"name": "box", "mesh": {"generator": "box", "length": 2, "beam": 1, "draft": 0.3, "freeboard": 0.3}, "mass": 600},
    {"name": "ball", "mesh": {"generator": "sphere", "radius": 0.5}, "mass": 250, "position": [3, 1, 0],
     "color": [0.1, 0.8, 0.2]}],
  "static": [{"shape": "box", "size": [1, 1, 4], "position": [-3, 0, 0]}]
})";

int countNodes(const aiNode* n) {
  int c = 1;
  for (unsigned i = 0; i < n->mNumChildren; ++i) c += countNodes(n->mChildren[i]);
  return c;
}
const aiNode* findNode(const aiNode* n, const std::string& name) {
  if (name == n->mName.C_Str()) return n;
  for (unsigned i = 0; i < n->mNumChildren; ++i)
    if (const aiNode* f = findNode(n->mChildren[i], name)) return f;
  return nullptr;
}

TEST(RenderGltfExport, ExportedRunLoadsBackWithAssimp) {
  const std::string dir = test::scratchDir("render_gltf_export");
  const std::string scene = test::writeFile(dir + "/scene.json", kScene);
  ASSERT_EQ(test::runCli("run " + scene + " --out " + dir + "/run.csv").exit_code, 0);
  const auto r = test::runCli("export " + dir + "/run.csv --scene " + scene + " --out " + dir + "/run.glb");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(test::contains(r.output, "4 nodes")) << r.output;

  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(dir + "/run.glb", 0);
  ASSERT_NE(s, nullptr) << importer.GetErrorString();
  // The root, the two bodies and the static body; a mesh each.
  EXPECT_EQ(countNodes(s->mRootNode), 4);
  EXPECT_EQ(s->mNumMeshes, 3u);
  ASSERT_EQ(s->mNumAnimations, 1u);
  const aiAnimation* anim = s->mAnimations[0];
  ASSERT_EQ(anim->mNumChannels, 2u);  // one per floating body
  // 20 rows every 0.1 s (0.1 .. 2.0 s) and the initial state at t = 0: 21 key frames over 2 s.
  const double ticks = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 1.0;
  EXPECT_NEAR(anim->mDuration / ticks, 2.0, 1e-3);
  const Simulation sim(loadScene(scene));
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    EXPECT_EQ(ch->mNumPositionKeys, 21u);
    EXPECT_EQ(ch->mNumRotationKeys, 21u);
    EXPECT_NE(findNode(s->mRootNode, ch->mNodeName.C_Str()), nullptr);
    // The first key is the body's initial CG position (float precision).
    const int b = std::string(ch->mNodeName.C_Str()) == "box" ? 0 : 1;
    const Vec3 p0 = sim.hydro().bodies()[b]->state().pose.position;
    const aiVector3D k0 = ch->mPositionKeys[0].mValue;
    EXPECT_NEAR(k0.x, p0.x(), 1e-5);
    EXPECT_NEAR(k0.y, p0.y(), 1e-5);
    EXPECT_NEAR(k0.z, p0.z(), 1e-5);
    // The last key time is the run's end.
    EXPECT_NEAR(ch->mPositionKeys[20].mTime / ticks, 2.0, 1e-3);
  }
  // The ball's mesh has as many triangles as its hull.
  const aiNode* ball = findNode(s->mRootNode, "ball");
  ASSERT_NE(ball, nullptr);
  ASSERT_EQ(ball->mNumMeshes, 1u);
  EXPECT_EQ(s->mMeshes[ball->mMeshes[0]]->mNumFaces, sim.hydro().bodies()[1]->hull().triangles.size());
}

TEST(RenderGltfExport, BadArgumentsAreErrors) {
  const std::string dir = test::scratchDir("render_gltf_export_bad");
  const std::string scene = test::writeFile(dir + "/scene.json", kScene);
  const auto missing = test::runCli("export " + dir + "/none.csv --scene " + scene + " --out " + dir + "/x.glb");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_TRUE(test::contains(missing.output, "none.csv")) << missing.output;
  ASSERT_EQ(test::runCli("run " + scene + " --out " + dir + "/run.csv").exit_code, 0);
  const auto ext = test::runCli("export " + dir + "/run.csv --scene " + scene + " --out " + dir + "/x.obj");
  EXPECT_NE(ext.exit_code, 0);
  EXPECT_TRUE(test::contains(ext.output, ".glb")) << ext.output;
}

}  // namespace
}  // namespace bhydro::render
