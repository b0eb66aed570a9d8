#include "core/kinematics/forward_kinematics_f.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "core/edit/open_rig_file.h"
#include "core/kinematics/forward_kinematics.h"
#include "tests/support/float_contract.h"
#include "tests/support/rig_builders.h"
#include "tests/support/shared_rigs.h"

namespace marionette::kinematics {
namespace {

// The contract's measure (tests/support/float_contract.h) of the float transforms.
double RelativeError(const rig::Skeleton& s, const AffineList& reference,
                     const AffineFList& actual) {
  AffineList converted;
  for (const AffineF& t : actual) converted.push_back(t.ToAffine());
  return testing::TransformErrorPerExtent(s, reference, converted);
}

// Random in-limit angles and a root shift of the rig's size.
Pose RandomPose(const rig::Skeleton& s, std::mt19937* rng) {
  Pose pose = PoseFromEulerAngles(testing::RandomInLimitAngles(s, rng));
  pose.root_translation = s.RestSize() * Vec3(0.5, -0.25, 1);
  return pose;
}

double WorstOver(const rig::Skeleton& s, int poses, unsigned seed) {
  std::mt19937 rng(seed);
  const SkeletonF f = SkeletonF::From(s);
  double worst = 0;
  for (int k = 0; k < poses; ++k) {
    const Pose pose = RandomPose(s, &rng);
    AffineList reference;
    ForwardKinematics(s, pose, &reference);
    RotationBlocksF rotations;
    AffineFList actual;
    RotationsF(pose, &rotations);
    ForwardKinematicsF(f, rotations, pose.root_translation, &actual);
    worst = std::max(worst, RelativeError(s, reference, actual));
  }
  return worst;
}

// A root at the origin turned 90° about z, its child 1 along x unturned: the child's transform
// is the root's, so (2, 0, 0) goes to (0, 2, 0), shifted by the root translation to (0, 2, 3).
TEST(ForwardKinematicsF, AQuarterTurnOfTheRootCarriesItsChild) {
  const rig::Skeleton s = testing::MakeChain(2, 1.0);
  Pose pose = RestPose(2);
  pose.rotations[0] = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  pose.root_translation = Vec3(0, 0, 3);
  RotationBlocksF rotations;
  AffineFList t;
  RotationsF(pose, &rotations);
  ForwardKinematicsF(SkeletonF::From(s), rotations, pose.root_translation, &t);
  AffineList reference;
  ForwardKinematics(s, pose, &reference);
  const Vec3 p = t[1].ToAffine() * Vec3(2, 0, 0);
  EXPECT_NEAR((p - Vec3(0, 2, 3)).norm(), 0, 1e-6);
  EXPECT_LE(RelativeError(s, reference, t), 1e-7);
  for (const AffineF& f : t) {  // the pads of the columns stay 0 0 0 1
    EXPECT_EQ(f.lo[3], 0.0f);
    EXPECT_EQ(f.lo[7], 0.0f);
    EXPECT_EQ(f.hi[3], 0.0f);
    EXPECT_EQ(f.hi[7], 1.0f);
  }
}

// Every shared rig, 10 random poses: within 1e-6 of the double FK (relative to 1 + the largest
// translation).
TEST(ForwardKinematicsF, EverySharedRigIsWithinTheContract) {
  const std::vector<std::string> files = testing::SharedRigFiles();
  if (files.empty()) GTEST_SKIP() << "shared rigs not found";
  for (const std::string& path : files) {
    Result<io::RigFile> file = edit::OpenRigFile(path);
    if (!file.ok()) continue;  // a sample without a skeleton (InterpolationTest)
    const double worst = WorstOver(file->rig.skeleton, 10, 4);
    std::printf("%-60s %3d bones: %.3g\n", path.c_str(), file->rig.skeleton.size(), worst);
    EXPECT_LE(worst, 1e-6) << path;
  }
}

// A chain 64 bones deep, the contract's stated depth, in random poses.
TEST(ForwardKinematicsF, AChain64BonesDeepIsWithinTheContract) {
  const rig::Skeleton s = testing::MakeChain(64, 1.0 / 64);
  const double worst = WorstOver(s, 20, 9);
  std::printf("64-bone chain: %.3g\n", worst);
  EXPECT_LE(worst, 1e-6);
}

// 21 bones (two full blocks of 8 and part of a third): a random earlier parent for each, a second
// and a third root inside the blocks (bones 5 and 17), and rest frames turned about random axes,
// so parents inside and across blocks, and the padding lanes, are all exercised.
TEST(ForwardKinematicsF, AForestAcrossPartialBlocksIsWithinTheContract) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<rig::Bone> bones;
  for (int i = 0; i < 21; ++i) {
    const int parent = (i == 0 || i == 5 || i == 17) ? -1 : static_cast<int>(rng() % i);
    const Mat3 turn =
        Eigen::AngleAxisd(M_PI * u(rng), Vec3(u(rng), u(rng), 1).normalized()).toRotationMatrix();
    bones.push_back(testing::MakeBone(parent, Vec3(u(rng), u(rng), u(rng)), 0.3, turn));
    bones.back().name = "b" + std::to_string(i);
  }
  const rig::Skeleton s = rig::Skeleton::Create(bones, "forest").value();
  const double worst = WorstOver(s, 20, 5);
  std::printf("21-bone forest: %.3g\n", worst);
  EXPECT_LE(worst, 1e-6);
}

}  // namespace
}  // namespace marionette::kinematics
