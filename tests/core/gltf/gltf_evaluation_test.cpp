#include "core/gltf/gltf_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace marionette::gltf {
namespace {

// Node 0 (root joint, at (1, 0, 0)) -> node 1 (joint, 2 up); node 2 holds the skinned mesh and is
// moved far away, which skinning must ignore. One animation turns the root 90° about z at t = 1.
io::GltfScene TwoJointScene() {
  io::GltfScene scene;
  scene.nodes.resize(3);
  scene.nodes[0].translation = Vec3(1, 0, 0);
  scene.nodes[0].children = {1};
  scene.nodes[1].parent = 0;
  scene.nodes[1].translation = Vec3(0, 2, 0);
  scene.nodes[2].translation = Vec3(100, 0, 0);
  scene.nodes[2].mesh = 0;
  scene.nodes[2].skin = 0;
  io::GltfSkin skin;
  skin.joints = {0, 1};
  // Inverse binds: the joints' bind globals inverted (translations (1,0,0) and (1,2,0)).
  Eigen::Matrix4d ibm0 = Eigen::Matrix4d::Identity(), ibm1 = Eigen::Matrix4d::Identity();
  ibm0.block<3, 1>(0, 3) = Vec3(-1, 0, 0);
  ibm1.block<3, 1>(0, 3) = Vec3(-1, -2, 0);
  skin.inverse_bind_matrices = {ibm0, ibm1};
  scene.skins.push_back(skin);
  io::GltfPrimitive p;
  p.positions.resize(2, 3);
  p.positions << 1, 3, 0,  // bound to joint 1 only
      1, 1, 0;             // half and half, stored as 0.3 / 0.3
  p.joints = Eigen::Matrix<int, Eigen::Dynamic, 8, Eigen::RowMajor>::Zero(2, 8);
  p.weights = Eigen::Matrix<double, Eigen::Dynamic, 8, Eigen::RowMajor>::Zero(2, 8);
  p.joints(0, 0) = 1;
  p.weights(0, 0) = 1;
  p.joints(1, 0) = 0;
  p.joints(1, 1) = 1;
  p.weights(1, 0) = p.weights(1, 1) = 0.3;
  scene.meshes.push_back({"mesh", {p}});
  io::GltfChannel turn;
  turn.node = 0;
  turn.path = io::GltfPath::kRotation;
  turn.interpolation = io::GltfInterpolation::kLinear;
  turn.times = {0, 1};
  turn.values.resize(2, 4);
  turn.values << 0, 0, 0, 1, 0, 0, std::sqrt(0.5), std::sqrt(0.5);
  scene.animations.push_back({"turn", {turn}});
  return scene;
}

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
