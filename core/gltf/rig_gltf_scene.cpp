#include "core/gltf/rig_gltf_scene.h"

#include <algorithm>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "core/base/parallel_for.h"
#include "core/frame/evaluate_frame.h"
#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::gltf {
namespace {

// rest_T(parent)⁻¹ · rest_T of bone i (rest_T of a root).
Affine RestLocal(const rig::Skeleton& skeleton, int i) {
  const rig::Bone& bone = skeleton.bone(i);
  if (bone.parent < 0) return bone.rest_T;
  return skeleton.rest_inverse(bone.parent) * bone.rest_T;
}

// The scale axes of bone i (identity for a root's parent, i = −1).
Quat ScaleAxes(const rig::Skeleton& skeleton, int i) {
  return i < 0 ? Quat::Identity() : skeleton.bone(i).scale_axes.normalized();
}

// What bone i's node local transform is made of: its translation is `at + along · d` for a bone
// translation d, its rotation `left ⊗ q ⊗ right` for a bone rotation q (node frame = rest_T · Q,
// Q the scale axes: local = Q_pᵀ · RestLocal · [R · K | d] · Q).
struct NodeMaps {
  Vec3 at = Vec3::Zero();
  Mat3 along = Mat3::Identity();
  Quat left = Quat::Identity(), right = Quat::Identity();
};

NodeMaps MapsOf(const rig::Skeleton& skeleton, int i) {
  const Affine local = RestLocal(skeleton, i);
  const Mat3 parent_axes = ScaleAxes(skeleton, skeleton.bone(i).parent).toRotationMatrix();
  NodeMaps m;
  m.at = parent_axes.transpose() * local.translation();
  m.along = parent_axes.transpose() * local.linear();
  m.left = Quat(m.along).normalized();
  m.right = ScaleAxes(skeleton, i);
  return m;
}

void AddBoneNodes(const rig::Skeleton& skeleton, io::GltfScene* scene) {
  for (int i = 0; i < skeleton.size(); ++i) {
    const rig::Bone& bone = skeleton.bone(i);
    io::GltfNode node;
    node.name = bone.name;
    node.parent = bone.parent;
    const NodeMaps m = MapsOf(skeleton, i);
    node.translation = m.at;
    node.rotation = (m.left * m.right).normalized();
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
    const Affine frame = rig.skeleton.bone(i).rest_T * ScaleAxes(rig.skeleton, i);
    skin.inverse_bind_matrices.push_back(frame.inverse(Eigen::Isometry).matrix());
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

// The one glTF interpolation of keys whose segments all use `interpolation(k)` (the last key's
// is never used), or nothing when they differ or one has no glTF form (`exact` false for it).
template <typename Keys, typename Of>
std::optional<io::GltfInterpolation> OneInterpolation(const Keys& keys, Of interpolation) {
  std::optional<io::GltfInterpolation> one;
  for (size_t k = 0; k + 1 < std::max<size_t>(keys.size(), 2); ++k) {
    const std::optional<io::GltfInterpolation> i =
        k < keys.size() ? interpolation(keys[k]) : std::optional(io::GltfInterpolation::kLinear);
    if (!i || (one && *one != *i)) return std::nullopt;
    one = i;
  }
  return one;
}

std::optional<io::GltfInterpolation> QuaternionInterpolation(animation::Interpolation i) {
  switch (i) {
    case animation::Interpolation::kStep:
      return io::GltfInterpolation::kStep;
    case animation::Interpolation::kCubicSpline:
      return io::GltfInterpolation::kCubicSpline;
    default:
      return io::GltfInterpolation::kLinear;  // Catmull-Rom and Bézier sample as slerp
  }
}

std::optional<io::GltfInterpolation> VectorInterpolation(animation::Interpolation i) {
  switch (i) {
    case animation::Interpolation::kStep:
      return io::GltfInterpolation::kStep;
    case animation::Interpolation::kLinear:
      return io::GltfInterpolation::kLinear;
    case animation::Interpolation::kCubicSpline:
      return io::GltfInterpolation::kCubicSpline;
    default:
      return std::nullopt;  // Catmull-Rom on vectors: baked
  }
}

// Keys glTF can hold as they are: times ≥ 0 (glTF's rule) and one interpolation.
template <typename Keys, typename Of>
std::optional<io::GltfInterpolation> Writable(const Keys& keys, Of interpolation) {
  if (keys.empty() || keys.front().time < 0) return std::nullopt;
  return OneInterpolation(keys, interpolation);
}

// A channel of `node` with `keys` (times and, per key, `rows` rows: 1, or 3 for CUBICSPLINE's
// in-tangent, value, out-tangent) of `columns` values each, set by `fill(key, row, values)`.
template <typename Keys, typename Fill>
io::GltfChannel KeyedChannel(int node, io::GltfPath path, io::GltfInterpolation interpolation,
                             const Keys& keys, int columns, Fill fill) {
  const int rows = interpolation == io::GltfInterpolation::kCubicSpline ? 3 : 1;
  io::GltfChannel channel;
  channel.node = node;
  channel.path = path;
  channel.interpolation = interpolation;
  channel.values.resize(static_cast<Eigen::Index>(keys.size()) * rows, columns);
  for (size_t k = 0; k < keys.size(); ++k) {
    channel.times.push_back(keys[k].time);
    for (int r = 0; r < rows; ++r) {
      Eigen::VectorXd values(columns);
      fill(keys[k], rows == 1 ? 1 : r, &values);
      channel.values.row(static_cast<Eigen::Index>(k) * rows + r) = values.transpose();
    }
  }
  return channel;
}

// A quaternion track's keys as the node's rotation channel: left ⊗ q ⊗ right for every key and
// tangent (row 0: in-tangent, 1: value, 2: out-tangent).
io::GltfChannel QuaternionChannel(const animation::Track& track, const NodeMaps& m,
                                  io::GltfInterpolation interpolation) {
  const bool cubic = interpolation == io::GltfInterpolation::kCubicSpline;
  return KeyedChannel(
      track.bone, io::GltfPath::kRotation, interpolation, track.keys, 4,
      [&](const animation::Key& key, int row, Eigen::VectorXd* values) {
        const Vec4& v = row == 0 ? key.in_tangent : row == 2 ? key.out_tangent : key.rotation;
        Quat q = m.left * Quat(v[3], v[0], v[1], v[2]) * m.right;
        if (!cubic) q.normalize();
        *values = q.coeffs();
      });
}

// A translation or scale track's keys as the node's channel (translation: at + along · d).
io::GltfChannel VectorChannel(const animation::VectorTrack& track, const NodeMaps& m, bool scale,
                              io::GltfInterpolation interpolation) {
  return KeyedChannel(
      track.bone, scale ? io::GltfPath::kScale : io::GltfPath::kTranslation, interpolation,
      track.keys, 3, [&](const animation::VectorKey& key, int row, Eigen::VectorXd* values) {
        const Vec3& v = row == 0 ? key.in_tangent : row == 2 ? key.out_tangent : key.value;
        *values = scale ? v : Vec3((row == 1 ? m.at : Vec3::Zero()) + m.along * v);
      });
}

// The rotation of `bone` at each baked frame (times[k] is frames[k]'s time).
io::GltfChannel BakedRotation(const NodeMaps& m, int bone, const std::vector<double>& times,
                              const std::vector<frame::Frame>& frames) {
  io::GltfChannel channel = EmptyChannel(bone, io::GltfPath::kRotation, times, 4);
  Quat previous = Quat::Identity();
  for (size_t k = 0; k < times.size(); ++k) {
    const Mat3 r = kinematics::EulerAnglesToRotation(frames[k].xzx[static_cast<size_t>(bone)]);
    Quat q = (m.left * Quat(r) * m.right).normalized();
    if (k > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();
    channel.values.row(static_cast<Eigen::Index>(k)) = q.coeffs().transpose();  // x, y, z, w
    previous = q;
  }
  return channel;
}

// The translation (scale) of `bone`'s node at each baked frame: its bone translation mapped,
// plus the root translation for a root.
io::GltfChannel BakedVector(const rig::Skeleton& skeleton, const NodeMaps& m, int bone, bool scale,
                            const std::vector<double>& times,
                            const std::vector<frame::Frame>& frames) {
  io::GltfChannel channel =
      EmptyChannel(bone, scale ? io::GltfPath::kScale : io::GltfPath::kTranslation, times, 3);
  const size_t b = static_cast<size_t>(bone);
  for (size_t k = 0; k < times.size(); ++k) {
    const frame::Frame& f = frames[k];
    Vec3 v;
    if (scale) {
      v = f.scales.empty() ? Vec3::Ones() : f.scales[b];
    } else {
      v = m.at + m.along * (f.translations.empty() ? Vec3::Zero() : f.translations[b]);
      if (skeleton.bone(bone).parent < 0) v += f.root_translation;
    }
    channel.values.row(static_cast<Eigen::Index>(k)) = v.transpose();
  }
  return channel;
}

// What the animation needs per bone: its channels, key for key where glTF holds the track's
// keys, else baked at the frames.
struct BoneChannels {
  const animation::Track* rotation = nullptr;
  const animation::VectorTrack* translation = nullptr;
  const animation::VectorTrack* scale = nullptr;
  bool root_moves = false;  // a root under the clip's root translation
};

std::vector<io::GltfChannel> ChannelsOf(const rig::Skeleton& skeleton, int bone,
                                        const BoneChannels& c, const std::vector<double>& times,
                                        const std::vector<frame::Frame>& frames) {
  std::vector<io::GltfChannel> out;
  const NodeMaps m = MapsOf(skeleton, bone);
  if (c.rotation != nullptr) {
    const auto i = c.rotation->quaternion
                       ? Writable(c.rotation->keys,
                                  [](const animation::Key& k) {
                                    return QuaternionInterpolation(k.interpolation);
                                  })
                       : std::nullopt;
    out.push_back(i ? QuaternionChannel(*c.rotation, m, *i)
                    : BakedRotation(m, bone, times, frames));
  }
  const auto vector_interpolation = [](const animation::VectorKey& k) {
    return VectorInterpolation(k.interpolation);
  };
  if (c.translation != nullptr || c.root_moves) {
    const auto i = c.translation != nullptr && !c.root_moves
                       ? Writable(c.translation->keys, vector_interpolation)
                       : std::nullopt;
    out.push_back(i ? VectorChannel(*c.translation, m, false, *i)
                    : BakedVector(skeleton, m, bone, false, times, frames));
  }
  if (c.scale != nullptr) {
    const auto i = Writable(c.scale->keys, vector_interpolation);
    out.push_back(i ? VectorChannel(*c.scale, m, true, *i)
                    : BakedVector(skeleton, m, bone, true, times, frames));
  }
  return out;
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
  const int n = rig.skeleton.size();
  std::vector<BoneChannels> bones(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    BoneChannels& c = bones[static_cast<size_t>(i)];
    const animation::Track* track = clip.FindTrack(i);
    c.rotation = track != nullptr && !track->keys.empty() ? track : nullptr;
    c.translation = clip.FindTranslation(i);
    c.scale = clip.FindScale(i);
    c.root_moves = rig.skeleton.bone(i).parent < 0 && !clip.root_translation.empty();
  }
  std::vector<std::vector<io::GltfChannel>> channels(static_cast<size_t>(n));
  ParallelFor(n, kBonesPerChunk, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      channels[static_cast<size_t>(i)] =
          ChannelsOf(rig.skeleton, i, bones[static_cast<size_t>(i)], times, frames);
    }
  });
  io::GltfAnimation animation;
  animation.name = clip.name.empty() ? "clip" : clip.name;
  for (std::vector<io::GltfChannel>& list : channels) {
    for (io::GltfChannel& channel : list) animation.channels.push_back(std::move(channel));
  }
  if (!animation.channels.empty()) scene->animations.push_back(std::move(animation));
}

}  // namespace

void AddClipAnimation(const rig::Rig& rig, const animation::Clip& clip,
                      const animation::TimeRange& range, io::GltfScene* scene) {
  AddAnimation(rig, clip, range, scene);
}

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
