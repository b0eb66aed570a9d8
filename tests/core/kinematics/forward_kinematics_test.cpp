#include "core/kinematics/forward_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "core/io/seed_rig_reader.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::kinematics {
namespace {

std::vector<Vec3> Tips(const rig::Skeleton& s, const std::vector<Vec3>& xzx) {
  return TransformedTips(s, PosedTransforms(s, xzx));
}

TEST(ForwardKinematics, RestPoseGivesIdentity) {
  const rig::Skeleton chain = testing::MakeChain(4, 0.5);
  AffineList t;
  ForwardKinematics(chain, RestPose(chain.size()), &t);
  for (const Affine& ti : t) EXPECT_TRUE(ti.matrix().isIdentity(1e-15));
}

TEST(ForwardKinematics, TwoBoneBendComputedByHand) {
  // Bone 0 at the origin along x, bone 1 at (1,0,0) along x, both length 1.
  // Bending each by 90° about z: tip0 = Rz90 (1,0,0) = (0,1,0);
  // tip1 = Rz90 [(1,0,0) + Rz90 (1,0,0)] = Rz90 (1,1,0) = (−1,1,0).
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const std::vector<Vec3> tips = Tips(chain, {Vec3(0, 90, 0), Vec3(0, 90, 0)});
  EXPECT_TRUE(tips[0].isApprox(Vec3(0, 1, 0), 1e-15));
  EXPECT_TRUE(tips[1].isApprox(Vec3(-1, 1, 0), 1e-15));
}

TEST(ForwardKinematics, TwistOfTheParentTurnsTheChildsBendPlane) {
  // Bone 0 twisted 90° about x (its tip stays at (1,0,0)); bone 1 bent 90° about z puts its tip
  // at (1,1,0) before the parent's twist, which carries it to Rx90 (1,1,0) = (1,0,1).
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const std::vector<Vec3> tips = Tips(chain, {Vec3(90, 0, 0), Vec3(0, 90, 0)});
  EXPECT_TRUE(tips[0].isApprox(Vec3(1, 0, 0), 1e-15));
  EXPECT_NEAR((tips[1] - Vec3(1, 0, 1)).norm(), 0.0, 1e-15);
}

TEST(ForwardKinematics, PosedTransformsEqualForwardKinematicsOfTheAngles) {
  const rig::Skeleton chain = testing::MakeChain(3, 1.0);
  const std::vector<Vec3> xzx = {{10, 20, 30}, {-40, 50, 0}, {0, -60, 70}};
  AffineList expected;
  ForwardKinematics(chain, PoseFromEulerAngles(xzx), &expected);
  const AffineList posed = PosedTransforms(chain, xzx);
  ASSERT_EQ(posed.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(posed[i].matrix(), expected[i].matrix()) << i;
  EXPECT_GT((posed[2].matrix() - Eigen::Matrix4d::Identity()).norm(), 0.5);
  // The root translation is added to every bone's transform.
  const AffineList moved = PosedTransforms(chain, xzx, Vec3(1, -2, 3));
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(moved[i].linear(), expected[i].linear()) << i;
    EXPECT_NEAR((moved[i].translation() - expected[i].translation() - Vec3(1, -2, 3)).norm(), 0,
                1e-15);
  }
}

TEST(ForwardKinematics, RootTranslationMovesEverything) {
  const rig::Skeleton chain = testing::MakeChain(3, 1.0);
  Pose pose = RestPose(3);
  pose.root_translation = Vec3(0, 0, 2);
  AffineList t;
  ForwardKinematics(chain, pose, &t);
  const std::vector<Vec3> tips = TransformedTips(chain, t);
  EXPECT_TRUE(tips[2].isApprox(Vec3(3, 0, 2)));
}

// A chain along x (bones of length 1 at 0, 1 and 2 on x, canonical frames = world axes).
// Bone 1 moved by d = (0, 0.5, 0) in its canonical frame and bent 90° about z: its tail goes to
// (1, 0.5, 0) and its tip (1 along x, turned) to (1, 1.5, 0); bone 2 rides on bone 1's motion:
// its tip (3, 0, 0), 2 along x from bone 1's tail, goes to (1, 0.5, 0) + (0, 2, 0).
TEST(ForwardKinematics, ABoneTranslationMovesItsTailBeforeItsRotation) {
  const rig::Skeleton chain = testing::MakeChain(3, 1.0);
  Pose pose = RestPose(3);
  pose.rotations[1] = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  pose.translations.assign(3, Vec3::Zero());
  pose.translations[1] = Vec3(0, 0.5, 0);
  AffineList t;
  ForwardKinematics(chain, pose, &t);
  EXPECT_TRUE((t[1] * Vec3(1, 0, 0)).isApprox(Vec3(1, 0.5, 0), 1e-15));
  const std::vector<Vec3> tips = TransformedTips(chain, t);
  EXPECT_TRUE(tips[1].isApprox(Vec3(1, 1.5, 0), 1e-15));
  EXPECT_TRUE(tips[2].isApprox(Vec3(1, 2.5, 0), 1e-15));
}

// A scale of (2, 1, 1) along axes turned 90° about z (the scale's x is the canonical y): bone 0
// keeps its length along x and doubles everything along y; bone 1's tail at (1, 0, 0) stays, a
// point (1, 1, 0) of the rest pose goes to (1, 2, 0).
TEST(ForwardKinematics, AScaleActsAlongTheBonesScaleAxes) {
  const rig::Skeleton straight = testing::MakeChain(2, 1.0);
  std::vector<rig::Bone> bones(straight.bones().begin(), straight.bones().end());
  bones[0].scale_axes = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  const rig::Skeleton chain = rig::Skeleton::Create(bones, "chain").value();
  Pose pose = RestPose(2);
  pose.scales = {Vec3(2, 1, 1), Vec3(1, 1, 1)};
  AffineList t;
  ForwardKinematics(chain, pose, &t);
  EXPECT_TRUE((t[0] * Vec3(1, 0, 0)).isApprox(Vec3(1, 0, 0), 1e-15));
  EXPECT_TRUE((t[0] * Vec3(1, 1, 0)).isApprox(Vec3(1, 2, 0), 1e-15));
  EXPECT_TRUE((t[1] * Vec3(1, 1, 0)).isApprox(Vec3(1, 2, 0), 1e-15));
}

TEST(ForwardKinematics, RobotArmRestTipsMatchKnownValues) {
  // The arm stands along +y at rest, so tip_i = (0, Σ_{j ≤ i} ℓ_j, 0) exactly (to 1e-9); the
  // data README prints the same values rounded to about 6 digits (checked to half a unit there).
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<io::RigFile> seed = io::ReadSeedRig(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  const rig::Skeleton& s = seed->rig.skeleton;
  const std::vector<Vec3> tips =
      Tips(s, std::vector<Vec3>(static_cast<size_t>(s.size()), Vec3::Zero()));
  const std::vector<double> readme_y = {0, .04142, .116667, .2782, .5023, .6609, .7357};
  ASSERT_EQ(tips.size(), readme_y.size());
  double length_sum = 0;
  for (size_t i = 0; i < tips.size(); ++i) {
    length_sum += s.bone(static_cast<int>(i)).length;
    EXPECT_NEAR((tips[i] - Vec3(0, length_sum, 0)).norm(), 0.0, 1e-9) << "bone " << i;
    EXPECT_NEAR(tips[i].y(), readme_y[i], 5e-7) << "bone " << i;
  }
}

TEST(ForwardKinematics, IkeaLampRestTipOfBone4) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  Result<io::RigFile> seed = io::ReadSeedRig(testing::SharedDataPath("seed-rigs/ikea-lamp.json"));
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  const rig::Skeleton& s = seed->rig.skeleton;
  const std::vector<Vec3> tips =
      Tips(s, std::vector<Vec3>(static_cast<size_t>(s.size()), Vec3::Zero()));
  EXPECT_NEAR((tips[4] - Vec3(0.09, 0.79, 0.21949)).norm(), 0.0, 1e-9);
}

// In any pose a child's tail keeps its rest offset from its parent's tip, measured in the
// parent's frame: connected bones (offset 0) stay connected.
void ExpectChildrenStayAttached(const rig::Skeleton& s, std::mt19937* rng) {
  std::uniform_real_distribution<double> angle(-180, 180);
  std::vector<Vec3> xzx(static_cast<size_t>(s.size()));
  for (Vec3& a : xzx) a = Vec3(angle(*rng), angle(*rng), angle(*rng));
  AffineList t;
  ForwardKinematics(s, PoseFromEulerAngles(xzx), &t);
  const std::vector<Vec3> tips = TransformedTips(s, t);
  const std::vector<Vec3> tails = TransformedTails(s, t);
  const double tolerance = 1e-9 * s.RestSize();
  for (int c = 0; c < s.size(); ++c) {
    const int p = s.bone(c).parent;
    if (p < 0) continue;
    const Vec3 rest_tip = s.bone(p).rest_T * Vec3(s.bone(p).length, 0, 0);
    const Vec3 rest_offset = s.bone(c).rest_T.translation() - rest_tip;
    const Vec3 posed_offset = tails[static_cast<size_t>(c)] - tips[static_cast<size_t>(p)];
    const Vec3 expected = t[static_cast<size_t>(p)].linear() * rest_offset;
    EXPECT_NEAR((posed_offset - expected).norm(), 0.0, tolerance) << "bone " << c;
    if (rest_offset.norm() <= tolerance) {
      EXPECT_LE(posed_offset.norm(), tolerance);
    }
  }
}

TEST(ForwardKinematics, ChildTailsStayOnParentTipsInRandomPoses) {
  std::mt19937 rng(11);
  int rigs = 0;
  for (const char* name : {"robot-arm", "ikea-lamp", "beast"}) {
    const std::string path = std::string("seed-rigs/") + name + ".json";
    if (!testing::HasSharedData(path)) continue;
    Result<io::RigFile> seed = io::ReadSeedRig(testing::SharedDataPath(path));
    ASSERT_TRUE(seed.ok()) << seed.error().message;
    for (int trial = 0; trial < 50; ++trial) ExpectChildrenStayAttached(seed->rig.skeleton, &rng);
    ++rigs;
  }
  ExpectChildrenStayAttached(testing::MakeChain(6, 0.3), &rng);
  if (rigs == 0) GTEST_SKIP() << "shared seed rigs not found; only the generated chain was checked";
}

}  // namespace
}  // namespace marionette::kinematics
