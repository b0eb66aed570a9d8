#include "core/gltf/gltf_evaluation.h"

#include <functional>

#include "core/gltf/gltf_sampling.h"

namespace marionette::gltf {
namespace {

struct Trs {
  Vec3 translation;
  Quat rotation;
  Vec3 scale;
};

Affine Compose(const Trs& trs) {
  Affine m = Affine::Identity();
  m.translate(trs.translation);
  m.rotate(trs.rotation);
  m.scale(trs.scale);
  return m;
}

}  // namespace

AffineList LocalTransforms(const io::GltfScene& scene, int animation, double t) {
  std::vector<Trs> trs;
  trs.reserve(scene.nodes.size());
  for (const io::GltfNode& node : scene.nodes)
    trs.push_back({node.translation, node.rotation, node.scale});
  if (animation >= 0) {
    for (const io::GltfChannel& channel :
         scene.animations[static_cast<size_t>(animation)].channels) {
      Trs& target = trs[static_cast<size_t>(channel.node)];
      switch (channel.path) {
        case io::GltfPath::kTranslation:
          target.translation = SampleVec3(channel, t);
          break;
        case io::GltfPath::kRotation:
          target.rotation = SampleRotation(channel, t);
          break;
        case io::GltfPath::kScale:
          target.scale = SampleVec3(channel, t);
          break;
      }
    }
  }
  AffineList locals;
  locals.reserve(scene.nodes.size());
  for (size_t n = 0; n < scene.nodes.size(); ++n) {
    const io::GltfNode& node = scene.nodes[n];
    locals.push_back(node.has_matrix ? Affine(node.matrix) : Compose(trs[n]));
  }
  return locals;
}

AffineList GlobalTransforms(const io::GltfScene& scene, const AffineList& locals) {
  AffineList globals(scene.nodes.size(), Affine::Identity());
  std::vector<char> done(scene.nodes.size(), 0);
  // Parents first; the reader guarantees a forest (no cycles), so the recursion ends.
  std::function<const Affine&(int)> global = [&](int n) -> const Affine& {
    const size_t i = static_cast<size_t>(n);
    if (!done[i]) {
      const int parent = scene.nodes[i].parent;
      globals[i] = parent < 0 ? locals[i] : global(parent) * locals[i];
      done[i] = 1;
    }
    return globals[i];
  };
  for (size_t n = 0; n < scene.nodes.size(); ++n) global(static_cast<int>(n));
  return globals;
}

AffineList JointMatrices(const io::GltfScene& scene, int skin, const AffineList& globals) {
  const io::GltfSkin& s = scene.skins[static_cast<size_t>(skin)];
  AffineList joints;
  joints.reserve(s.joints.size());
  for (size_t j = 0; j < s.joints.size(); ++j) {
    joints.push_back(globals[static_cast<size_t>(s.joints[j])] *
                     Affine(s.inverse_bind_matrices[j]));
  }
  return joints;
}

MatX3d PrimitivePositions(const io::GltfScene& scene, int node, int primitive,
                          const AffineList& globals) {
  const io::GltfNode& n = scene.nodes[static_cast<size_t>(node)];
  const io::GltfPrimitive& p =
      scene.meshes[static_cast<size_t>(n.mesh)].primitives[static_cast<size_t>(primitive)];
  MatX3d out(p.positions.rows(), 3);
  if (n.skin < 0 || p.weights.rows() != p.positions.rows()) {
    const Affine& g = globals[static_cast<size_t>(node)];
    for (Eigen::Index v = 0; v < p.positions.rows(); ++v) {
      out.row(v) = (g * Vec3(p.positions.row(v).transpose())).transpose();
    }
    return out;
  }
  const AffineList joints = JointMatrices(scene, n.skin, globals);
  for (Eigen::Index v = 0; v < p.positions.rows(); ++v) {
    const Vec3 rest = p.positions.row(v).transpose();
    const double total = p.weights.row(v).sum();
    if (!(total > 0)) {
      out.row(v) = rest.transpose();
      continue;
    }
    Eigen::Matrix4d blended = Eigen::Matrix4d::Zero();
    for (Eigen::Index k = 0; k < p.weights.cols(); ++k) {
      const double w = p.weights(v, k) / total;
      if (w != 0) blended += w * joints[static_cast<size_t>(p.joints(v, k))].matrix();
    }
    out.row(v) = (blended * rest.homogeneous()).head<3>().transpose();
  }
  return out;
}

}  // namespace marionette::gltf
