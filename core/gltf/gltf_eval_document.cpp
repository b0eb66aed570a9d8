#include "core/gltf/gltf_eval_document.h"

#include <algorithm>

#include "core/gltf/gltf_evaluation.h"

namespace marionette::gltf {
namespace {

// Inverse bind matrix of each node as a joint (the first skin listing it), identity otherwise.
AffineList InverseBinds(const io::GltfScene& scene) {
  AffineList binds(scene.nodes.size(), Affine::Identity());
  std::vector<char> set(scene.nodes.size(), 0);
  for (const io::GltfSkin& skin : scene.skins) {
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      const size_t node = static_cast<size_t>(skin.joints[j]);
      if (!set[node]) binds[node] = Affine(skin.inverse_bind_matrices[j]);
      set[node] = 1;
    }
  }
  return binds;
}

io::EvalSample Sample(const io::GltfScene& scene, const std::vector<int>& joints,
                      const std::vector<io::EvalMesh>& meshes, const AffineList& locals, int stride,
                      bool with_vertices) {
  const AffineList globals = GlobalTransforms(scene, locals);
  const AffineList binds = InverseBinds(scene);
  io::EvalSample sample;
  for (int node : joints) {
    const Affine& global = globals[static_cast<size_t>(node)];
    sample.bone_transforms.push_back(global * binds[static_cast<size_t>(node)]);
    sample.tips.push_back(global.translation());
  }
  if (!with_vertices) return sample;
  for (const io::EvalMesh& mesh : meshes) {
    const MatX3d all = PrimitivePositions(scene, mesh.node, mesh.primitive, globals);
    MatX3d every((all.rows() + stride - 1) / stride, 3);
    for (Eigen::Index i = 0; i < every.rows(); ++i) every.row(i) = all.row(i * stride);
    sample.positions.push_back(std::move(every));
  }
  return sample;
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

io::EvalDocument GltfEvalDocument(const io::GltfScene& scene, const std::string& input_name,
                                  int animation, const std::vector<double>& times, int stride,
                                  bool with_vertices) {
  io::EvalDocument document;
  document.input = input_name;
  document.stride = stride;
  document.with_vertices = with_vertices;
  const std::vector<int> joints = JointNodes(scene);
  for (int node : joints) {
    int parent = scene.nodes[static_cast<size_t>(node)].parent;
    int parent_bone = -1;
    for (; parent >= 0 && parent_bone < 0;
         parent = scene.nodes[static_cast<size_t>(parent)].parent) {
      const auto it = std::find(joints.begin(), joints.end(), parent);
      if (it != joints.end()) parent_bone = static_cast<int>(it - joints.begin());
    }
    document.bones.push_back({scene.nodes[static_cast<size_t>(node)].name, parent_bone});
  }
  for (size_t n = 0; n < scene.nodes.size(); ++n) {
    const int mesh = scene.nodes[n].mesh;
    if (mesh < 0) continue;
    const io::GltfMesh& m = scene.meshes[static_cast<size_t>(mesh)];
    for (size_t p = 0; p < m.primitives.size(); ++p) {
      document.meshes.push_back({m.name, static_cast<int>(m.primitives[p].positions.rows()),
                                 static_cast<int>(n), static_cast<int>(p)});
    }
  }
  if (times.empty()) {
    document.samples.push_back(Sample(scene, joints, document.meshes, LocalTransforms(scene, -1, 0),
                                      stride, with_vertices));
    document.samples.back().rest = true;
  }
  for (double t : times) {
    document.samples.push_back(Sample(scene, joints, document.meshes,
                                      LocalTransforms(scene, animation, t), stride, with_vertices));
    document.samples.back().time = t;
  }
  return document;
}

}  // namespace marionette::gltf
