#include "core/gltf/gltf_rig.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "core/base/error_location.h"
#include "core/gltf/gltf_evaluation.h"
#include "core/io/gltf_reader.h"
#include "core/rig/make_bone.h"

namespace marionette::gltf {
namespace {

using io::GltfChannel;
using io::GltfInterpolation;
using io::GltfPath;
using io::GltfScene;

constexpr double kFree = 1e10;  // degrees: no limit

// The nearest rotation to m (polar decomposition).
Mat3 Orthonormal(const Mat3& m) {
  const Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

// What the mapping needs of the scene and the first skin.
struct Joints {
  const GltfScene* scene = nullptr;
  std::vector<int> nodes;       // joint i's node
  std::vector<int> parents;     // joint i's parent joint, −1 for a root
  std::vector<Affine> binds;    // inverseBindMatrix⁻¹, mesh space
  std::vector<Mat3> bind_axes;  // their orthonormalised rotations
  std::vector<Affine> ibms;     // inverseBindMatrix
  // The rest transform from joint i's parent joint's node to joint i's node's parent (the
  // nodes strictly between; for a root joint: the global rest transform of its node's parent).
  std::vector<Affine> betweens;
};

// Joint i's `betweens` entry from the nodes' global rest transforms.
Affine Between(const GltfScene& scene, const AffineList& globals, int node, int parent_node) {
  const int above = scene.nodes[static_cast<size_t>(node)].parent;
  const Affine from_above = above < 0 ? Affine::Identity() : globals[static_cast<size_t>(above)];
  if (parent_node < 0) return from_above;
  return globals[static_cast<size_t>(parent_node)].inverse() * from_above;
}

Joints ReadJoints(const GltfScene& scene) {
  Joints j;
  j.scene = &scene;
  const io::GltfSkin& skin = scene.skins[0];
  j.nodes = skin.joints;
  for (size_t i = 0; i < skin.joints.size(); ++i) {
    Affine ibm;
    ibm.matrix() = skin.inverse_bind_matrices[i];
    j.ibms.push_back(ibm);
    j.binds.push_back(ibm.inverse());
    j.bind_axes.push_back(Orthonormal(j.binds.back().linear()));
    int parent = -1;
    for (int n = scene.nodes[static_cast<size_t>(skin.joints[i])].parent; n >= 0 && parent < 0;
         n = scene.nodes[static_cast<size_t>(n)].parent) {
      const auto it = std::find(skin.joints.begin(), skin.joints.end(), n);
      if (it != skin.joints.end()) parent = static_cast<int>(it - skin.joints.begin());
    }
    j.parents.push_back(parent);
  }
  const AffineList globals = GlobalTransforms(scene, LocalTransforms(scene, -1, 0.0));
  for (size_t i = 0; i < j.nodes.size(); ++i) {
    const int parent = j.parents[i];
    j.betweens.push_back(Between(scene, globals, j.nodes[i],
                                 parent < 0 ? -1 : j.nodes[static_cast<size_t>(parent)]));
  }
  return j;
}

std::string BoneName(const std::string& node_name, int i, std::set<std::string>* used) {
  std::string name = node_name.empty() ? "joint_" + std::to_string(i) : node_name;
  if (used->count(name)) name += "_" + std::to_string(i);
  used->insert(name);
  return name;
}

// The first of the bind frame's z, x, y axes not within 25° of `direction` (unit).
Vec3 BendToward(const Mat3& axes, const Vec3& direction) {
  for (int c : {2, 0, 1}) {
    if (std::abs(axes.col(c).dot(direction)) < std::cos(25 * std::acos(-1.0) / 180)) {
      return axes.col(c);
    }
  }
  return axes.col(1);
}

int FirstChild(const Joints& j, int i) {
  for (size_t c = 0; c < j.parents.size(); ++c) {
    if (j.parents[c] == i) return static_cast<int>(c);
  }
  return -1;
}

rig::Bone FreeBone(rig::Bone bone, int i) {
  bone.xzx_min = Vec3::Constant(-kFree);
  bone.xzx_max = Vec3::Constant(kFree);
  bone.weight_column = i;
  return bone;
}

// Bones in joint order: joints with a child joint first, then the others, which continue their
// parent's direction.
std::vector<rig::Bone> JointBones(const Joints& j) {
  const GltfScene& scene = *j.scene;
  const size_t n = j.nodes.size();
  std::vector<rig::Bone> bones(n);
  std::vector<bool> done(n, false);
  std::set<std::string> used;
  std::vector<std::string> names;
  for (size_t i = 0; i < n; ++i) {
    names.push_back(
        BoneName(scene.nodes[static_cast<size_t>(j.nodes[i])].name, static_cast<int>(i), &used));
  }
  for (size_t i = 0; i < n; ++i) {
    const int child = FirstChild(j, static_cast<int>(i));
    const Vec3 tail = j.binds[i].translation();
    if (child < 0) continue;
    const Vec3 tip = j.binds[static_cast<size_t>(child)].translation();
    if ((tip - tail).norm() <= 1e-12) continue;
    bones[i] = FreeBone(rig::MakeBone(names[i], j.parents[i], tail, tip,
                                      BendToward(j.bind_axes[i], (tip - tail).normalized())),
                        static_cast<int>(i));
    done[i] = true;
  }
  for (size_t i = 0; i < n; ++i) {
    if (done[i]) continue;
    const Vec3 tail = j.binds[i].translation();
    const int p = j.parents[i];
    const rig::Bone* parent =
        p >= 0 && done[static_cast<size_t>(p)] ? &bones[static_cast<size_t>(p)] : nullptr;
    if (parent != nullptr && parent->length > 0) {
      const Vec3 direction = parent->rest_T.linear().col(0);
      bones[i] = rig::MakeBone(names[i], p, tail, tail + 0.5 * parent->length * direction,
                               BendToward(j.bind_axes[i], direction));
    } else {
      bones[i].name = names[i];
      bones[i].parent = p;
      bones[i].rest_T.linear() = j.bind_axes[i];
      bones[i].rest_T.translation() = tail;
    }
    bones[i] = FreeBone(bones[i], static_cast<int>(i));
  }
  return bones;
}

const GltfChannel* FindChannel(const GltfScene& scene, int animation, int node, GltfPath path) {
  if (animation < 0) return nullptr;
  for (const GltfChannel& c : scene.animations[static_cast<size_t>(animation)].channels) {
    if (c.node == node && c.path == path) return &c;
  }
  return nullptr;
}

animation::Interpolation KeyInterpolation(GltfInterpolation interpolation) {
  switch (interpolation) {
    case GltfInterpolation::kStep:
      return animation::Interpolation::kStep;
    case GltfInterpolation::kCubicSpline:
      return animation::Interpolation::kCubicSpline;
    case GltfInterpolation::kLinear:
      break;
  }
  return animation::Interpolation::kLinear;
}

// a ⊗ (x, y, z, w) ⊗ b as a 4-vector (x, y, z, w): linear in the middle factor.
Vec4 Sandwich(const Quat& a, const Vec4& xyzw, const Quat& b) {
  const Quat k(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
  return (a * k * b).coeffs();
}

// Bone i's quaternion track: a ⊗ k ⊗ b for every key (and tangent) of its node's rotation
// channel, or one key for a constant rotation that differs from the bind pose.
std::optional<animation::Track> RotationTrack(const Joints& j, const rig::Skeleton& skeleton,
                                              int animation, int i) {
  const GltfScene& scene = *j.scene;
  const int bone = skeleton.FromSourceIndex(i);
  const Mat3 frame = skeleton.bone(bone).rest_T.linear();
  const int p = j.parents[static_cast<size_t>(i)];
  const Mat3 parent_axes = p < 0 ? Mat3::Identity() : j.bind_axes[static_cast<size_t>(p)];
  const Quat a(Mat3(frame.transpose() * parent_axes *
                    Orthonormal(j.betweens[static_cast<size_t>(i)].linear())));
  const Quat b(Mat3(j.bind_axes[static_cast<size_t>(i)].transpose() * frame));
  animation::Track track;
  track.bone = bone;
  track.quaternion = true;
  const int node = j.nodes[static_cast<size_t>(i)];
  const GltfChannel* channel = FindChannel(scene, animation, node, GltfPath::kRotation);
  if (channel == nullptr) {
    const Quat rest = scene.nodes[static_cast<size_t>(node)].rotation.normalized();
    const Quat constant = (a * rest * b).normalized();
    if (constant.angularDistance(Quat::Identity()) < 1e-9) return std::nullopt;
    animation::Key key;
    key.interpolation = animation::Interpolation::kLinear;
    key.rotation = constant.coeffs();
    track.keys.push_back(key);
    return track;
  }
  const bool cubic = channel->interpolation == GltfInterpolation::kCubicSpline;
  for (size_t k = 0; k < channel->times.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(cubic ? 3 * k + 1 : k);
    animation::Key key;
    key.time = channel->times[k];
    key.interpolation = KeyInterpolation(channel->interpolation);
    key.rotation = Sandwich(a, channel->values.row(row).transpose(), b);
    if (cubic) {
      key.in_tangent = Sandwich(a, channel->values.row(row - 1).transpose(), b);
      key.out_tangent = Sandwich(a, channel->values.row(row + 1).transpose(), b);
    }
    track.keys.push_back(key);
  }
  return track;
}

// Appends one primitive (mesh space) with its influences over 8 slots (bones as skeleton indices).
void AppendPrimitive(const io::GltfPrimitive& p, const rig::Skeleton& skeleton, int joint_count,
                     rig::Mesh* mesh, std::vector<int32_t>* bones, std::vector<double>* weights) {
  const Eigen::Index first = mesh->vertices.rows(), n = p.positions.rows();
  mesh->vertices.conservativeResize(first + n, 3);
  mesh->vertices.bottomRows(n) = p.positions;
  mesh->normals.conservativeResize(first + n, 3);
  mesh->normals.bottomRows(n) =
      p.normals.rows() == n ? p.normals : rig::ComputeVertexNormals(p.positions, p.triangles);
  const Eigen::Index faces = mesh->triangles.rows();
  mesh->triangles.conservativeResize(faces + p.triangles.rows(), 3);
  mesh->triangles.bottomRows(p.triangles.rows()) = p.triangles.array() + static_cast<int>(first);
  for (Eigen::Index v = 0; v < n; ++v) {
    for (int k = 0; k < 8; ++k) {
      const bool used = p.joints.rows() == n && p.joints(v, k) < joint_count && p.weights(v, k) > 0;
      bones->push_back(used ? skeleton.FromSourceIndex(p.joints(v, k)) : 0);
      weights->push_back(used ? p.weights(v, k) : 0.0);
    }
  }
}

// The primitives of every node that uses skin 0, as the rig's mesh and weights.
void AddMesh(const GltfScene& scene, int joint_count, io::RigFile* out) {
  std::vector<int32_t> bones;
  std::vector<double> weights;
  bool others = false;
  for (const io::GltfNode& node : scene.nodes) {
    if (node.mesh < 0) continue;
    if (node.skin != 0) {
      others = true;
      continue;
    }
    for (const io::GltfPrimitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
      AppendPrimitive(p, out->rig.skeleton, joint_count, &out->rig.mesh, &bones, &weights);
    }
  }
  if (others) out->warnings.push_back("meshes without the first skin are left out");
  if (out->rig.mesh.vertex_count() == 0) return;
  out->rig.weights = rig::SkinWeights::FromSparse(out->rig.mesh.vertex_count(), 8, std::move(bones),
                                                  std::move(weights));
}

// The first root joint's translation as the clip's root translation: τ(t) = W · T(t) − p, with
// W its parent's global rest transform, T its node's translation and p its bind position.
void AddRootTranslation(const Joints& j, int animation, io::RigFile* out) {
  const int root =
      static_cast<int>(std::find(j.parents.begin(), j.parents.end(), -1) - j.parents.begin());
  if (root >= static_cast<int>(j.nodes.size())) return;
  const Affine parent = j.betweens[static_cast<size_t>(root)];
  const Vec3 bind = j.binds[static_cast<size_t>(root)].translation();
  const int node = j.nodes[static_cast<size_t>(root)];
  const GltfChannel* channel = FindChannel(*j.scene, animation, node, GltfPath::kTranslation);
  std::vector<animation::TranslationKey>& keys = out->clip.root_translation;
  if (channel == nullptr) {
    const Vec3 offset = parent * j.scene->nodes[static_cast<size_t>(node)].translation - bind;
    if (offset.norm() > 1e-12) keys.push_back({0.0, offset});
    return;
  }
  const bool cubic = channel->interpolation == GltfInterpolation::kCubicSpline;
  for (size_t k = 0; k < channel->times.size(); ++k) {
    const Vec3 t =
        channel->values.row(static_cast<Eigen::Index>(cubic ? 3 * k + 1 : k)).transpose();
    keys.push_back({channel->times[k], parent * t - bind});
  }
  if (channel->interpolation != GltfInterpolation::kLinear) {
    out->warnings.push_back(
        "the root joint's translation is not LINEAR; its keys are kept and "
        "interpolated linearly");
  }
}

// Joint i's node translation that keeps the bind pose: S · T = IBM(parent) · p_i (S the nodes
// between, p_i the bind position).
Vec3 BindTranslation(const Joints& j, int i) {
  const int p = j.parents[static_cast<size_t>(i)];
  const Vec3 at = j.binds[static_cast<size_t>(i)].translation();
  return j.betweens[static_cast<size_t>(i)].inverse() *
         (p < 0 ? at : j.ibms[static_cast<size_t>(p)] * at);
}

std::string NodeName(const GltfScene& scene, int node) {
  const std::string& name = scene.nodes[static_cast<size_t>(node)].name;
  return "node " + std::to_string(node) + (name.empty() ? "" : " \"" + name + "\"");
}

// Largest distance of a channel's values (its keys' values, not tangents) from `expected`.
double Deviation(const GltfChannel& channel, const Vec3& expected) {
  const bool cubic = channel.interpolation == GltfInterpolation::kCubicSpline;
  double worst = 0;
  for (size_t k = 0; k < channel.times.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(cubic ? 3 * k + 1 : k);
    worst = std::max(worst, (channel.values.row(row).head<3>().transpose() - expected).norm());
  }
  return worst;
}

// One warning per channel whose motion the rig cannot hold, and per joint whose own node
// transform does not keep the bind pose.
void WarnAboutWhatIsLeftOut(const Joints& j, int animation, double size, io::RigFile* out) {
  const GltfScene& scene = *j.scene;
  const double tolerance = 1e-5 * size;  // the evaluation check's bound (1e-5 × size)
  const int root =
      static_cast<int>(std::find(j.parents.begin(), j.parents.end(), -1) - j.parents.begin());
  for (size_t i = 0; i < j.nodes.size(); ++i) {
    const io::GltfNode& node = scene.nodes[static_cast<size_t>(j.nodes[i])];
    const bool moved =
        static_cast<int>(i) != root &&
        (node.translation - BindTranslation(j, static_cast<int>(i))).norm() > tolerance;
    if (moved || (node.scale - Vec3::Ones()).norm() > 1e-5) {
      out->warnings.push_back("joint " + NodeName(scene, j.nodes[i]) +
                              ": its node's translation or scale differs from the bind pose, "
                              "which is kept");
    }
  }
  if (animation < 0) return;
  std::set<int> other_nodes;  // animated nodes that are not joints: one warning for them all
  for (const GltfChannel& c : scene.animations[static_cast<size_t>(animation)].channels) {
    const auto it = std::find(j.nodes.begin(), j.nodes.end(), c.node);
    const int i = it == j.nodes.end() ? -1 : static_cast<int>(it - j.nodes.begin());
    std::string what;
    if (i < 0) {
      other_nodes.insert(c.node);
    } else if (c.path == GltfPath::kScale && Deviation(c, Vec3::Ones()) > 1e-5) {
      what = "joints cannot scale";
    } else if (c.path == GltfPath::kTranslation && i != root &&
               Deviation(c, BindTranslation(j, i)) > tolerance) {
      what = "only the root joint's translation is kept";
    }
    if (!what.empty()) {
      out->warnings.push_back("the animation of " + NodeName(scene, c.node) + " (" +
                              io::GltfPathName(c.path) + ") is left out: " + what);
    }
  }
  if (other_nodes.empty()) return;
  std::string list;
  int listed = 0;
  for (int node : other_nodes) {
    if (listed++ < 3) list += (list.empty() ? "" : ", ") + std::to_string(node);
  }
  if (other_nodes.size() > 3) list += " and " + std::to_string(other_nodes.size() - 3) + " more";
  out->warnings.push_back("the animation of " + std::to_string(other_nodes.size()) +
                          " nodes that are not joints of the first skin is left out (nodes " +
                          list + ")");
}

}  // namespace

Result<io::RigFile> GltfRig(const GltfScene& scene, int animation, std::string_view file) {
  if (scene.skins.empty()) return MakeError(file, "", "no skin: there is no skeleton to pose");
  const Joints joints = ReadJoints(scene);
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(JointBones(joints), file);
  if (!skeleton.ok()) return skeleton.error();
  io::RigFile out;
  std::string name(BaseName(file));
  if (const size_t dot = name.rfind('.'); dot != std::string::npos && dot > 0) name.resize(dot);
  out.rig.name = name;
  out.rig.skeleton = std::move(skeleton).value();
  out.clip.name = animation >= 0 && !scene.animations[static_cast<size_t>(animation)].name.empty()
                      ? scene.animations[static_cast<size_t>(animation)].name
                      : name;
  for (int i = 0; i < static_cast<int>(joints.nodes.size()); ++i) {
    if (std::optional<animation::Track> track =
            RotationTrack(joints, out.rig.skeleton, animation, i)) {
      out.clip.tracks.push_back(std::move(*track));
    }
  }
  AddRootTranslation(joints, animation, &out);
  AddMesh(scene, static_cast<int>(joints.nodes.size()), &out);
  WarnAboutWhatIsLeftOut(joints, animation, out.rig.skeleton.RestSize(), &out);
  for (std::string& warning : out.warnings) warning = std::string(file) + ": " + warning;
  return out;
}

Result<io::RigFile> ReadGltfRig(const std::string& path) {
  Result<GltfScene> scene = io::ReadGltf(path);
  if (!scene.ok()) return scene.error();
  return GltfRig(*scene, scene->animations.empty() ? -1 : 0, BaseName(path));
}

}  // namespace marionette::gltf
