#include "core/gltf/rig_gltf_scene.h"

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "core/base/parallel_for.h"
#include "core/frame/evaluate_frame.h"
#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::gltf {
namespace {

// rest_T(parent)⁻¹ · rest_T of bone i (rest_T of a root): the bone node's rest local transform.
Affine RestLocal(const rig::Skeleton& skeleton, int i) {
  const rig::Bone& bone = skeleton.bone(i);
  if (bone.parent < 0) return bone.rest_T;
  return skeleton.rest_inverse(bone.parent) * bone.rest_T;
}

void AddBoneNodes(const rig::Skeleton& skeleton, io::GltfScene* scene) {
  for (int i = 0; i < skeleton.size(); ++i) {
    const rig::Bone& bone = skeleton.bone(i);
    io::GltfNode node;
    node.name = bone.name;
    node.parent = bone.parent;
    const Affine local = RestLocal(skeleton, i);
    node.translation = local.translation();
    node.rotation = Quat(local.linear()).normalized();
    scene->nodes.push_back(node);
    if (bone.parent >= 0) {
      scene->nodes[static_cast<size_t>(bone.parent)].children.push_back(i);
    } else {
      scene->scene_roots.push_back(i);
    }
  }
}

// Weights of vertex v over glTF's 8 slots (two JOINTS/WEIGHTS sets): the 8 largest positive
// influences (ties: lower bone first), renormalised, since glTF weights are non-negative and sum
// to 1. A dense seed rig loses its small and negative weights here (docs/ARCHITECTURE.md);
// a vertex without positive influences: bone 0, weight 1.
void VertexInfluences(const rig::SkinWeights& weights, int v, io::GltfPrimitive* primitive) {
  const std::span<const int32_t> bones = weights.bones(v);
  const std::span<const double> w = weights.weights(v);
  std::vector<std::pair<double, int32_t>> kept;
  for (size_t k = 0; k < w.size(); ++k) {
    if (w[k] > 0) kept.emplace_back(w[k], bones[k]);
  }
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  if (kept.size() > 8) kept.resize(8);
  double sum = 0;
  for (const auto& [weight, bone] : kept) sum += weight;
  for (size_t slot = 0; slot < kept.size(); ++slot) {
    primitive->joints(v, static_cast<Eigen::Index>(slot)) = kept[slot].second;
    primitive->weights(v, static_cast<Eigen::Index>(slot)) = kept[slot].first / sum;
  }
  if (kept.empty()) primitive->weights(v, 0) = 1.0;
}

io::GltfPrimitive MeshPrimitive(const rig::Rig& rig) {
  io::GltfPrimitive primitive;
  primitive.positions = rig.mesh.vertices;
  primitive.triangles = rig.mesh.triangles;
  primitive.normals = rig.mesh.normals;
  for (Eigen::Index v = 0; v < primitive.normals.rows(); ++v) {
    if (primitive.normals.row(v).squaredNorm() == 0) primitive.normals.row(v) << 0, 1, 0;
  }
  if (!rig.has_weights()) return primitive;
  const Eigen::Index n = rig.mesh.vertices.rows();
  primitive.joints.setZero(n, 8);
  primitive.weights.setZero(n, 8);
  for (int v = 0; v < static_cast<int>(n); ++v) VertexInfluences(rig.weights, v, &primitive);
  return primitive;
}

// Skin 0: every bone, so that importers see the bones as a skeleton even without a mesh.
void AddSkin(const rig::Rig& rig, io::GltfScene* scene) {
  io::GltfSkin skin;
  skin.name = rig.name;
  for (int i = 0; i < rig.skeleton.size(); ++i) {
    skin.joints.push_back(i);
    skin.inverse_bind_matrices.push_back(rig.skeleton.rest_inverse(i).matrix());
  }
  skin.skeleton = scene->scene_roots.empty() ? -1 : scene->scene_roots.front();
  scene->skins.push_back(std::move(skin));
}

void AddMesh(const rig::Rig& rig, io::GltfScene* scene) {
  io::GltfMesh mesh;
  mesh.name = rig.name;
  mesh.primitives.push_back(MeshPrimitive(rig));
  scene->meshes.push_back(std::move(mesh));
  io::GltfNode node;
  node.name = rig.name;
  node.mesh = 0;
  if (rig.has_weights()) node.skin = 0;
  scene->scene_roots.push_back(static_cast<int>(scene->nodes.size()));
  scene->nodes.push_back(node);
}

// Work per chunk of the baking's ParallelFor: a frame's FK costs microseconds, a bone's channel
// about 50 ns a frame, so small animations stay on one thread.
constexpr int kFramesPerChunk = 64;
constexpr int kBonesPerChunk = 8;

// The frames' times (seconds) the animation is baked at.
std::vector<double> BakeTimes(const animation::TimeRange& range) {
  std::vector<double> times;
  for (int f = std::max(0, range.start_frame); f <= range.end_frame; ++f) {
    times.push_back(f / range.fps);
  }
  return times;
}

// A channel of `node` keyed at `times`, its values (#times by `columns`) still to be set.
io::GltfChannel EmptyChannel(int node, io::GltfPath path, const std::vector<double>& times,
                             int columns) {
  io::GltfChannel channel;
  channel.node = node;
  channel.path = path;
  channel.times = times;
  channel.values.resize(static_cast<Eigen::Index>(times.size()), columns);
  return channel;
}

// The rotation of `bone` at each baked frame (times[k] is frames[k]'s time).
io::GltfChannel RotationChannel(const rig::Skeleton& skeleton, int bone,
                                const std::vector<double>& times,
                                const std::vector<frame::Frame>& frames) {
  io::GltfChannel channel = EmptyChannel(bone, io::GltfPath::kRotation, times, 4);
  const Mat3 rest = RestLocal(skeleton, bone).linear();
  Quat previous = Quat::Identity();
  for (size_t k = 0; k < times.size(); ++k) {
    const Mat3 r = kinematics::EulerAnglesToRotation(frames[k].xzx[static_cast<size_t>(bone)]);
    Quat q = Quat(rest * r).normalized();
    if (k > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();
    const auto row = static_cast<Eigen::Index>(k);
    for (int c = 0; c < 4; ++c) channel.values(row, c) = q.coeffs()[c];  // x, y, z, w
    previous = q;
  }
  return channel;
}

io::GltfChannel TranslationChannel(const io::GltfNode& root, int node,
                                   const std::vector<double>& times,
                                   const std::vector<frame::Frame>& frames) {
  io::GltfChannel channel = EmptyChannel(node, io::GltfPath::kTranslation, times, 3);
  for (size_t k = 0; k < times.size(); ++k) {
    const Vec3 at = root.translation + frames[k].root_translation;
    for (int c = 0; c < 3; ++c) channel.values(static_cast<Eigen::Index>(k), c) = at[c];
  }
  return channel;
}

void AddAnimation(const rig::Rig& rig, const animation::Clip& clip,
                  const animation::TimeRange& range, io::GltfScene* scene) {
  const std::vector<double> times = BakeTimes(range);
  if (times.empty()) return;
  // Frames split by sample, then channels by bone, over threads (ParallelFor): each writes its
  // own entry, so the scene does not depend on the thread count.
  std::vector<frame::Frame> frames(times.size());
  ParallelFor(static_cast<int>(times.size()), kFramesPerChunk, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      frames[static_cast<size_t>(k)] =
          frame::EvaluateFrame(rig, clip, times[static_cast<size_t>(k)]);
    }
  });
  std::vector<int> keyed;  // bones with keys, in the clip's order
  for (const animation::Track& track : clip.tracks) {
    if (!track.keys.empty()) keyed.push_back(track.bone);
  }
  io::GltfAnimation animation;
  animation.name = clip.name.empty() ? "clip" : clip.name;
  animation.channels.resize(keyed.size());
  ParallelFor(static_cast<int>(keyed.size()), kBonesPerChunk, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      animation.channels[static_cast<size_t>(i)] =
          RotationChannel(rig.skeleton, keyed[static_cast<size_t>(i)], times, frames);
    }
  });
  if (!clip.root_translation.empty()) {
    for (int i = 0; i < rig.skeleton.size(); ++i) {
      if (rig.skeleton.bone(i).parent >= 0) continue;
      const io::GltfNode& root = scene->nodes[static_cast<size_t>(i)];
      animation.channels.push_back(TranslationChannel(root, i, times, frames));
    }
  }
  if (!animation.channels.empty()) scene->animations.push_back(std::move(animation));
}

}  // namespace

io::GltfScene RigGltfScene(const rig::Rig& rig, const animation::Clip& clip,
                           const animation::TimeRange& range) {
  io::GltfScene scene;
  AddBoneNodes(rig.skeleton, &scene);
  AddSkin(rig, &scene);
  if (rig.has_mesh()) AddMesh(rig, &scene);
  AddAnimation(rig, clip, range, &scene);
  return scene;
}

}  // namespace marionette::gltf
