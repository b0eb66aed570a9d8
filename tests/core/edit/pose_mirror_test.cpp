#include "core/edit/pose_mirror.h"

#include <gtest/gtest.h>

#include <random>

#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/rig_builders.h"

namespace marionette::edit {
namespace {

TEST(PoseMirror, BoneNamePairs) {
  EXPECT_EQ(MirroredBoneName("hand.L"), "hand.R");
  EXPECT_EQ(MirroredBoneName("hand.R"), "hand.L");
  EXPECT_EQ(MirroredBoneName("thigh_L"), "thigh_R");
  EXPECT_EQ(MirroredBoneName("foot_r"), "foot_l");
  EXPECT_EQ(MirroredBoneName("LeftArm"), "RightArm");
  EXPECT_EQ(MirroredBoneName("mixamo:RightHandIndex1"), "mixamo:LeftHandIndex1");
  EXPECT_EQ(MirroredBoneName("l_clavicle"), "r_clavicle");
  EXPECT_EQ(MirroredBoneName("R_toe"), "L_toe");
  EXPECT_EQ(MirroredBoneName("spine_02"), "");
  EXPECT_EQ(MirroredBoneName("head"), "");
}

// A mirror-symmetric rig about x = 0: a spine along +y (its canonical x axis turned onto +y), and
// per side a two-bone arm from (±0.2, 1, 0) along ±x. Left bones have identity rest rotations;
// right ones M·diag(1, 1, −1) = diag(−1, 1, −1) (a proper rotation pointing the bone along −x).
rig::Skeleton SymmetricRig() {
  std::vector<rig::Bone> bones;
  bones.push_back(testing::MakeBone(-1, Vec3(0, 0.8, 0), 0.2, kinematics::RotationZ(90)));
  bones.back().name = "spine";
  const Mat3 right_frame = Eigen::Vector3d(-1, 1, -1).asDiagonal();
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? ".L" : ".R";
    const Mat3 frame = side > 0 ? Mat3::Identity() : right_frame;
    bones.push_back(testing::MakeBone(0, Vec3(0.2 * side, 1.0, 0), 0.3, frame));
    bones.back().name = "upper_arm" + s;
    bones.push_back(testing::MakeBone(static_cast<int>(bones.size()) - 1, Vec3(0.5 * side, 1.0, 0),
                                      0.25, frame));
    bones.back().name = "forearm" + s;
  }
  return std::move(rig::Skeleton::Create(bones, "symmetric").value());
}

std::vector<Vec3> Tips(const rig::Skeleton& s, const std::vector<Vec3>& pose) {
  AffineList t;
  kinematics::ForwardKinematics(s, kinematics::PoseFromEulerAngles(pose), &t);
  return kinematics::TransformedTips(s, t);
}

TEST(PoseMirror, MirroredPastePutsEveryTipAtTheMirrorImage) {
  const rig::Skeleton s = SymmetricRig();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(-120, 120);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec3> pose(static_cast<size_t>(s.size()));
    for (Vec3& a : pose) a = Vec3(angle(rng), angle(rng), angle(rng));
    std::vector<int> all = {0, 1, 2, 3, 4};
    const PoseClipboard clipboard = CopyPose(s, pose, all);
    std::vector<Vec3> mirrored(pose.size(), Vec3::Zero());
    ASSERT_EQ(PastePoseMirrored(s, clipboard, &mirrored), 5);
    const std::vector<Vec3> tips = Tips(s, pose), mirrored_tips = Tips(s, mirrored);
    for (int b = 0; b < s.size(); ++b) {
      const std::string other = MirroredBoneName(s.bone(b).name);
      const int m = other.empty() ? b : s.FindBone(other);
      const Vec3 image(-tips[static_cast<size_t>(b)].x(), tips[static_cast<size_t>(b)].y(),
                       tips[static_cast<size_t>(b)].z());
      EXPECT_NEAR((mirrored_tips[static_cast<size_t>(m)] - image).norm(), 0, 1e-9)
          << s.bone(b).name << " trial " << trial;
    }
  }
}

TEST(PoseMirror, ChannelRuleOnIdentityAndFlippedFrames) {
  // With these frames a left bend θ2 about z becomes the same bend on the right (the bone points
  // the other way and z is flipped), while twists about the bone axis change sign... worked out:
  // M diag(1,1,−1) Rx(a) Rz(b) Rx(c) diag(1,1,−1) M with M = diag(−1,1,1) gives Rx(−a) Rz(b)
  // Rx(−c).
  const rig::Skeleton s = SymmetricRig();
  const Vec3 right = MirrorAngles(s, 1, 3, Vec3(10, 20, 30), Vec3::Zero());
  EXPECT_NEAR((right - Vec3(-10, 20, -30)).norm(), 0, 1e-9);
}

TEST(PoseMirror, PasteByNameClampsToLimits) {
  const rig::Skeleton s = SymmetricRig();
  PoseClipboard clipboard = {{"forearm.L", Vec3(500, 0, 0)}, {"missing", Vec3(1, 2, 3)}};
  std::vector<Vec3> pose(5, Vec3::Zero());
  EXPECT_EQ(PastePose(s, clipboard, &pose), 1);
  EXPECT_EQ(pose[2], Vec3(180, 0, 0));
}

}  // namespace
}  // namespace marionette::edit
