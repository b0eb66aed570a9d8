#include "core/gltf/fbx_rig.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/frame/evaluate_frame.h"
#include "core/gltf/gltf_evaluation.h"
#include "core/image/encode_png.h"
#include "core/io/fbx_scene.h"
#include "tests/support/gltf_scenes.h"
#include "tests/support/test_data.h"
#include "tests/support/textured_fbx.h"

namespace marionette::gltf {
namespace {

// The "v x y z" lines of an OBJ file.
std::vector<Vec3> ObjVertices(const std::string& path) {
  std::ifstream in(path);
  std::vector<Vec3> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream fields(line.substr(2));
    Vec3 v;
    fields >> v.x() >> v.y() >> v.z();
    out.push_back(v);
  }
  return out;
}

// The largest distance from a point of `a` to its nearest point of `b`.
double OneWay(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0;
  for (const Vec3& p : a) {
    double nearest = 1e300;
    for (const Vec3& q : b) nearest = std::min(nearest, (p - q).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

struct ObjFrame {
  std::string fbx, obj;
  double frame;            // the tool's frame, at 24 fps
  double start_frame = 0;  // the animation stack's first frame (assimp starts it at 0 s)
};

std::ostream& operator<<(std::ostream& out, const ObjFrame& f) { return out << f.obj; }

class FbxObjFrames : public ::testing::TestWithParam<ObjFrame> {};

// Every skin's rig of the file (one per instance of a skinned mesh) posed at the frame, in the
// file's own units and axes.
std::vector<Vec3> PosedSkins(const std::string& path, const ObjFrame& f) {
  std::vector<std::string> warnings;
  io::FbxConversion conversion;
  const Result<io::GltfScene> scene = io::ReadFbxScene(path, &warnings, &conversion);
  EXPECT_TRUE(scene.ok());
  if (!scene.ok()) return {};
  const double t = (f.frame - f.start_frame) / 24.0;
  std::vector<Vec3> out;
  for (int skin = 0; skin < static_cast<int>(scene->skins.size()); ++skin) {
    const Result<io::RigFile> rig = ReadFbxRig(path, {"", std::to_string(skin)});
    EXPECT_TRUE(rig.ok()) << rig.error().message;
    if (!rig.ok()) return {};
    const MatX3d positions =
        frame::EvaluateFrame(rig->rig, rig->clip, t, {.skin = true}).positions.at(0);
    for (Eigen::Index v = 0; v < positions.rows(); ++v) {
      out.push_back(conversion.axes.transpose() * positions.row(v).transpose() / conversion.scale);
    }
  }
  return out;
}

// The FBX's skinned meshes at the frame against the exporting tool's OBJ of them (vertices
// split per face: nearest points both ways), in the file's units. ufbx's own tests accept 1e-3.
TEST_P(FbxObjFrames, TheSkinnedMeshIsTheToolsOwn) {
  const std::string fbx = "fbx/ufbx/" + GetParam().fbx, obj = "fbx/ufbx/" + GetParam().obj;
  MARIONETTE_REQUIRE_SHARED_DATA(fbx);
  const std::vector<Vec3> ours = PosedSkins(testing::SharedDataPath(fbx), GetParam());
  const std::vector<Vec3> theirs = ObjVertices(testing::SharedDataPath(obj));
  ASSERT_FALSE(ours.empty());
  ASSERT_FALSE(theirs.empty());
  double extent = 0;
  for (const Vec3& p : theirs) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  const double worst = std::max(OneWay(ours, theirs), OneWay(theirs, ours));
  std::printf("%s at frame %g: worst %.3g file units (%.3g x extent %.3g)\n", obj.c_str(),
              GetParam().frame, worst, worst / extent, extent);
  EXPECT_LE(worst, 1e-5 * extent);
}

INSTANTIATE_TEST_SUITE_P(Ufbx, FbxObjFrames,
                         ::testing::Values(ObjFrame{"maya_game_sausage_7500_ascii_wiggle.fbx",
                                                    "maya_game_sausage_wiggle_10.obj", 10, 1},
                                           ObjFrame{"maya_game_sausage_7500_ascii_wiggle.fbx",
                                                    "maya_game_sausage_wiggle_18.obj", 18, 1},
                                           ObjFrame{"maya_skinned_pivot_7700_ascii.fbx",
                                                    "maya_skinned_pivot.obj", 0},
                                           ObjFrame{"blender_293_half_skinned_7400_binary.fbx",
                                                    "blender_293_half_skinned.obj", 0}));
// maya_instanced_skin's OBJs ("# ufbx:transform_skin") move each instance's skin with its mesh
// node, which the FBX's skinning (bones, bind matrices) does not: docs/CLI.md says what this
// import does with it.

// Units and axes: the Maya sausage is in centimetres with +Y up, so it becomes metres with the
// same axes; its joints keep their names and hierarchy, its clip its 20 keys a channel.
TEST(FbxRig, CentimetresBecomeMetresAndTheRigKeepsItsJoints) {
  const std::string path = "fbx/ufbx/maya_game_sausage_7500_ascii_wiggle.fbx";
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  std::vector<std::string> warnings;
  io::FbxConversion conversion;
  ASSERT_TRUE(io::ReadFbxScene(testing::SharedDataPath(path), &warnings, &conversion).ok());
  EXPECT_EQ(conversion.scale, 0.01);
  EXPECT_EQ(conversion.axes, Mat3::Identity());
  const Result<io::RigFile> rig = ReadFbxRig(testing::SharedDataPath(path));
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  EXPECT_TRUE(rig->warnings.empty()) << rig->warnings.front();
  const rig::Skeleton& s = rig->rig.skeleton;
  ASSERT_EQ(s.size(), 3);
  EXPECT_EQ(s.bone(s.FindBone("joint2")).parent, s.FindBone("joint1"));
  EXPECT_NEAR(s.bone(s.FindBone("joint1")).length, 0.01, 1e-9);  // joint1 → joint2: 1 cm
  ASSERT_EQ(rig->clips.size(), 1u);
  EXPECT_EQ(rig->clip.name, "wiggle");
  EXPECT_EQ(rig->clip.FindTrack(s.FindBone("joint2"))->keys.size(), 20u);
}

// A diffuse texture of an FBX material: found beside the file (by its name alone when the file
// holds another machine's absolute path), decoded texel for texel on the mesh's texture
// coordinates; a missing one is a warning naming the file, and the rig opens without it.
TEST(FbxRig, ADiffuseTextureBesideTheFileIsDecodedAndAMissingOneIsAWarning) {
  const std::string source = "fbx/ufbx/maya_game_sausage_7500_ascii_wiggle.fbx";
  MARIONETTE_REQUIRE_SHARED_DATA(source);
  const std::string dir = testing::MakeTempDir("fbx-texture");
  const std::string png = image::EncodePng(2, 2, testing::kQuadTexels);
  std::ofstream(dir + "/checker.png", std::ios::binary) << png;
  for (const std::string texture : {"checker.png", "C:\\Users\\maya\\textures\\checker.png"}) {
    std::string error;
    ASSERT_TRUE(testing::WriteFbxWithTexture(testing::SharedDataPath(source), texture,
                                             dir + "/sausage.fbx", &error))
        << error;
    const Result<io::RigFile> rig = ReadFbxRig(dir + "/sausage.fbx");
    ASSERT_TRUE(rig.ok()) << rig.error().message;
    EXPECT_TRUE(rig->warnings.empty()) << rig->warnings.front();
    ASSERT_EQ(rig->rig.textures.size(), 1u) << texture;
    EXPECT_EQ(rig->rig.textures[0]->image.pixels, testing::kQuadTexels) << texture;
    EXPECT_EQ(rig->rig.textures[0]->name, "checker.png");
    ASSERT_EQ(rig->rig.materials.size(), 1u);
    EXPECT_EQ(rig->rig.materials[0].texture, 0);
    EXPECT_EQ(rig->rig.materials[0].base_color.head<3>(), Vec3::Ones());  // the texture's own
    EXPECT_EQ(rig->rig.mesh.uvs.rows(), rig->rig.mesh.vertex_count());
  }
  std::string error;
  ASSERT_TRUE(testing::WriteFbxWithTexture(testing::SharedDataPath(source), "missing.png",
                                           dir + "/sausage.fbx", &error))
      << error;
  const Result<io::RigFile> missing = ReadFbxRig(dir + "/sausage.fbx");
  ASSERT_TRUE(missing.ok()) << missing.error().message;
  ASSERT_EQ(missing->warnings.size(), 1u);
  EXPECT_EQ(missing->warnings[0],
            "sausage.fbx: images[0] (\"missing.png\"): cannot read missing.png "
            "(looked in " +
                dir + "); the mesh is drawn without it");
  EXPECT_TRUE(missing->rig.textures[0]->image.empty());
}

// A file without a skin is refused by the rig path in one line.
TEST(FbxRig, AFileWithoutASkinIsAnError) {
  const std::string path = "fbx/assimp/spider.fbx";
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  const Result<io::RigFile> rig = ReadFbxRig(testing::SharedDataPath(path));
  ASSERT_FALSE(rig.ok());
  EXPECT_EQ(rig.error().message, "spider.fbx: no skin: there is no skeleton to pose");
}

}  // namespace
}  // namespace marionette::gltf
