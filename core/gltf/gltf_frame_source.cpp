#include "core/gltf/gltf_frame_source.h"

#include <algorithm>

#include "core/gltf/gltf_evaluation.h"

namespace marionette::gltf {
namespace {

// Inverse bind matrix of each node as a joint (of `only`, or else the first skin listing it),
// identity otherwise.
AffineList InverseBinds(const io::GltfScene& scene, int only) {
  AffineList binds(scene.nodes.size(), Affine::Identity());
  std::vector<char> set(scene.nodes.size(), 0);
  for (size_t s = 0; s < scene.skins.size(); ++s) {
    if (only >= 0 && static_cast<int>(s) != only) continue;
    const io::GltfSkin& skin = scene.skins[s];
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      const size_t node = static_cast<size_t>(skin.joints[j]);
      if (!set[node]) binds[node] = Affine(skin.inverse_bind_matrices[j]);
      set[node] = 1;
    }
  }
  return binds;
}

// The joints of skin `skin`, ascending by node index.
std::vector<int> SkinJointNodes(const io::GltfScene& scene, int skin) {
  std::vector<int> joints = scene.skins[static_cast<size_t>(skin)].joints;
  std::sort(joints.begin(), joints.end());
  joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
  return joints;
}

}  // namespace

std::vector<int> JointNodes(const io::GltfScene& scene) {
  std::vector<int> joints;
  for (const io::GltfSkin& skin : scene.skins)
    joints.insert(joints.end(), skin.joints.begin(), skin.joints.end());
  std::sort(joints.begin(), joints.end());
  joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
  return joints;
}

GltfFrameSource::GltfFrameSource(const io::GltfScene& scene, int animation, int skin)
    : scene_(scene),
      animation_(animation),
      skin_(skin),
      joints_(skin < 0 ? JointNodes(scene) : SkinJointNodes(scene, skin)),
      inverse_binds_(InverseBinds(scene, skin)) {}

std::vector<io::EvalBone> GltfFrameSource::Bones() const {
  std::vector<io::EvalBone> bones;
  for (const int node : joints_) {
    int parent_bone = -1;
    for (int parent = scene_.nodes[static_cast<size_t>(node)].parent;
         parent >= 0 && parent_bone < 0;
         parent = scene_.nodes[static_cast<size_t>(parent)].parent) {
      const auto it = std::find(joints_.begin(), joints_.end(), parent);
      if (it != joints_.end()) parent_bone = static_cast<int>(it - joints_.begin());
    }
    bones.push_back({scene_.nodes[static_cast<size_t>(node)].name, parent_bone});
  }
  return bones;
}

std::vector<io::EvalMesh> GltfFrameSource::Meshes() const {
  std::vector<io::EvalMesh> meshes;
  for (size_t n = 0; n < scene_.nodes.size(); ++n) {
    const int mesh = scene_.nodes[n].mesh;
    if (mesh < 0 || (skin_ >= 0 && scene_.nodes[n].skin != skin_)) continue;
    const io::GltfMesh& m = scene_.meshes[static_cast<size_t>(mesh)];
    for (size_t p = 0; p < m.primitives.size(); ++p) {
      meshes.push_back({m.name, static_cast<int>(m.primitives[p].positions.rows()),
                        static_cast<int>(n), static_cast<int>(p)});
    }
  }
  return meshes;
}

frame::Frame GltfFrameSource::Rest(const frame::FrameOptions& options) const {
  return FromLocals(LocalTransforms(scene_, -1, 0), options);
}

frame::Frame GltfFrameSource::At(double t, const frame::FrameOptions& options) const {
  return FromLocals(LocalTransforms(scene_, animation_, t), options);
}

frame::Frame GltfFrameSource::FromLocals(const AffineList& locals,
                                         const frame::FrameOptions& options) const {
  const AffineList globals = GlobalTransforms(scene_, locals);
  frame::Frame frame;
  for (const int node : joints_) {
    const Affine& global = globals[static_cast<size_t>(node)];
    frame.transforms.push_back(global * inverse_binds_[static_cast<size_t>(node)]);
    frame.tips.push_back(global.translation());
  }
  if (!options.skin) return frame;
  for (const io::EvalMesh& mesh : Meshes()) {
    frame.positions.push_back(PrimitivePositions(scene_, mesh.node, mesh.primitive, globals));
  }
  return frame;
}

}  // namespace marionette::gltf
