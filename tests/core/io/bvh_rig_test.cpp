#include "core/io/bvh_rig.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

#include "core/animation/sample_track.h"
#include "core/frame/evaluate_frame.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"

namespace marionette::io {
namespace {

std::string CorpusFile(const std::string& name) {
  return std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/" + name;
}

// Posed-space transforms of the rig at time t: the clip's angles and root translation.
AffineList RigTransforms(const RigFile& rig, double t) {
  return frame::EvaluateFrame(rig.rig, rig.clip, t).transforms;
}

// valid.bvh (tests/data/bvh/README.md): Hips at (0, 1, 0) -> Spine at (0, 1.5, 0) -> End Site at
// (0, 2, 0). In frame 1 (t = 0.5 s) the root moves 1 along z and the spine turns 90° about z,
// so the spine's tip goes from (0, 2, 0) to (0, 1.5, 1) + Rz(90°)(0, 0.5, 0) = (−0.5, 1.5, 1).
TEST(BvhRig, BonesFromTheOffsetsAndMotionFromTheFrames) {
  Result<RigFile> rig = ReadBvhRig(CorpusFile("valid.bvh"));
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  const rig::Skeleton& s = rig->rig.skeleton;
  ASSERT_EQ(s.size(), 2);
  EXPECT_EQ(rig->rig.name, "valid");
  EXPECT_EQ(s.bone(0).name, "Hips");
  EXPECT_EQ(s.bone(1).parent, 0);
  EXPECT_EQ(s.bone(0).length, 0.5);
  EXPECT_EQ(s.bone(1).length, 0.5);
  EXPECT_EQ(s.bone(1).rest_T.translation(), Vec3(0, 1.5, 0));
  // x along the bone (+y); y the first of +z, +y, +x least parallel to it: +z.
  EXPECT_EQ(s.bone(1).rest_T.linear().col(0), Vec3(0, 1, 0));
  EXPECT_EQ(s.bone(1).rest_T.linear().col(1), Vec3(0, 0, 1));
  EXPECT_EQ(s.bone(0).xzx_max, Vec3::Constant(1e10));
  EXPECT_EQ(s.bone(0).weight_column, -1);
  ASSERT_TRUE(rig->range.has_value());
  EXPECT_EQ(rig->range->fps, 2.0);
  EXPECT_EQ(rig->range->end_frame, 1);
  ASSERT_EQ(rig->clip.tracks.size(), 2u);
  EXPECT_EQ(rig->clip.tracks[1].keys.size(), 2u);
  EXPECT_EQ(rig->clip.tracks[1].keys[1].time, 0.5);
  EXPECT_EQ(rig->clip.tracks[1].keys[1].interpolation, animation::Interpolation::kLinear);
  // The root's move, (0, 0, 1) in frame 1, in its bone's canonical frame.
  ASSERT_EQ(rig->clip.translations.size(), 1u);
  const animation::VectorTrack& hips = rig->clip.translations[0];
  EXPECT_EQ(hips.bone, 0);
  ASSERT_EQ(hips.keys.size(), 2u);
  EXPECT_EQ(hips.keys[1].value, s.bone(0).rest_T.linear().transpose() * Vec3(0, 0, 1));
  EXPECT_TRUE(rig->clip.root_translation.empty());
  EXPECT_TRUE(rig->warnings.empty());

  const std::vector<Vec3> rest = kinematics::TransformedTips(s, RigTransforms(*rig, 0.0));
  EXPECT_NEAR((rest[1] - Vec3(0, 2, 0)).norm(), 0, 1e-15);
  const std::vector<Vec3> tips = kinematics::TransformedTips(s, RigTransforms(*rig, 0.5));
  EXPECT_NEAR((tips[0] - Vec3(0, 1.5, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((tips[1] - Vec3(-0.5, 1.5, 1)).norm(), 0, 1e-12);
}

// A BVH with three rotation orders, offsets off the axes, a joint with an End Site and one
// without, and 24 frames of random rotations and root positions.
std::string RandomMotionBvh(int frames) {
  std::ostringstream text;
  text << "HIERARCHY\nROOT Root\n{\n OFFSET 0.1 0.9 -0.2\n"
       << " CHANNELS 6 Zposition Xposition Yposition Yrotation Xrotation Zrotation\n"
       << " JOINT A\n {\n  OFFSET 0.3 0.4 0.1\n  CHANNELS 3 Xrotation Yrotation Zrotation\n"
       << "  JOINT B\n  {\n   OFFSET -0.2 0.5 0.3\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
       << "   End Site\n   {\n    OFFSET 0 0.3 0\n   }\n  }\n }\n"
       << " JOINT C\n {\n  OFFSET -0.3 -0.1 0\n  CHANNELS 3 Yrotation Zrotation Xrotation\n"
       << "  End Site\n  {\n   OFFSET 0 0 0\n  }\n }\n}\n"
       << "MOTION\nFrames: " << frames << "\nFrame Time: 0.04\n";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-170, 170), position(-2, 2);
  for (int f = 0; f < frames; ++f) {
    for (int k = 0; k < 3; ++k) text << position(rng) << " ";
    for (int k = 0; k < 12; ++k) text << angle(rng) << (k == 11 ? "\n" : " ");
  }
  return text.str();
}

// Joint j's global transform in frame f by the BVH's own rule (products of local transforms).
Affine BvhGlobal(const BvhFile& bvh, int j, int f) {
  const int parent = bvh.joints[static_cast<size_t>(j)].parent;
  const Affine local = BvhLocalTransform(bvh, j, f);
  return parent < 0 ? local : BvhGlobal(bvh, parent, f) * local;
}

TEST(BvhRig, EveryFrameMovesEveryJointAsTheFileSays) {
  Result<BvhFile> bvh = ParseBvh(RandomMotionBvh(24), "random.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  Result<RigFile> rig = BvhRig(*bvh, "random.bvh");
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  const rig::Skeleton& s = rig->rig.skeleton;
  ASSERT_EQ(s.size(), 4);
  EXPECT_EQ(s.bone(3).length, 0);  // C: its End Site is the joint itself
  double worst = 0;
  for (int f = 0; f < 24; ++f) {
    const AffineList transforms = RigTransforms(*rig, f * 0.04);
    for (int j = 0; j < 4; ++j) {
      // Rest joints have the file's axes, so T_j = global_j · rest_j⁻¹ with rest_j a translation.
      const Affine global = BvhGlobal(*bvh, j, f);
      const Vec3 joint = s.bone(j).rest_T.translation();
      const Affine& t = transforms[static_cast<size_t>(j)];
      worst = std::max(worst, (t.linear() - global.linear()).norm());
      worst = std::max(worst, (t * joint - global.translation()).norm());
    }
  }
  EXPECT_LT(worst, 1e-12);
  // Angles stay near the previous frame's: no step between keys reaches 360°.
  for (const animation::Track& track : rig->clip.tracks) {
    for (size_t k = 1; k < track.keys.size(); ++k) {
      EXPECT_LT((track.keys[k].xzx - track.keys[k - 1].xzx).cwiseAbs().maxCoeff(), 360);
    }
  }
}

TEST(BvhRig, PositionChannelsBelowTheRootMoveTheirJoint) {
  Result<BvhFile> bvh = ParseBvh(R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 3 Xposition Yposition Zposition
  JOINT Arm
  {
    OFFSET 1 0 0
    CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 1 0 0
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.1
1 2 3 4 5 6 0 0 90
)",
                                 "arm.bvh");
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  Result<RigFile> rig = BvhRig(*bvh, "arm.bvh");
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  EXPECT_TRUE(rig->warnings.empty());
  ASSERT_EQ(rig->clip.tracks.size(), 1u);  // Hips has no rotation channels
  EXPECT_EQ(rig->clip.tracks[0].bone, 1);
  ASSERT_EQ(rig->clip.translations.size(), 2u);  // Hips and Arm
  // Arm's joint moves from (1, 0, 0) by the root's (1, 2, 3) and its own (4, 5, 6) to (6, 7, 9),
  // and turns 90° about z: its End Site, 1 along x, goes to (6, 8, 9).
  const std::vector<Vec3> tips =
      kinematics::TransformedTips(rig->rig.skeleton, RigTransforms(*rig, 0.0));
  EXPECT_NEAR((tips[1] - Vec3(6, 8, 9)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace marionette::io
