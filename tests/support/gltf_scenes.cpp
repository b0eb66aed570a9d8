#include "tests/support/gltf_scenes.h"

#include <cmath>
#include <string>

#include "core/image/encode_png.h"

namespace marionette::testing {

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

const std::vector<uint8_t> kQuadTexels = {255, 0, 0,   255, 0,   255, 0,   255,
                                          0,   0, 255, 255, 255, 255, 255, 255};

io::GltfScene TexturedQuadScene() {
  io::GltfScene scene;
  scene.nodes.resize(2);
  scene.nodes[0].name = "root";
  scene.nodes[1].name = "quad";
  scene.nodes[1].mesh = 0;
  scene.nodes[1].skin = 0;
  scene.scene_roots = {0, 1};
  io::GltfSkin skin;
  skin.joints = {0};
  skin.inverse_bind_matrices = {Eigen::Matrix4d::Identity()};
  scene.skins.push_back(skin);
  io::GltfPrimitive p;
  p.positions.resize(4, 3);
  p.positions << -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0;
  p.normals.resize(4, 3);
  p.normals.rowwise() = Vec3(0, 0, 1).transpose();
  p.uvs.resize(4, 2);
  p.uvs << 0, 1, 1, 1, 1, 0, 0, 0;
  p.triangles.resize(2, 3);
  p.triangles << 0, 1, 2, 0, 2, 3;
  p.joints.setZero(4, 8);
  p.weights.setZero(4, 8);
  p.weights.col(0).setOnes();
  p.material = 0;
  scene.meshes.push_back({"quad", {p}});
  io::GltfMaterial material;
  material.name = "checker";
  material.base_color_image = 0;
  scene.materials.push_back(material);
  io::GltfImage image;
  image.name = "checker";
  image.mime_type = "image/png";
  const std::string png = image::EncodePng(2, 2, kQuadTexels);
  image.bytes.assign(png.begin(), png.end());
  scene.images.push_back(image);
  return scene;
}

}  // namespace marionette::testing
