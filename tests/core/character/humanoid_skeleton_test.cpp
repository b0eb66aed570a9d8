#include "core/character/humanoid_skeleton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/edit/pose_mirror.h"

namespace marionette::character {
namespace {

const rig::Skeleton& Humanoid() {
  static const rig::Skeleton skeleton = HumanoidSkeleton();
  return skeleton;
}

const rig::Bone& Bone(const std::string& name) {
  const int index = Humanoid().FindBone(name);
  EXPECT_GE(index, 0) << name;
  return Humanoid().bone(index);
}

Vec3 Tip(const rig::Bone& bone) { return bone.rest_T * Vec3(bone.length, 0, 0); }

TEST(HumanoidSkeleton, HasTheRequiredBones) {
  EXPECT_GE(Humanoid().size(), 20);
  EXPECT_EQ(Humanoid().size(), 32);
  for (const char* name : {"hips", "spine.001", "spine.002", "spine.003", "neck", "head"}) {
    EXPECT_GE(Humanoid().FindBone(name), 0) << name;
  }
  for (const char* side : {".L", ".R"}) {
    for (const char* part :
         {"clavicle", "upper_arm", "forearm", "hand", "thumb.01", "thumb.02", "finger.01",
          "finger.02", "finger.03", "thigh", "shin", "foot", "toe"}) {
      EXPECT_GE(Humanoid().FindBone(std::string(part) + side), 0) << part << side;
    }
  }
}

TEST(HumanoidSkeleton, ChainsRunFromTheHipsToHandsAndToes) {
  auto chain = [](const std::string& name) {
    std::string path;
    for (int b = Humanoid().FindBone(name); b >= 0; b = Humanoid().bone(b).parent) {
      path = Humanoid().bone(b).name + (path.empty() ? "" : " > " + path);
    }
    return path;
  };
  EXPECT_EQ(chain("finger.03.L"),
            "hips > spine.001 > spine.002 > spine.003 > clavicle.L > upper_arm.L > forearm.L > "
            "hand.L > finger.01.L > finger.02.L > finger.03.L");
  EXPECT_EQ(chain("thumb.02.R"),
            "hips > spine.001 > spine.002 > spine.003 > clavicle.R > upper_arm.R > forearm.R > "
            "hand.R > thumb.01.R > thumb.02.R");
  EXPECT_EQ(chain("toe.R"), "hips > thigh.R > shin.R > foot.R > toe.R");
  EXPECT_EQ(chain("head"), "hips > spine.001 > spine.002 > spine.003 > neck > head");
}

TEST(HumanoidSkeleton, ProportionsOfAPersonStanding) {
  EXPECT_NEAR(Tip(Bone("head")).y(), 1.80, 1e-12);
  EXPECT_LT(Tip(Bone("toe.L")).y(), 0.05);
  EXPECT_GT(Tip(Bone("toe.L")).z(), 0.1);   // toes point forward (+z)
  EXPECT_GT(Tip(Bone("hand.L")).x(), 0.6);  // left is +x
  EXPECT_NEAR(Bone("upper_arm.L").length, 0.29, 0.01);
  EXPECT_NEAR(Bone("thigh.L").length + Bone("shin.L").length, 0.86, 0.01);
}

TEST(HumanoidSkeleton, RightSideIsTheMirrorImageOfTheLeft) {
  const Mat3 m = Vec3(-1, 1, 1).asDiagonal();
  const Mat3 flip_z = Vec3(1, 1, -1).asDiagonal();
  for (const rig::Bone& left : Humanoid().bones()) {
    if (!left.name.ends_with(".L")) continue;
    const rig::Bone& right = Bone(edit::MirroredBoneName(left.name));
    EXPECT_DOUBLE_EQ(right.length, left.length) << left.name;
    EXPECT_TRUE(right.rest_T.translation().isApprox(m * left.rest_T.translation(), 1e-15));
    EXPECT_TRUE(right.rest_T.linear().isApprox(m * left.rest_T.linear() * flip_z, 1e-15))
        << left.name;
    // Bends are equal, twists negated (docs in the header).
    EXPECT_EQ(right.xzx_min, Vec3(-left.xzx_max.x(), left.xzx_min.y(), -left.xzx_max.z()));
    EXPECT_EQ(right.xzx_max, Vec3(-left.xzx_min.x(), left.xzx_max.y(), -left.xzx_min.z()));
    const int parent = left.parent, right_parent = right.parent;
    const std::string parent_name = Humanoid().bone(parent).name;
    const std::string expected =
        parent_name.ends_with(".L") ? edit::MirroredBoneName(parent_name) : parent_name;
    EXPECT_EQ(Humanoid().bone(right_parent).name, expected) << left.name;
  }
}

TEST(HumanoidSkeleton, ElbowsKneesAndFingersBendOneWay) {
  for (const char* name : {"forearm.L", "shin.L", "finger.02.L", "finger.03.L", "thumb.02.L",
                           "forearm.R", "shin.R", "finger.02.R"}) {
    EXPECT_EQ(Bone(name).xzx_min.y(), 0) << name;
    EXPECT_GE(Bone(name).xzx_max.y(), 80) << name;
    EXPECT_EQ(Bone(name).xzx_min.x(), 0) << name;  // a hinge: no twist before the bend
    EXPECT_EQ(Bone(name).xzx_max.x(), 0) << name;
  }
  // A positive elbow bend brings the hand forwards; a positive knee bend the foot backwards.
  EXPECT_GT(Bone("forearm.L").rest_T.linear().col(1).z(), 0.9);
  EXPECT_LT(Bone("shin.L").rest_T.linear().col(1).z(), -0.9);
}

TEST(HumanoidSkeleton, HeadAndNeckCannotSpin) {
  for (const char* name : {"head", "neck"}) {
    const rig::Bone& bone = Bone(name);
    const double spin = bone.xzx_max.x() - bone.xzx_min.x() + bone.xzx_max.z() - bone.xzx_min.z();
    EXPECT_LE(spin, 180) << name;  // total axial turn ≤ ±90°
    EXPECT_LE(bone.xzx_max.y(), 50) << name;
  }
  // The largest twist θ1 + θ3 either way (docs/DEFAULT_CHARACTER.md): |θ1| + |θ3| ≤ 90° for the
  // head, 80° for the neck.
  const auto twist = [](const rig::Bone& bone) {
    return std::max(std::abs(bone.xzx_min.x()), std::abs(bone.xzx_max.x())) +
           std::max(std::abs(bone.xzx_min.z()), std::abs(bone.xzx_max.z()));
  };
  EXPECT_LE(twist(Bone("head")), 90);
  EXPECT_LE(twist(Bone("neck")), 80);
}

}  // namespace
}  // namespace marionette::character
