// SkinMesh picks LBS or DQS; on a rigid rotation both give the same vertices, and DQS keeps a
// rotated limb's length where LBS shrinks it.
#include "core/skinning/skin_mesh.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/kinematics/forward_kinematics.h"
#include "tests/support/matchers.h"
#include "tests/support/rig_builders.h"

namespace marionette::skinning {
namespace {

using testing::IsNearPoint;

TEST(SkinMesh, BothMethodsAgreeOnAVertexOfOneBone) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  MatX3d rest(1, 3);
  rest << 2, 0, 0;
  const rig::SkinWeights weights = rig::SkinWeights::FromSparse(1, 1, {1}, {1.0});
  const AffineList posed =
      kinematics::PosedTransforms(chain, std::vector<Vec3>{Vec3::Zero(), Vec3(0, 90, 0)});
  for (const SkinningMethod method :
       {SkinningMethod::kLinearBlend, SkinningMethod::kDualQuaternion}) {
    MatX3d positions, normals;
    EXPECT_EQ(SkinMesh(method, rest, MatX3d(), weights, posed, &positions, &normals), 0);
    EXPECT_THAT(Vec3(positions.row(0)), IsNearPoint(Vec3(1, 1, 0), 1e-12));
    EXPECT_EQ(normals.rows(), 0);  // no rest normals: none written
  }
}

// Bone 1's tip (2, 0, 0), half on each bone, with bone 1 bent 180° about its joint (1, 0, 0):
// LBS averages (2, 0, 0) and (0, 0, 0) into the joint itself (the candy-wrapper collapse); DQS
// blends the rotations and turns it 90° about the joint, one unit from it.
TEST(SkinMesh, DqsKeepsTheDistanceToTheJointWhereLbsCollapses) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  MatX3d rest(1, 3);
  rest << 2, 0, 0;  // bone 1's tip, one unit from the joint at (1, 0, 0)
  const rig::SkinWeights weights = rig::SkinWeights::FromSparse(1, 2, {0, 1}, {0.5, 0.5});
  const AffineList posed =
      kinematics::PosedTransforms(chain, std::vector<Vec3>{Vec3::Zero(), Vec3(0, 180, 0)});
  MatX3d lbs, dqs, unused;
  SkinMesh(SkinningMethod::kLinearBlend, rest, MatX3d(), weights, posed, &lbs, &unused);
  SkinMesh(SkinningMethod::kDualQuaternion, rest, MatX3d(), weights, posed, &dqs, &unused);
  EXPECT_THAT(Vec3(lbs.row(0)), IsNearPoint(Vec3(1, 0, 0), 1e-12));  // candy wrapper
  EXPECT_NEAR((Vec3(dqs.row(0)) - Vec3(1, 0, 0)).norm(), 1.0, 1e-12);
}

TEST(SkinMesh, TheFallbackWarningNamesTheRigAndTheCount) {
  EXPECT_NE(DqsFallbackWarning("beast", 12).find("beast"), std::string::npos);
  EXPECT_NE(DqsFallbackWarning("beast", 12).find("12"), std::string::npos);
}

}  // namespace
}  // namespace marionette::skinning
