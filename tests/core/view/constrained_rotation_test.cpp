#include "core/view/constrained_rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "core/view/orbit_camera.h"
#include "tests/support/rig_builders.h"

namespace marionette::view {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Mat3 AxisAngle(double degrees, const Vec3& axis) {
  return Eigen::AngleAxisd(degrees * kDeg, axis.normalized()).toRotationMatrix();
}

// A bone whose posed axes are none of the world's: a turned parent frame and a general pose.
BoneRotationStart TurnedBone() {
  BoneRotationStart bone;
  bone.parent_frame = AxisAngle(50, Vec3(1, 2, -0.5)) * AxisAngle(-20, Vec3(0.3, -1, 2));
  bone.angles = Vec3(20, 35, -15);
  bone.joint = Vec3(0.2, 1.4, -0.1);
  return bone;
}

constexpr RotateConstraint kView{};
constexpr RotateConstraint kTrackball{RotateAxisKind::kTrackball, 0};
constexpr RotateConstraint kWorldX{RotateAxisKind::kWorld, 0};
constexpr RotateConstraint kWorldZ{RotateAxisKind::kWorld, 2};
constexpr RotateConstraint kLocalX{RotateAxisKind::kLocal, 0};
constexpr RotateConstraint kLocalY{RotateAxisKind::kLocal, 1};
constexpr RotateConstraint kLocalZ{RotateAxisKind::kLocal, 2};

TEST(ConstrainedRotation, PressingALetterTwiceGoesWorldThenLocalThenBackToTheView) {
  RotateConstraint c = kView;
  c = AfterAxisKey(c, 0);
  EXPECT_EQ(c, kWorldX);
  c = AfterAxisKey(c, 0);
  EXPECT_EQ(c, kLocalX);
  c = AfterAxisKey(c, 0);
  EXPECT_EQ(c, kView);
  // Another letter always starts at its world axis.
  EXPECT_EQ(AfterAxisKey(kLocalX, 2), kWorldZ);
  EXPECT_EQ(AfterAxisKey(kWorldX, 1), (RotateConstraint{RotateAxisKind::kWorld, 1}));
  EXPECT_EQ(AfterAxisKey(kTrackball, 0), kWorldX);
  EXPECT_EQ(AfterAxisKey(AfterAxisKey(kWorldZ, 2), 2), kView);
}

TEST(ConstrainedRotation, RTogglesTheTrackball) {
  EXPECT_EQ(AfterRotateKey(kView), kTrackball);
  EXPECT_EQ(AfterRotateKey(kTrackball), kView);
  EXPECT_EQ(AfterRotateKey(kLocalY), kTrackball);
}

TEST(ConstrainedRotation, Names) {
  EXPECT_EQ(ConstraintName(kView), "view axis");
  EXPECT_EQ(ConstraintName(kTrackball), "trackball");
  EXPECT_EQ(ConstraintName(kWorldZ), "world Z");
  EXPECT_EQ(ConstraintName(kLocalX), "local X");
  EXPECT_EQ(ConstraintName(kLocalY), "local Y");
}

TEST(ConstrainedRotation, LocalAxesAreTheColumnsOfThePosedFrame) {
  const BoneRotationStart bone = TurnedBone();
  const Mat3 frame = bone.parent_frame * kinematics::EulerAnglesToRotation(bone.angles);
  EXPECT_TRUE(bone.PosedFrame().isApprox(frame, 1e-15));
  const Vec3 eye(3, 2, 5);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_TRUE(
        ConstraintAxis({RotateAxisKind::kLocal, axis}, bone, eye).isApprox(frame.col(axis), 1e-14));
    EXPECT_EQ(ConstraintAxis({RotateAxisKind::kWorld, axis}, bone, eye), Vec3::Unit(axis));
  }
  EXPECT_TRUE(ConstraintAxis(kView, bone, eye).isApprox((eye - bone.joint).normalized(), 1e-15));
}

TEST(ConstrainedRotation, ThirtyDegreesAboutLocalXIsRTimesRxThirtyExactly) {
  const BoneRotationStart bone = TurnedBone();
  const Vec3 eye(3, 2, 5);
  const Vec3 angles = AnglesAfterAxisRotation(bone, kLocalX, 30, eye, bone.angles);
  // Only the first twist changes: Rx(θ3) Rz(θ2) Rx(θ1) Rx(30) = Rx(θ3) Rz(θ2) Rx(θ1 + 30).
  EXPECT_EQ(angles, Vec3(50, 35, -15));
  const Mat3 expected = kinematics::EulerAnglesToRotation(bone.angles) * kinematics::RotationX(30);
  EXPECT_TRUE(kinematics::EulerAnglesToRotation(angles).isApprox(expected, 1e-12));
  // The same as turning the world by 30° about the bone's own x axis through its joint.
  const Mat3 world = AxisAngle(30, bone.PosedFrame().col(0));
  const Vec3 via_world = AnglesAfterWorldRotation(bone, world, bone.angles);
  EXPECT_TRUE(kinematics::EulerAnglesToRotation(via_world).isApprox(expected, 1e-12));
}

TEST(ConstrainedRotation, TwistAtRestStaysOnTheFirstChannel) {
  // At rest θ2 = 0 and only θ1 + θ3 is determined by the rotation; the twist about local x must
  // still go to θ1 alone (θ3 may be locked by the bone's limits).
  BoneRotationStart bone;
  bone.parent_frame = AxisAngle(-70, Vec3(0, 0, 1));
  EXPECT_EQ(AnglesAfterAxisRotation(bone, kLocalX, 30, Vec3(0, 0, 5), Vec3::Zero()),
            Vec3(30, 0, 0));
  EXPECT_EQ(AnglesAfterAxisRotation(bone, kLocalX, -212.5, Vec3(0, 0, 5), Vec3::Zero()),
            Vec3(-212.5, 0, 0));
}

TEST(ConstrainedRotation, LocalZIsRTimesRz) {
  const BoneRotationStart bone = TurnedBone();
  const Vec3 angles = AnglesAfterAxisRotation(bone, kLocalZ, -25, Vec3(3, 2, 5), bone.angles);
  const Mat3 expected = kinematics::EulerAnglesToRotation(bone.angles) * kinematics::RotationZ(-25);
  EXPECT_TRUE(kinematics::EulerAnglesToRotation(angles).isApprox(expected, 1e-12));
}

TEST(ConstrainedRotation, NinetyAboutWorldZMovesARestBoneAlongXToPointUp) {
  // One bone from (0.1, 1, 0) along +x, 0.5 long, at rest: 90° about world +z (right-handed)
  // turns its tip from (0.6, 1, 0) to (0.1, 1.5, 0).
  const Result<rig::Skeleton> skeleton =
      rig::Skeleton::Create({testing::MakeBone(-1, Vec3(0.1, 1, 0), 0.5)}, "test");
  ASSERT_TRUE(skeleton.ok());
  BoneRotationStart bone;
  bone.joint = Vec3(0.1, 1, 0);
  const Vec3 angles = AnglesAfterAxisRotation(bone, kWorldZ, 90, Vec3(0, 1, 5), Vec3::Zero());
  const std::vector<Vec3> pose = {angles};
  const std::vector<Vec3> tips =
      kinematics::TransformedTips(*skeleton, kinematics::PosedTransforms(*skeleton, pose));
  EXPECT_TRUE(tips[0].isApprox(Vec3(0.1, 1.5, 0), 1e-12)) << tips[0].transpose();
}

TEST(ConstrainedRotation, AWorldRotationOfAChildTurnsItsTipAboutItsJoint) {
  // A posed two-bone chain with turned rest frames: rotating the child by 90° about world z
  // moves its tip to joint + Rz(90°) (tip − joint); the parent does not move.
  std::vector<rig::Bone> bones = {
      testing::MakeBone(-1, Vec3(0, 1, 0), 0.4, AxisAngle(30, Vec3(0, 1, 1))),
      testing::MakeBone(0, Vec3(0.2, 1.3, 0.1), 0.3, AxisAngle(-60, Vec3(1, 0, 2)))};
  const Result<rig::Skeleton> skeleton = rig::Skeleton::Create(bones, "test");
  ASSERT_TRUE(skeleton.ok());
  std::vector<Vec3> pose = {Vec3(10, 20, -5), Vec3(-15, 40, 25)};
  const AffineList before = kinematics::PosedTransforms(*skeleton, pose);
  BoneRotationStart child;
  child.parent_frame = (before[0] * skeleton->bone(1).rest_T).linear();
  child.angles = pose[1];
  child.joint = before[0] * skeleton->bone(1).rest_T.translation();
  const Vec3 old_tip = kinematics::TransformedTips(*skeleton, before)[1];
  pose[1] = AnglesAfterAxisRotation(child, kWorldZ, 90, Vec3(0, 1, 5), child.angles);
  const std::vector<Vec3> tips =
      kinematics::TransformedTips(*skeleton, kinematics::PosedTransforms(*skeleton, pose));
  const Vec3 expected = child.joint + AxisAngle(90, Vec3::UnitZ()) * (old_tip - child.joint);
  EXPECT_TRUE(tips[1].isApprox(expected, 1e-12)) << tips[1].transpose();
  EXPECT_TRUE(tips[0].isApprox(kinematics::TransformedTips(*skeleton, before)[0], 1e-15));
}

TEST(ConstrainedRotation, APositiveTurnAboutTheViewAxisIsCounterClockwiseOnScreen) {
  const OrbitCamera camera(Vec3(0, 1, 0), 3.0, 30.0, 15.0);
  BoneRotationStart bone;
  bone.joint = Vec3(0.1, 1.1, 0.2);
  const Vec3 axis = ConstraintAxis(kView, bone, camera.Eye());
  // A point right of the joint on screen, turned +90° about the view axis, is above it.
  const Vec3 right = bone.joint + 0.2 * camera.Orientation().col(0);
  const Vec3 turned = bone.joint + AxisAngle(90, axis) * (right - bone.joint);
  const Eigen::Vector3d j = *camera.WorldToScreen(bone.joint, 800, 600);
  const Eigen::Vector3d t = *camera.WorldToScreen(turned, 800, 600);
  EXPECT_LT(t.y(), j.y() - 20);    // above (y down)
  EXPECT_NEAR(t.x(), j.x(), 1.0);  // straight above: the axis passes through the eye
}

}  // namespace
}  // namespace marionette::view
