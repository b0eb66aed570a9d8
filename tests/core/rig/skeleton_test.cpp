#include "core/rig/skeleton.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/kinematics/euler_angles_to_transform.h"
#include "tests/support/rig_builders.h"

namespace marionette::rig {
namespace {

using testing::MakeBone;

TEST(Skeleton, KeepsOrderedBonesAndNamesThem) {
  std::vector<Bone> bones = {MakeBone(-1, Vec3::Zero(), 1), MakeBone(0, Vec3(1, 0, 0), 1)};
  Result<Skeleton> s = Skeleton::Create(bones, "t.json");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->size(), 2);
  EXPECT_EQ(s->bone(1).parent, 0);
  EXPECT_EQ(s->bone(0).name, "bone_0");
  EXPECT_EQ(s->FindBone("bone_1"), 1);
  EXPECT_EQ(s->FindBone("nope"), -1);
  EXPECT_EQ(s->source_index(1), 1);
  EXPECT_EQ(s->Children(0), std::vector<int>{1});
}

TEST(Skeleton, ReordersChildBeforeParent) {
  // Input: 0 is the child of 2, 2 the child of 1, 1 the root.
  std::vector<Bone> bones = {MakeBone(2, Vec3(2, 0, 0), 1), MakeBone(-1, Vec3::Zero(), 1),
                             MakeBone(1, Vec3(1, 0, 0), 1)};
  bones[0].name = "hand";
  bones[1].name = "shoulder";
  bones[2].name = "elbow";
  Result<Skeleton> s = Skeleton::Create(bones, "t.json");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->bone(0).name, "shoulder");
  EXPECT_EQ(s->bone(1).name, "elbow");
  EXPECT_EQ(s->bone(2).name, "hand");
  EXPECT_EQ(s->bone(1).parent, 0);
  EXPECT_EQ(s->bone(2).parent, 1);
  EXPECT_EQ(s->source_index(0), 1);
  EXPECT_EQ(s->FromSourceIndex(0), 2);
}

TEST(Skeleton, RestInverseUndoesRest) {
  std::vector<Bone> bones = {
      MakeBone(-1, Vec3(1, 2, 3), 1, kinematics::EulerAnglesToRotation(Vec3(10, 20, 30)))};
  Result<Skeleton> s = Skeleton::Create(bones, "t.json");
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE((s->bone(0).rest_T * s->rest_inverse(0)).matrix().isIdentity(1e-14));
}

struct BadSkeleton {
  const char* name;
  std::vector<Bone> bones;
  const char* expected;
};

std::vector<BadSkeleton> BadSkeletons() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<BadSkeleton> cases;
  cases.push_back({"parent out of range",
                   {MakeBone(-1, Vec3::Zero(), 1), MakeBone(5, Vec3::Zero(), 1)},
                   "bones[1]: parent 5 out of range"});
  cases.push_back({"parent below -1", {MakeBone(-2, Vec3::Zero(), 1)}, "bones[0]: parent -2"});
  cases.push_back(
      {"cycle",
       {MakeBone(-1, Vec3::Zero(), 1), MakeBone(2, Vec3::Zero(), 1), MakeBone(1, Vec3::Zero(), 1)},
       "cycle in the parent chain"});
  cases.push_back({"self parent", {MakeBone(0, Vec3::Zero(), 1)}, "bones[0]: cycle"});
  Bone nan_bone = MakeBone(-1, Vec3::Zero(), 1);
  nan_bone.rest_T.matrix()(1, 3) = nan;
  cases.push_back({"NaN in rest_T", {nan_bone}, "bones[0]: not a finite number"});
  Bone scaled = MakeBone(-1, Vec3::Zero(), 1);
  scaled.rest_T.linear() *= 2;
  cases.push_back({"scaled rest_T", {scaled}, "bones[0]: rest_T is not rigid"});
  Bone mirrored = MakeBone(-1, Vec3::Zero(), 1);
  mirrored.rest_T.linear()(0, 0) = -1;
  cases.push_back({"mirrored rest_T", {mirrored}, "rest_T is not rigid"});
  Bone negative = MakeBone(-1, Vec3::Zero(), -1);
  cases.push_back({"negative length", {negative}, "negative length"});
  Bone limits = MakeBone(-1, Vec3::Zero(), 1);
  limits.xzx_min = Vec3(10, 0, 0);
  limits.xzx_max = Vec3(0, 0, 0);
  cases.push_back({"min above max", {limits}, "xzx_min is above xzx_max"});
  Bone a = MakeBone(-1, Vec3::Zero(), 1);
  Bone b = MakeBone(0, Vec3::Zero(), 1);
  a.name = b.name = "spine";
  cases.push_back({"duplicate names", {a, b}, "bones[1]: duplicate bone name \"spine\""});
  return cases;
}

TEST(Skeleton, RejectsBadInputWithClearMessage) {
  for (const BadSkeleton& c : BadSkeletons()) {
    Result<Skeleton> s = Skeleton::Create(c.bones, "rig.json");
    ASSERT_FALSE(s.ok()) << c.name;
    EXPECT_NE(s.error().message.find("rig.json: "), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find(c.expected), std::string::npos)
        << c.name << ": " << s.error().message;
  }
}

TEST(Skeleton, RestSizeIsBoundingBoxDiagonal) {
  const Skeleton chain = testing::MakeChain(3, 1.0);  // tails and tips from x = 0 to x = 3
  EXPECT_DOUBLE_EQ(chain.RestSize(), 3.0);
}

}  // namespace
}  // namespace marionette::rig
