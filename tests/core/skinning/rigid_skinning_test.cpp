#include "core/skinning/rigid_skinning.h"

#include <gtest/gtest.h>

#include "core/kinematics/forward_kinematics.h"
#include "tests/support/rig_builders.h"

namespace marionette::skinning {
namespace {

TEST(RigidSkinning, EachVertexFollowsItsHeaviestBone) {
  // Vertex 0: 0.4 to bone 0, 0.6 to bone 1 (bent 90° about z at (1,0,0)) -> follows bone 1:
  // (1.5,0,0) -> (1,0.5,0). Vertex 1: 0.7 to bone 0 (at rest) -> unchanged.
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const rig::SkinWeights weights =
      rig::SkinWeights::FromSparse(2, 2, {0, 1, 0, 1}, {0.4, 0.6, 0.7, 0.3});
  AffineList t;
  kinematics::ForwardKinematics(
      chain, kinematics::PoseFromEulerAngles(std::vector<Vec3>{Vec3::Zero(), Vec3(0, 90, 0)}), &t);
  MatX3d rest(2, 3), normals(2, 3), out, out_normals;
  rest << 1.5, 0, 0, 1.5, 0, 0;
  normals << 1, 0, 0, 1, 0, 0;
  RigidSkinning(rest, normals, weights, t, &out, &out_normals);
  EXPECT_NEAR((out.row(0) - Eigen::RowVector3d(1, 0.5, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((out.row(1) - Eigen::RowVector3d(1.5, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((out_normals.row(0) - Eigen::RowVector3d(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((out_normals.row(1) - Eigen::RowVector3d(1, 0, 0)).norm(), 0, 1e-15);
}

TEST(RigidSkinning, WithoutWeightsTheMeshStaysAtRest) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const AffineList t =
      kinematics::PosedTransforms(chain, std::vector<Vec3>{{0, 90, 0}, {0, 45, 0}});
  MatX3d rest(1, 3), normals(1, 3), out, out_normals;
  rest << 1.5, 0, 0;
  normals << 1, 0, 0;
  RigidSkinning(rest, normals, rig::SkinWeights(), t, &out, &out_normals);
  EXPECT_EQ(out, rest);
  EXPECT_EQ(out_normals, normals);
}

}  // namespace
}  // namespace marionette::skinning
