#include "core/gltf/rig_gltf_scene.h"

#include <algorithm>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/animation/adaptive_keys.h"
#include "core/animation/sample_track.h"
#include "core/animation/sample_vector_track.h"
#include "core/base/parallel_for.h"
#include "core/frame/evaluate_frame.h"
#include "core/gltf/gltf_evaluation.h"
#include "core/image/encode_png.h"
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
  primitive.uvs = rig.mesh.uvs;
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

// The part of `whole` made of triangles [first, first + count), all of one material, with only
// the vertices they use, in their order in `whole`.
io::GltfPrimitive MaterialPart(const io::GltfPrimitive& whole, int first, int count, int material) {
  std::vector<int> renumbered(static_cast<size_t>(whole.positions.rows()), -1);
  for (int f = first; f < first + count; ++f) {
    for (int k = 0; k < 3; ++k) renumbered[static_cast<size_t>(whole.triangles(f, k))] = 0;
  }
  std::vector<int> kept;
  for (size_t v = 0; v < renumbered.size(); ++v) {
    if (renumbered[v] < 0) continue;
    renumbered[v] = static_cast<int>(kept.size());
    kept.push_back(static_cast<int>(v));
  }
  io::GltfPrimitive part;
  part.material = material;
  const auto rows = [&](const auto& m) -> std::decay_t<decltype(m)> {
    if (m.rows() != whole.positions.rows()) return m.topRows(0);
    return m(kept, Eigen::all);
  };
  part.positions = rows(whole.positions);
  part.normals = rows(whole.normals);
  part.uvs = rows(whole.uvs);
  part.joints = rows(whole.joints);
  part.weights = rows(whole.weights);
  part.triangles.resize(count, 3);
  for (int t = 0; t < count; ++t) {
    for (int k = 0; k < 3; ++k) {
      part.triangles(t, k) = renumbered[static_cast<size_t>(whole.triangles(first + t, k))];
    }
  }
  return part;
}

// The rig's mesh as glTF primitives: one per run of consecutive triangles of one material (one in
// all when they all use one, or have none). A mesh imported from primitives of their own vertices
// (glTF's, or assimp's meshes of an FBX file) comes back as those primitives, vertex for vertex.
std::vector<io::GltfPrimitive> MeshPrimitives(const rig::Rig& rig) {
  io::GltfPrimitive whole = MeshPrimitive(rig);
  const std::vector<int>& materials = rig.mesh.triangle_materials;
  const int faces = rig.mesh.triangle_count();
  const bool one = materials.size() != static_cast<size_t>(faces) || faces == 0 ||
                   std::all_of(materials.begin(), materials.end(),
                               [&](int m) { return m == materials.front(); });
  if (one) {
    whole.material =
        materials.size() == static_cast<size_t>(faces) && faces > 0 ? materials[0] : -1;
    return {std::move(whole)};
  }
  std::vector<io::GltfPrimitive> parts;
  for (int first = 0; first < faces;) {
    int end = first + 1;
    while (end < faces &&
           materials[static_cast<size_t>(end)] == materials[static_cast<size_t>(first)]) {
      ++end;
    }
    parts.push_back(MaterialPart(whole, first, end - first, materials[static_cast<size_t>(first)]));
    first = end;
  }
  return parts;
}

std::optional<io::GltfImage> ExportedImage(const rig::Texture& texture) {
  io::GltfImage out;
  out.name = texture.name;
  out.mime_type = texture.mime_type;
  if (!out.mime_type.empty()) {
    out.bytes = texture.encoded;
    return out;
  }
  if (texture.image.empty()) return std::nullopt;
  const std::string png =
      image::EncodePng(texture.image.width, texture.image.height, texture.image.pixels);
  if (png.empty()) return std::nullopt;
  out.mime_type = "image/png";
  out.bytes.assign(png.begin(), png.end());
  return out;
}

// The rig's materials and their images. Without texture coordinates on every vertex, no material
// samples an image (glTF requires TEXCOORD_0 where a texture is bound).
void AddMaterials(const rig::Rig& rig, io::GltfScene* scene) {
  const bool has_uvs = rig.has_mesh() && rig.mesh.uvs.rows() == rig.mesh.vertices.rows();
  std::vector<int> image_of_texture;
  for (const std::shared_ptr<const rig::Texture>& texture : rig.textures) {
    std::optional<io::GltfImage> image =
        has_uvs && texture != nullptr ? ExportedImage(*texture) : std::nullopt;
    image_of_texture.push_back(image ? static_cast<int>(scene->images.size()) : -1);
    if (image) scene->images.push_back(std::move(*image));
  }
  for (const rig::Material& source : rig.materials) {
    io::GltfMaterial material;
    material.name = source.name;
    material.base_color = source.base_color;
    if (source.texture >= 0 && static_cast<size_t>(source.texture) < image_of_texture.size()) {
      material.base_color_image = image_of_texture[static_cast<size_t>(source.texture)];
    }
    scene->materials.push_back(std::move(material));
  }
}

void AddMesh(const rig::Rig& rig, io::GltfScene* scene) {
  AddMaterials(rig, scene);
  io::GltfMesh mesh;
  mesh.name = rig.name;
  mesh.primitives = MeshPrimitives(rig);
  for (io::GltfPrimitive& p : mesh.primitives) {
    if (p.material >= static_cast<int>(scene->materials.size())) p.material = -1;
  }
  scene->meshes.push_back(std::move(mesh));
  io::GltfNode node;
  node.name = rig.name;
  node.mesh = 0;
  if (rig.has_weights()) node.skin = 0;
  scene->scene_roots.push_back(static_cast<int>(scene->nodes.size()));
  scene->nodes.push_back(node);
}

// Bones per chunk of the baking's ParallelFor: a bone's channel costs about 50 ns a frame baked
// (far more fitted), so small rigs stay on one thread.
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

std::optional<io::GltfInterpolation> VectorInterpolation(animation::Interpolation i) {
  switch (i) {
    case animation::Interpolation::kStep:
      return io::GltfInterpolation::kStep;
    case animation::Interpolation::kLinear:
      return io::GltfInterpolation::kLinear;
    case animation::Interpolation::kCubicSpline:
      return io::GltfInterpolation::kCubicSpline;
    default:
      return std::nullopt;  // Catmull-Rom and Bézier on vectors
  }
}

// A quaternion track's: Catmull-Rom and Bézier keys sample as slerp, glTF's LINEAR.
std::optional<io::GltfInterpolation> QuaternionInterpolation(animation::Interpolation i) {
  return VectorInterpolation(i).value_or(io::GltfInterpolation::kLinear);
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

// The rotation of `track` at t as its node's (left ⊗ r ⊗ right, unit; x, y, z, w), slerped
// between keys, its error the angle (radians) times `reach` (the farthest a point the bone
// moves can be from its joint).
animation::AdaptiveCurve RotationCurve(const animation::Track& track, const NodeMaps& m,
                                       double reach) {
  const auto quat = [](const Eigen::VectorXd& v) { return Quat(v[3], v[0], v[1], v[2]); };
  animation::AdaptiveCurve curve;
  curve.value = [&track, &m](double t) {
    const Quat r = track.quaternion
                       ? animation::SampleTrackRotation(track, t)
                       : Quat(kinematics::EulerAnglesToRotation(animation::SampleTrack(track, t)));
    return Eigen::VectorXd((m.left * r * m.right).normalized().coeffs());
  };
  curve.lerp = [quat](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double s) {
    return Eigen::VectorXd(quat(a).slerp(s, quat(b)).coeffs());
  };
  curve.error = [quat, reach](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return quat(a).angularDistance(quat(b)) * reach;
  };
  return curve;
}

// The translation (scale) of a bone's node at t: its track's value mapped (translation: at +
// along · d, plus the clip's root translation for a root under it), linear between keys. A
// translation's error is its distance, which moves every point below by as much; a scale's is
// its difference times `reach`.
animation::AdaptiveCurve VectorCurve(const animation::Clip& clip,
                                     const animation::VectorTrack* track, const NodeMaps& m,
                                     bool scale, bool root_moves, double reach) {
  animation::AdaptiveCurve curve;
  curve.value = [&clip, track, &m, scale, root_moves](double t) {
    if (scale) return Eigen::VectorXd(animation::SampleVectorKeys(track->keys, t));
    Vec3 v = m.at + m.along * (track != nullptr ? animation::SampleVectorKeys(track->keys, t)
                                                : Vec3::Zero());
    if (root_moves) v += animation::SampleRootTranslation(clip, t);
    return Eigen::VectorXd(v);
  };
  curve.lerp = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double s) {
    return Eigen::VectorXd(a + s * (b - a));
  };
  curve.error = [scale, reach](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a - b).norm() * (scale ? reach : 1.0);
  };
  return curve;
}

// `curve` baked as LINEAR keys of `bone`'s `path` channel: with a tolerance (> 0) placed
// adaptively from `times` (fitted to 80% of it: the checks are 8 a segment, not every time), else
// a key at each of `times`. Rotations are kept in one hemisphere from key to key.
io::GltfChannel BakedChannel(const animation::AdaptiveCurve& curve, int bone, io::GltfPath path,
                             const std::vector<double>& times, double tolerance) {
  animation::AdaptiveKeys keys;
  if (tolerance > 0) {
    keys = animation::FitAdaptiveKeys(times, curve, 0.8 * tolerance);
  } else {
    keys.times = times;
    for (double t : times) keys.values.push_back(curve.value(t));
  }
  const bool rotation = path == io::GltfPath::kRotation;
  io::GltfChannel channel = EmptyChannel(bone, path, keys.times, rotation ? 4 : 3);
  for (size_t k = 0; k < keys.times.size(); ++k) {
    Eigen::VectorXd v = keys.values[k];
    if (rotation && k > 0 && v.dot(channel.values.row(static_cast<Eigen::Index>(k) - 1)) < 0) {
      v = -v;
    }
    channel.values.row(static_cast<Eigen::Index>(k)) = v.transpose();
  }
  return channel;
}

// The farthest a point that bone i moves (its tip, the vertices it weights and, folded up, its
// descendants' points) is from its joint at rest: what turns an angle into a distance.
std::vector<double> Reaches(const rig::Rig& rig) {
  const rig::Skeleton& s = rig.skeleton;
  std::vector<double> reach(static_cast<size_t>(s.size()), 0.0);
  const auto head = [&](int i) { return s.bone(i).rest_T.translation(); };
  if (rig.has_mesh() && rig.has_weights()) {
    for (int v = 0; v < rig.weights.vertex_count(); ++v) {
      const Vec3 p = rig.mesh.vertices.row(v).transpose();
      const std::span<const int32_t> bones = rig.weights.bones(v);
      for (int32_t b : bones) {
        double& r = reach[static_cast<size_t>(b)];
        r = std::max(r, (p - head(b)).norm());
      }
    }
  }
  for (int i = s.size() - 1; i >= 0; --i) {  // children after parents: fold up
    const rig::Bone& b = s.bone(i);
    double& r = reach[static_cast<size_t>(i)];
    r = std::max(r, (b.rest_T * Vec3(b.length, 0, 0) - head(i)).norm());
    for (int child : s.Children(i)) {
      r = std::max(r, (head(child) - head(i)).norm() + reach[static_cast<size_t>(child)]);
    }
  }
  return reach;
}

// For each bone, the most bones on one root-to-leaf chain through it: the errors of the bones
// on a chain add up at its end, so a bone's share of the tolerance is 1 / this.
std::vector<int> ChainLengths(const rig::Skeleton& s) {
  const size_t n = static_cast<size_t>(s.size());
  std::vector<int> depth(n, 1), height(n, 1), length(n);
  for (int i = 0; i < s.size(); ++i) {  // parents before children
    const int p = s.bone(i).parent;
    if (p >= 0) depth[static_cast<size_t>(i)] = depth[static_cast<size_t>(p)] + 1;
  }
  for (int i = s.size() - 1; i >= 0; --i) {
    const int p = s.bone(i).parent;
    if (p >= 0) {
      height[static_cast<size_t>(p)] =
          std::max(height[static_cast<size_t>(p)], height[static_cast<size_t>(i)] + 1);
    }
  }
  for (size_t i = 0; i < n; ++i) length[i] = depth[i] + height[i] - 1;
  return length;
}

// What the animation needs per bone: its channels, key for key where glTF holds the track's
// keys, else baked at the frames (or adaptively, with a tolerance: budget > 0).
struct BoneChannels {
  const animation::Track* rotation = nullptr;
  const animation::VectorTrack* translation = nullptr;
  const animation::VectorTrack* scale = nullptr;
  bool root_moves = false;  // a root under the clip's root translation
  const animation::Clip* clip = nullptr;
  double budget = 0;  // > 0: the adaptive bake's tolerance for this bone's baked channels
  double reach = 0;   // Reaches
};

// The channel of a translation or scale track as its keys are (one glTF interpolation), or as the
// cubic spline that is the same curve; nullopt when neither holds it.
std::optional<io::GltfChannel> KeyedVector(const animation::VectorTrack& track, const NodeMaps& m,
                                           bool scale) {
  const auto interpolation = [](const animation::VectorKey& k) {
    return VectorInterpolation(k.interpolation);
  };
  if (const auto i = Writable(track.keys, interpolation)) return VectorChannel(track, m, scale, *i);
  if (track.keys.empty() || track.keys.front().time < 0) return std::nullopt;
  std::optional<std::vector<animation::VectorKey>> cubic = animation::AsCubicSplineKeys(track.keys);
  if (!cubic) return std::nullopt;
  return VectorChannel({track.bone, std::move(*cubic)}, m, scale,
                       io::GltfInterpolation::kCubicSpline);
}

// *frame_keys gets the keys a bake at every frame would write for them.
std::vector<io::GltfChannel> ChannelsOf(const rig::Skeleton& skeleton, int bone,
                                        const BoneChannels& c, const std::vector<double>& times,
                                        int* frame_keys) {
  const NodeMaps m = MapsOf(skeleton, bone);
  const auto rotation_interpolation = [](const animation::Key& k) {
    return QuaternionInterpolation(k.interpolation);
  };
  const std::optional<io::GltfInterpolation> rotation_keyed =
      c.rotation != nullptr && c.rotation->quaternion
          ? Writable(c.rotation->keys, rotation_interpolation)
          : std::nullopt;
  const bool moves = c.translation != nullptr || c.root_moves;
  std::optional<io::GltfChannel> translation = c.translation != nullptr && !c.root_moves
                                                   ? KeyedVector(*c.translation, m, false)
                                                   : std::nullopt;
  std::optional<io::GltfChannel> scale =
      c.scale != nullptr ? KeyedVector(*c.scale, m, true) : std::nullopt;
  // The bone's share of the tolerance, split among the channels baked adaptively.
  const int baked = (c.rotation != nullptr && !rotation_keyed ? 1 : 0) +
                    (moves && !translation ? 1 : 0) + (c.scale != nullptr && !scale ? 1 : 0);
  const double budget = c.budget / std::max(baked, 1);
  *frame_keys = baked * static_cast<int>(times.size()) +
                (rotation_keyed ? static_cast<int>(c.rotation->keys.size()) : 0) +
                (translation ? static_cast<int>(translation->times.size()) : 0) +
                (scale ? static_cast<int>(scale->times.size()) : 0);
  std::vector<io::GltfChannel> out;
  if (c.rotation != nullptr) {
    out.push_back(rotation_keyed ? QuaternionChannel(*c.rotation, m, *rotation_keyed)
                                 : BakedChannel(RotationCurve(*c.rotation, m, c.reach), bone,
                                                io::GltfPath::kRotation, times, budget));
  }
  if (moves) {
    out.push_back(translation ? std::move(*translation)
                              : BakedChannel(VectorCurve(*c.clip, c.translation, m, false,
                                                         c.root_moves, c.reach),
                                             bone, io::GltfPath::kTranslation, times, budget));
  }
  if (c.scale != nullptr) {
    out.push_back(scale ? std::move(*scale)
                        : BakedChannel(VectorCurve(*c.clip, c.scale, m, true, false, c.reach), bone,
                                       io::GltfPath::kScale, times, budget));
  }
  return out;
}

void AddAnimation(const rig::Rig& rig, const animation::Clip& clip,
                  const animation::TimeRange& range, const BakeOptions& bake,
                  io::GltfScene* scene) {
  const std::vector<double> times = BakeTimes(range);
  if (times.empty()) return;
  // Channels by bone over threads (ParallelFor): each writes its own entry, so the scene does not
  // depend on the thread count.
  const int n = rig.skeleton.size();
  const std::vector<double> reaches = bake.tolerance ? Reaches(rig) : std::vector<double>();
  const std::vector<int> chains = bake.tolerance ? ChainLengths(rig.skeleton) : std::vector<int>();
  const double size = rig.skeleton.RestSize();
  std::vector<BoneChannels> bones(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    BoneChannels& c = bones[static_cast<size_t>(i)];
    const animation::Track* track = clip.FindTrack(i);
    c.rotation = track != nullptr && !track->keys.empty() ? track : nullptr;
    c.translation = clip.FindTranslation(i);
    c.scale = clip.FindScale(i);
    c.root_moves = rig.skeleton.bone(i).parent < 0 && !clip.root_translation.empty();
    c.clip = &clip;
    if (bake.tolerance) {
      c.budget = *bake.tolerance / chains[static_cast<size_t>(i)];
      // A bone whose points all sit on its joint still turns what hangs on it later (an
      // attachment, a retarget): its reach is at least 1% of the rig's size.
      c.reach = std::max(reaches[static_cast<size_t>(i)], 0.01 * size);
    }
  }
  std::vector<std::vector<io::GltfChannel>> channels(static_cast<size_t>(n));
  std::vector<int> frame_keys(static_cast<size_t>(n), 0);
  ParallelFor(n, kBonesPerChunk, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const size_t b = static_cast<size_t>(i);
      channels[b] = ChannelsOf(rig.skeleton, i, bones[b], times, &frame_keys[b]);
    }
  });
  if (bake.frame_keys != nullptr) {
    for (int k : frame_keys) *bake.frame_keys += k;
  }
  io::GltfAnimation animation;
  animation.name = clip.name.empty() ? "clip" : clip.name;
  for (std::vector<io::GltfChannel>& list : channels) {
    for (io::GltfChannel& channel : list) animation.channels.push_back(std::move(channel));
  }
  if (!animation.channels.empty()) scene->animations.push_back(std::move(animation));
}

}  // namespace

void AddClipAnimation(const rig::Rig& rig, const animation::Clip& clip,
                      const animation::TimeRange& range, io::GltfScene* scene,
                      const BakeOptions& bake) {
  AddAnimation(rig, clip, range, bake, scene);
}

double ExportedBoneError(const rig::Rig& rig, const animation::Clip& clip,
                         const io::GltfScene& scene, int animation,
                         const std::vector<double>& times) {
  double worst = 0;
  for (double t : times) {
    const frame::Frame f = frame::EvaluateFrame(rig, clip, t);
    const AffineList globals = GlobalTransforms(scene, LocalTransforms(scene, animation, t));
    for (int i = 0; i < rig.skeleton.size(); ++i) {
      const rig::Bone& b = rig.skeleton.bone(i);
      const Affine want =
          f.transforms[static_cast<size_t>(i)] * b.rest_T * ScaleAxes(rig.skeleton, i);
      const Affine& got = globals[static_cast<size_t>(i)];
      const Vec3 x = ScaleAxes(rig.skeleton, i).conjugate() * Vec3(b.length, 0, 0);
      worst = std::max(
          {worst, (want.translation() - got.translation()).norm(), (want * x - got * x).norm()});
    }
  }
  return worst;
}

io::GltfScene RigGltfScene(const rig::Rig& rig, const animation::Clip& clip,
                           const animation::TimeRange& range, const BakeOptions& bake) {
  io::GltfScene scene;
  AddBoneNodes(rig.skeleton, &scene);
  AddSkin(rig, &scene);
  if (rig.has_mesh()) AddMesh(rig, &scene);
  AddAnimation(rig, clip, range, bake, &scene);
  return scene;
}

}  // namespace marionette::gltf
