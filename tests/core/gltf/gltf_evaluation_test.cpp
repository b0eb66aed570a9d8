#include "core/gltf/gltf_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/gltf_scenes.h"

namespace marionette::gltf {
namespace {

using testing::TwoJointScene;

TEST(GltfEvaluation, GlobalTransformsComposeDownTheHierarchy) {
  const io::GltfScene scene = TwoJointScene();
  const AffineList globals = GlobalTransforms(scene, LocalTransforms(scene, 0, 1.0));
  // (1, 0, 0) + Rz(90°)(0, 2, 0) = (−1, 0, 0).
  EXPECT_LE((globals[1].translation() - Vec3(-1, 0, 0)).norm(), 1e-15);
  EXPECT_LE((globals[2].translation() - Vec3(100, 0, 0)).norm(), 1e-15);  // not animated
}

TEST(GltfEvaluation, BindPoseSkinsToTheMeshAndIgnoresTheMeshNode) {
  const io::GltfScene scene = TwoJointScene();
  const AffineList globals = GlobalTransforms(scene, LocalTransforms(scene, -1, 0));
  const MatX3d positions = PrimitivePositions(scene, 2, 0, globals);
  EXPECT_LE((positions.row(0) - Eigen::RowVector3d(1, 3, 0)).norm(), 1e-15);  // not at x = 101
  EXPECT_LE((positions.row(1) - Eigen::RowVector3d(1, 1, 0)).norm(), 1e-15);
}

TEST(GltfEvaluation, SkinsWithRenormalisedWeights) {
  const io::GltfScene scene = TwoJointScene();
  const AffineList globals = GlobalTransforms(scene, LocalTransforms(scene, 0, 1.0));
  const MatX3d positions = PrimitivePositions(scene, 2, 0, globals);
  // Vertex 0 rides joint 1: (1,3,0) is 1 above the joint at bind, so after the turn it is at
  // joint 1 (−1, 0, 0) + Rz(90°)(0, 1, 0) = (−2, 0, 0).
  EXPECT_LE((positions.row(0) - Eigen::RowVector3d(-2, 0, 0)).norm(), 1e-12);
  // Vertex 1 (1,1,0): joint 0 takes it to (1,0,0) + Rz(90°)(0,1,0) = (0,0,0), and joint 1 to
  // (−1,0,0) + Rz(90°)(0,−1,0) = (0,0,0) as well; the blend of the two is checked below.
  EXPECT_LE((positions.row(1) - Eigen::RowVector3d(0, 0, 0)).norm(), 1e-12);
  // Joint 1 moved 2 further up, joint 0 still: weights 0.3/0.3 renormalised to 1/2 each move the
  // vertex half of the way, (1, 1, 0) -> (1, 2, 0).
  io::GltfScene moved = TwoJointScene();
  moved.animations.clear();
  moved.nodes[1].translation = Vec3(0, 4, 0);
  const MatX3d blended =
      PrimitivePositions(moved, 2, 0, GlobalTransforms(moved, LocalTransforms(moved, -1, 0)));
  EXPECT_LE((blended.row(1) - Eigen::RowVector3d(1, 2, 0)).norm(), 1e-15);
}

TEST(GltfEvaluation, UnskinnedMeshesMoveWithTheirNode) {
  io::GltfScene scene = TwoJointScene();
  scene.nodes[2].skin = -1;
  const MatX3d positions =
      PrimitivePositions(scene, 2, 0, GlobalTransforms(scene, LocalTransforms(scene, -1, 0)));
  EXPECT_LE((positions.row(0) - Eigen::RowVector3d(101, 3, 0)).norm(), 1e-12);
}

}  // namespace
}  // namespace marionette::gltf
