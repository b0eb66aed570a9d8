#include "core/gltf/gltf_rig.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/frame/evaluate_frame.h"
#include "core/gltf/gltf_evaluation.h"
#include "core/io/gltf_reader.h"
#include "tests/support/test_data.h"

namespace marionette::gltf {
namespace {

struct Sample {
  std::string file;
  int animation;
  size_t warnings = 0;  // how many things the mapping says it leaves out
};

std::ostream& operator<<(std::ostream& out, const Sample& s) {
  return out << s.file << " animation " << s.animation;
}

class GltfRigSamples : public ::testing::TestWithParam<Sample> {};

// Key times of the animation, the middles between them, and beyond both ends.
std::vector<double> TimesOf(const io::GltfScene& scene, int animation) {
  std::vector<double> times = {0.0};
  if (animation < 0) return times;
  for (const io::GltfChannel& c : scene.animations[static_cast<size_t>(animation)].channels) {
    for (size_t k = 0; k < c.times.size(); ++k) {
      times.push_back(c.times[k]);
      if (k + 1 < c.times.size()) times.push_back(0.4 * c.times[k] + 0.6 * c.times[k + 1]);
    }
    if (!c.times.empty()) times.push_back(c.times.back() + 1);
  }
  return times;
}

// The mapped rig, posed by its clip and skinned by Marionette, against the specification's
// evaluation of the file: every skinned vertex of skin 0 at every time.
TEST_P(GltfRigSamples, SkinsAsTheSpecificationSaysAtEveryTime) {
  const std::string path = "gltf/" + GetParam().file;
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  Result<io::GltfScene> scene = io::ReadGltf(testing::SharedDataPath(path));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const int animation = GetParam().animation;
  const Result<io::RigFile> rig = GltfRig(*scene, 0, animation, GetParam().file);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  for (const std::string& warning : rig->warnings) std::printf("  warning: %s\n", warning.c_str());
  EXPECT_EQ(rig->warnings.size(), GetParam().warnings);
  ASSERT_TRUE(rig->rig.has_mesh());
  const MatX3d& rest = rig->rig.mesh.vertices;
  const double diagonal = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
  double worst = 0;
  for (double t : TimesOf(*scene, animation)) {
    const MatX3d posed = frame::EvaluateFrame(rig->rig, rig->clip, t, {.skin = true}).positions[0];
    const AffineList globals = GlobalTransforms(*scene, LocalTransforms(*scene, animation, t));
    Eigen::Index row = 0;
    for (int n = 0; n < static_cast<int>(scene->nodes.size()); ++n) {
      const io::GltfNode& node = scene->nodes[static_cast<size_t>(n)];
      if (node.mesh < 0 || node.skin != 0) continue;
      for (size_t p = 0; p < scene->meshes[static_cast<size_t>(node.mesh)].primitives.size(); ++p) {
        const MatX3d expected = PrimitivePositions(*scene, n, static_cast<int>(p), globals);
        worst = std::max(
            worst, (posed.middleRows(row, expected.rows()) - expected).rowwise().norm().maxCoeff());
        row += expected.rows();
      }
    }
    ASSERT_EQ(row, rest.rows());
  }
  std::printf("%s animation %d: %d bones, %d vertices, worst %.3g (%.3g x diagonal %.4g)\n",
              GetParam().file.c_str(), animation, rig->rig.skeleton.size(),
              rig->rig.mesh.vertex_count(), worst, worst / diagonal, diagonal);
  EXPECT_LE(worst, 1e-6 * diagonal);
}

INSTANTIATE_TEST_SUITE_P(
    Samples, GltfRigSamples,
    ::testing::Values(Sample{"SimpleSkin/SimpleSkin.gltf", 0},
                      Sample{"SimpleSkin/SimpleSkin.gltf", -1},
                      Sample{"RiggedSimple/RiggedSimple.gltf", 0},
                      Sample{"RiggedSimple/RiggedSimple-current.glb", 0},
                      Sample{"RiggedFigure/RiggedFigure.glb", 0},
                      Sample{"SkinSamplerTest/SkinSamplerTest.gltf", 0},
                      Sample{"SkinSamplerTest/SkinSamplerTest.gltf", 1},
                      Sample{"SkinSamplerTest/SkinSamplerTest.gltf", 2}, Sample{"Fox/Fox.glb", 0},
                      Sample{"Fox/Fox.glb", 1}, Sample{"Fox/Fox.glb", 2},
                      Sample{"RecursiveSkeletons/RecursiveSkeletons.glb", 0, 2}));

// SkinSamplerTest animates J0's scale and J2's translation too: they become J0's scale track and
// J2's translation track, with no warning (the sampling above checks their values).
TEST(GltfRig, ScaleAndChildTranslationChannelsBecomeTheirBonesTracks) {
  const std::string path = "gltf/SkinSamplerTest/SkinSamplerTest.gltf";
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  const Result<io::RigFile> rig = ReadGltfRig(testing::SharedDataPath(path));
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  EXPECT_TRUE(rig->warnings.empty()) << rig->warnings.front();
  const int j0 = rig->rig.skeleton.FindBone("J0"), j2 = rig->rig.skeleton.FindBone("J2");
  const animation::VectorTrack* scale = rig->clip.FindScale(j0);
  ASSERT_NE(scale, nullptr);
  EXPECT_EQ(scale->keys.size(), 2u);
  const animation::VectorTrack* translation = rig->clip.FindTranslation(j2);
  ASSERT_NE(translation, nullptr);
  EXPECT_EQ(translation->keys.size(), 3u);
  EXPECT_TRUE(rig->clip.root_translation.empty());
  EXPECT_EQ(rig->clip.name, "linear");
  EXPECT_EQ(rig->rig.skeleton.bone(1).name, "J1");
  const animation::Track* j1 = rig->clip.FindTrack(1);
  ASSERT_NE(j1, nullptr);
  EXPECT_TRUE(j1->quaternion);
  EXPECT_EQ(j1->keys.size(), 4u) << "the LINEAR clip's rotation keys";
  EXPECT_EQ(rig->rig.skeleton.bone(1).parent, 0);
  EXPECT_NEAR(rig->rig.skeleton.bone(0).length, 1.0, 1e-6);  // J0 → J1 is 1 apart
}

// Every animation is a clip of the rig, in the file's order; the choice picks the one opened, by
// index or name, and a choice the file lacks is an error listing what it has.
TEST(GltfRig, EveryAnimationIsAClipAndTheChoicePicksOne) {
  const std::string path = "gltf/Fox/Fox.glb";
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  const Result<io::RigFile> walk = ReadGltfRig(testing::SharedDataPath(path), {"Walk", ""});
  ASSERT_TRUE(walk.ok()) << walk.error().message;
  ASSERT_EQ(walk->clips.size(), 3u);
  EXPECT_EQ(walk->clips[0].name, "Survey");
  EXPECT_EQ(walk->clips[2].name, "Run");
  EXPECT_EQ(walk->clip_index, 1);
  EXPECT_EQ(walk->clip, walk->clips[1]);
  EXPECT_NEAR(walk->clip.EndTime(), 0.708333, 1e-6);
  const Result<io::RigFile> run = ReadGltfRig(testing::SharedDataPath(path), {"2", "0"});
  ASSERT_TRUE(run.ok());
  EXPECT_EQ(run->clip.name, "Run");
  const Result<io::RigFile> jump = ReadGltfRig(testing::SharedDataPath(path), {"Jump", ""});
  ASSERT_FALSE(jump.ok());
  EXPECT_EQ(jump.error().message,
            "Fox.glb: no clip \"Jump\" (the file has: 0 \"Survey\", 1 \"Walk\", 2 \"Run\")");
  EXPECT_FALSE(ReadGltfRig(testing::SharedDataPath(path), {"", "1"}).ok());
}

// RecursiveSkeletons has 84 skins: --skin picks the one that becomes the rig, with the meshes
// that use it, and it skins as the specification says in the rest pose (the nodes above skin 5's
// and 83's joints are animated, which the rig cannot follow: a warning says so).
TEST(GltfRig, TheChosenSkinIsTheRig) {
  const std::string path = "gltf/RecursiveSkeletons/RecursiveSkeletons.glb";
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  Result<io::GltfScene> scene = io::ReadGltf(testing::SharedDataPath(path));
  ASSERT_TRUE(scene.ok());
  for (int skin : {0, 5, 83}) {
    const Result<io::RigFile> animated = GltfRig(*scene, skin, 0, "RecursiveSkeletons.glb");
    ASSERT_TRUE(animated.ok()) << animated.error().message;
    EXPECT_EQ(animated->warnings.size(), skin == 0 ? 2u : 3u) << "skin " << skin;
    const Result<io::RigFile> rig = GltfRig(*scene, skin, -1, "RecursiveSkeletons.glb");
    ASSERT_TRUE(rig.ok()) << rig.error().message;
    EXPECT_EQ(rig->skin_index, skin);
    EXPECT_EQ(rig->rig.skeleton.size(),
              static_cast<int>(scene->skins[static_cast<size_t>(skin)].joints.size()));
    const MatX3d posed =
        frame::EvaluateFrame(rig->rig, rig->clip, 0.0, {.skin = true}).positions.at(0);
    const AffineList globals = GlobalTransforms(*scene, LocalTransforms(*scene, -1, 0.0));
    Eigen::Index row = 0;
    for (int n = 0; n < static_cast<int>(scene->nodes.size()); ++n) {
      const io::GltfNode& node = scene->nodes[static_cast<size_t>(n)];
      if (node.mesh < 0 || node.skin != skin) continue;
      const MatX3d expected = PrimitivePositions(*scene, n, 0, globals);
      EXPECT_LE((posed.middleRows(row, expected.rows()) - expected).cwiseAbs().maxCoeff(),
                1e-6 * rig->rig.skeleton.RestSize())
          << "skin " << skin;
      row += expected.rows();
    }
    EXPECT_EQ(row, posed.rows()) << "skin " << skin;
  }
}

TEST(GltfRig, AFileWithoutASkinIsAnError) {
  const std::string path = "gltf/InterpolationTest/InterpolationTest.glb";
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  const Result<io::RigFile> rig = ReadGltfRig(testing::SharedDataPath(path));
  ASSERT_FALSE(rig.ok());
  EXPECT_EQ(rig.error().message, "InterpolationTest.glb: no skin: there is no skeleton to pose");
}

}  // namespace
}  // namespace marionette::gltf
