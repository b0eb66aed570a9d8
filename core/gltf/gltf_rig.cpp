#include "core/gltf/gltf_rig.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <set>
#include <vector>

#include "core/base/error_location.h"
#include "core/gltf/gltf_evaluation.h"
#include "core/gltf/rig_materials.h"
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

// What the mapping needs of the scene and the chosen skin.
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

Joints ReadJoints(const GltfScene& scene, int skin_index) {
  Joints j;
  j.scene = &scene;
  const io::GltfSkin& skin = scene.skins[static_cast<size_t>(skin_index)];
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

// The constant maps that take joint i's node TRS to its bone's local motion (kinematics::Pose):
// the bone's M = rest_T⁻¹ · bind(parent) · between · [T · R · S] · bind⁻¹ · rest_T, which for
// similarity transforms (C = before, D = after) is
//   M = Tr(c + σc · Rc · T) · (Rc · R · Rd) · Rdᵀ · diag(σc σd · S) · Rd,
// a translation track c + σc Rc T, a rotation track Rc ⊗ q ⊗ Rd and a scale track σc σd S along
// the axes Rdᵀ (rig::Bone::scale_axes). All three are affine in the node's channel values, so
// step, linear, slerp and cubic splines map key for key, exactly.
struct JointMaps {
  Vec3 c = Vec3::Zero();
  Quat rc = Quat::Identity(), rd = Quat::Identity();
  double sc = 1.0, sd = 1.0;
  bool similar = true;  // C and D are similarities (no shear, no uneven scale)
};

// Float32 bind matrices are similarities to about 1e-6 (RiggedFigure: 2.2e-6); a shear or uneven
// scale an artist made is far above this.
constexpr double kSimilarity = 1e-4;
// Float32 rigid binds have determinants 1 ± 1e-7: a scale this near 1 is 1, so that they make
// no scale tracks.
constexpr double kUnitScale = 1e-6;

// The uniform scale σ and rotation R of a linear part l = σ R; *similar false when l is not one
// (|lᵀl − σ²I| > kSimilarity σ²).
void SplitSimilarity(const Mat3& l, double* sigma, Quat* r, bool* similar) {
  *sigma = std::cbrt(std::abs(l.determinant()));
  if (std::abs(*sigma - 1) <= kUnitScale) *sigma = 1;  // a rigid bind, rounded to float32
  *r = Quat(Orthonormal(l)).normalized();
  const double s2 = *sigma * *sigma;
  if (!(s2 > 0) || ((l.transpose() * l) - s2 * Mat3::Identity()).norm() > kSimilarity * s2) {
    *similar = false;
  }
}

// Joint i's maps onto `bone`, its bone.
JointMaps MapsOf(const Joints& j, const rig::Bone& bone, int i) {
  const int p = j.parents[static_cast<size_t>(i)];
  const Affine parent_bind = p < 0 ? Affine::Identity() : j.binds[static_cast<size_t>(p)];
  const Affine before = bone.rest_T.inverse() * parent_bind * j.betweens[static_cast<size_t>(i)];
  const Mat3 after = j.ibms[static_cast<size_t>(i)].linear() * bone.rest_T.linear();
  JointMaps m;
  m.c = before.translation();
  SplitSimilarity(before.linear(), &m.sc, &m.rc, &m.similar);
  SplitSimilarity(after, &m.sd, &m.rd, &m.similar);
  return m;
}

// What each channel's values become on the bone: a row of the node's channel (3 or 4 values)
// mapped to the track's value; `tangent` for a cubic spline's tangents (no constant part).
Vec4 MapRotation(const JointMaps& m, const Vec4& xyzw) { return Sandwich(m.rc, xyzw, m.rd); }
Vec3 MapTranslation(const JointMaps& m, const Vec3& t, bool tangent) {
  return (tangent ? Vec3::Zero() : m.c) + m.sc * (m.rc * t);
}
Vec3 MapScale(const JointMaps& m, const Vec3& s) { return m.sc * m.sd * s; }

// Bone i's quaternion track: the mapped keys (and tangents) of its node's rotation channel, or
// one key for a constant rotation that differs from the bind pose.
std::optional<animation::Track> RotationTrack(const Joints& j, const JointMaps& m, int bone,
                                              int animation, int i) {
  const GltfScene& scene = *j.scene;
  animation::Track track;
  track.bone = bone;
  track.quaternion = true;
  const int node = j.nodes[static_cast<size_t>(i)];
  const GltfChannel* channel = FindChannel(scene, animation, node, GltfPath::kRotation);
  if (channel == nullptr) {
    const Quat rest = scene.nodes[static_cast<size_t>(node)].rotation.normalized();
    const Quat constant = (m.rc * rest * m.rd).normalized();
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
    key.rotation = MapRotation(m, channel->values.row(row).transpose());
    if (cubic) {
      key.in_tangent = MapRotation(m, channel->values.row(row - 1).transpose());
      key.out_tangent = MapRotation(m, channel->values.row(row + 1).transpose());
    }
    track.keys.push_back(key);
  }
  return track;
}

// Bone i's translation (path kTranslation) or scale (kScale) track: the mapped keys of its
// node's channel, or one key for a constant; nothing when every value is within `tolerance` of
// rest (zero translation, unit scale) and every tangent within `tolerance` of zero per second.
std::optional<animation::VectorTrack> VectorTrackOf(const Joints& j, const JointMaps& m, int bone,
                                                    int animation, int i, GltfPath path,
                                                    double tolerance) {
  const bool scale = path == GltfPath::kScale;
  const auto map = [&](const Vec3& v, bool tangent) {
    return scale ? MapScale(m, v) : MapTranslation(m, v, tangent);
  };
  animation::VectorTrack track;
  track.bone = bone;
  const int node = j.nodes[static_cast<size_t>(i)];
  const GltfChannel* channel = FindChannel(*j.scene, animation, node, path);
  if (channel == nullptr) {
    const io::GltfNode& n = j.scene->nodes[static_cast<size_t>(node)];
    const Vec3 constant = map(scale ? n.scale : n.translation, false);
    if ((constant - (scale ? Vec3::Ones() : Vec3::Zero())).norm() <= tolerance) {
      return std::nullopt;
    }
    track.keys.push_back({0.0, constant});
    return track;
  }
  const bool cubic = channel->interpolation == GltfInterpolation::kCubicSpline;
  const auto value = [&](Eigen::Index row) {
    return Vec3(channel->values.row(row).head<3>().transpose());
  };
  for (size_t k = 0; k < channel->times.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(cubic ? 3 * k + 1 : k);
    animation::VectorKey key;
    key.time = channel->times[k];
    key.interpolation = KeyInterpolation(channel->interpolation);
    key.value = map(value(row), false);
    if (cubic) {
      key.in_tangent = map(value(row - 1), true);
      key.out_tangent = map(value(row + 1), true);
    }
    track.keys.push_back(key);
  }
  const Vec3 rest = scale ? Vec3::Ones() : Vec3::Zero();
  const bool moves = std::any_of(track.keys.begin(), track.keys.end(), [&](const auto& key) {
    return (key.value - rest).norm() > tolerance || key.in_tangent.norm() > tolerance ||
           key.out_tangent.norm() > tolerance;
  });
  if (!moves) return std::nullopt;
  return track;
}

std::string NodeName(const GltfScene& scene, int node) {
  const std::string& name = scene.nodes[static_cast<size_t>(node)].name;
  return "node " + std::to_string(node) + (name.empty() ? "" : " \"" + name + "\"");
}

// Each bone's scale axes from its joint's maps (bones in joint order); a warning for each joint
// whose maps are not similarities.
void SetScaleAxes(const Joints& j, std::vector<rig::Bone>* bones,
                  std::vector<std::string>* warnings) {
  for (int i = 0; i < static_cast<int>(j.nodes.size()); ++i) {
    rig::Bone& bone = (*bones)[static_cast<size_t>(i)];
    const JointMaps m = MapsOf(j, bone, i);
    bone.scale_axes = m.rd.conjugate();
    if (!m.similar) {
      warnings->push_back("joint " + NodeName(*j.scene, j.nodes[static_cast<size_t>(i)]) +
                          ": its bind matrix or the nodes above it scale unevenly or shear, "
                          "which a bone cannot hold; its motion is approximated");
    }
  }
}

// Every joint's rotation, translation and scale tracks of `animation` (−1: the rest pose) on
// `skeleton`.
animation::Clip JointClip(const Joints& j, const rig::Skeleton& skeleton, int animation) {
  animation::Clip clip;
  // Bind and node translations of one joint that differ by float32 rounding (1e-8 of the size)
  // make no translation track; dropping one moves vertices by at most this.
  const double tolerance = 1e-7 * skeleton.RestSize();
  for (int i = 0; i < static_cast<int>(j.nodes.size()); ++i) {
    const int bone = skeleton.FromSourceIndex(i);
    const JointMaps m = MapsOf(j, skeleton.bone(bone), i);
    if (auto track = RotationTrack(j, m, bone, animation, i)) {
      clip.tracks.push_back(std::move(*track));
    }
    if (auto track = VectorTrackOf(j, m, bone, animation, i, GltfPath::kTranslation, tolerance)) {
      clip.translations.push_back(std::move(*track));
    }
    if (auto track = VectorTrackOf(j, m, bone, animation, i, GltfPath::kScale, kUnitScale)) {
      clip.scales.push_back(std::move(*track));
    }
  }
  std::stable_sort(clip.tracks.begin(), clip.tracks.end(),
                   [](const auto& a, const auto& b) { return a.bone < b.bone; });
  for (auto* list : {&clip.translations, &clip.scales}) {
    std::stable_sort(list->begin(), list->end(),
                     [](const auto& a, const auto& b) { return a.bone < b.bone; });
  }
  return clip;
}

// Appends one primitive (mesh space) with its influences over `slots` slots (bones as skeleton
// indices).
void AppendPrimitive(const io::GltfPrimitive& p, const rig::Skeleton& skeleton, int joint_count,
                     Eigen::Index slots, rig::Mesh* mesh, std::vector<int32_t>* bones,
                     std::vector<double>* weights) {
  const Eigen::Index first = mesh->vertices.rows(), n = p.positions.rows();
  mesh->vertices.conservativeResize(first + n, 3);
  mesh->vertices.bottomRows(n) = p.positions;
  mesh->normals.conservativeResize(first + n, 3);
  mesh->normals.bottomRows(n) =
      p.normals.rows() == n ? p.normals : rig::ComputeVertexNormals(p.positions, p.triangles);
  const Eigen::Index faces = mesh->triangles.rows();
  mesh->triangles.conservativeResize(faces + p.triangles.rows(), 3);
  mesh->triangles.bottomRows(p.triangles.rows()) = p.triangles.array() + static_cast<int>(first);
  mesh->uvs.conservativeResize(first + n, 2);
  if (p.uvs.rows() == n) {
    mesh->uvs.bottomRows(n) = p.uvs;
  } else {
    mesh->uvs.bottomRows(n).setZero();
  }
  mesh->triangle_materials.insert(mesh->triangle_materials.end(),
                                  static_cast<size_t>(p.triangles.rows()), p.material);
  for (Eigen::Index v = 0; v < n; ++v) {
    for (Eigen::Index k = 0; k < slots; ++k) {
      const bool used = k < p.joints.cols() && p.joints.rows() == n &&
                        p.joints(v, k) < joint_count && p.weights(v, k) > 0;
      bones->push_back(used ? skeleton.FromSourceIndex(p.joints(v, k)) : 0);
      weights->push_back(used ? p.weights(v, k) : 0.0);
    }
  }
}

// The scene's materials and textures as the rig's; texture coordinates are kept only when some
// primitive of the skin's meshes has them (the others' are zeros), and a textured material on
// a primitive without them is a warning.
void AddMaterials(const GltfScene& scene, int skin, io::RigFile* out) {
  bool any_uvs = false, textured_without_uvs = false;
  RigMaterials materials = ReadRigMaterials(scene, &out->warnings);
  for (const io::GltfNode& node : scene.nodes) {
    if (node.mesh < 0 || node.skin != skin) continue;
    for (const io::GltfPrimitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
      any_uvs = any_uvs || p.uvs.rows() > 0;
      textured_without_uvs = textured_without_uvs ||
                             (p.uvs.rows() == 0 && p.material >= 0 &&
                              materials.materials[static_cast<size_t>(p.material)].texture >= 0);
    }
  }
  if (!any_uvs) out->rig.mesh.uvs.resize(0, 2);
  if (textured_without_uvs) {
    out->warnings.push_back(
        "a textured material is on a mesh without texture coordinates (TEXCOORD_0): it is drawn "
        "in one texel's colour");
  }
  out->rig.materials = std::move(materials.materials);
  out->rig.textures = std::move(materials.textures);
}

// The primitives of every node that uses skin `skin`, as the rig's mesh and weights.
void AddMesh(const GltfScene& scene, int skin, int joint_count, io::RigFile* out) {
  std::vector<int32_t> bones;
  std::vector<double> weights;
  bool others = false;
  Eigen::Index slots = 8;  // glTF's; an FBX scene's vertices may have more influences
  for (const io::GltfNode& node : scene.nodes) {
    if (node.mesh < 0 || node.skin != skin) continue;
    for (const io::GltfPrimitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
      slots = std::max(slots, p.joints.cols());
    }
  }
  for (const io::GltfNode& node : scene.nodes) {
    if (node.mesh < 0) continue;
    if (node.skin != skin) {
      others = true;
      continue;
    }
    for (const io::GltfPrimitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
      AppendPrimitive(p, out->rig.skeleton, joint_count, slots, &out->rig.mesh, &bones, &weights);
    }
  }
  if (others) out->warnings.push_back("meshes without the chosen skin are left out");
  if (out->rig.mesh.vertex_count() == 0) return;
  AddMaterials(scene, skin, out);
  out->rig.weights = rig::SkinWeights::FromSparse(
      out->rig.mesh.vertex_count(), static_cast<int>(slots), std::move(bones), std::move(weights));
}

// One warning for the animated nodes that are not joints (their motion is left out).
// "0, 1, 2 and 827 more".
std::string NodeList(const std::set<int>& nodes) {
  std::string list;
  int listed = 0;
  for (int node : nodes) {
    if (listed++ < 3) list += (list.empty() ? "" : ", ") + std::to_string(node);
  }
  if (nodes.size() > 3) list += " and " + std::to_string(nodes.size() - 3) + " more";
  return list;
}

// The nodes above the joints that are not joints themselves.
std::set<int> NodesAboveJoints(const Joints& j) {
  std::set<int> above;
  for (int node : j.nodes) {
    for (int n = j.scene->nodes[static_cast<size_t>(node)].parent; n >= 0;
         n = j.scene->nodes[static_cast<size_t>(n)].parent) {
      if (std::find(j.nodes.begin(), j.nodes.end(), n) == j.nodes.end()) above.insert(n);
    }
  }
  return above;
}

// The animated nodes that are not joints: those above the joints move the skin in the file but
// not in the rig (a warning that says so), the others only move what the rig does not have.
void WarnAboutWhatIsLeftOut(const Joints& j, int animation, io::RigFile* out) {
  if (animation < 0) return;
  const std::set<int> above = NodesAboveJoints(j);
  std::set<int> moving_the_skin, others;
  for (const GltfChannel& c : j.scene->animations[static_cast<size_t>(animation)].channels) {
    if (std::find(j.nodes.begin(), j.nodes.end(), c.node) != j.nodes.end()) continue;
    (above.count(c.node) ? moving_the_skin : others).insert(c.node);
  }
  if (!moving_the_skin.empty()) {
    out->warnings.push_back("nodes above the chosen skin's joints are animated (nodes " +
                            NodeList(moving_the_skin) +
                            "): the rig keeps them at rest, so its motion differs from the file's");
  }
  if (!others.empty()) {
    out->warnings.push_back("the animation of " + std::to_string(others.size()) +
                            " nodes that are not joints of the chosen skin is left out (nodes " +
                            NodeList(others) + ")");
  }
}

}  // namespace

std::vector<std::string> SkinNames(const GltfScene& scene) {
  std::vector<std::string> names;
  for (const io::GltfSkin& skin : scene.skins) names.push_back(skin.name);
  return names;
}

std::vector<std::string> ClipNames(const GltfScene& scene) {
  std::vector<std::string> names;
  for (const io::GltfAnimation& a : scene.animations) names.push_back(a.name);
  return names;
}

Result<io::RigFile> GltfRig(const GltfScene& scene, int skin, int animation,
                            std::string_view file) {
  if (scene.skins.empty()) return MakeError(file, "", "no skin: there is no skeleton to pose");
  assert(skin >= 0 && skin < static_cast<int>(scene.skins.size()) && "a skin of the scene");
  const Joints joints = ReadJoints(scene, skin);
  io::RigFile out;
  std::vector<rig::Bone> bones = JointBones(joints);
  SetScaleAxes(joints, &bones, &out.warnings);
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(bones), file);
  if (!skeleton.ok()) return skeleton.error();
  std::string name(BaseName(file));
  if (const size_t dot = name.rfind('.'); dot != std::string::npos && dot > 0) name.resize(dot);
  out.rig.name = name;
  out.rig.skeleton = std::move(skeleton).value();
  const int count = static_cast<int>(scene.animations.size());
  for (int a = 0; a < std::max(count, 1); ++a) {
    animation::Clip clip = JointClip(joints, out.rig.skeleton, a < count ? a : -1);
    clip.name = a < count && !scene.animations[static_cast<size_t>(a)].name.empty()
                    ? scene.animations[static_cast<size_t>(a)].name
                : count > 1 ? name + "_" + std::to_string(a)
                            : name;
    out.clips.push_back(std::move(clip));
  }
  out.clip_index = std::max(animation, 0);
  out.clip = animation < 0 ? JointClip(joints, out.rig.skeleton, -1)
                           : out.clips[static_cast<size_t>(out.clip_index)];
  if (animation < 0) out.clip.name = out.clips.front().name;
  out.skin_index = skin;
  out.skin_name = scene.skins[static_cast<size_t>(skin)].name;
  AddMesh(scene, skin, static_cast<int>(joints.nodes.size()), &out);
  WarnAboutWhatIsLeftOut(joints, animation, &out);
  for (std::string& warning : out.warnings) warning = std::string(file) + ": " + warning;
  return out;
}

Result<io::RigFile> ChosenGltfRig(const GltfScene& scene, const io::RigFileChoice& choice,
                                  std::string_view file) {
  if (scene.skins.empty()) return MakeError(file, "", "no skin: there is no skeleton to pose");
  const Result<int> skin = io::ChooseByIndexOrName("skin", choice.skin, SkinNames(scene), file);
  if (!skin.ok()) return skin.error();
  Result<int> clip = scene.animations.empty() && choice.clip.empty()
                         ? Result<int>(-1)
                         : io::ChooseByIndexOrName("clip", choice.clip, ClipNames(scene), file);
  if (!clip.ok()) return clip.error();
  return GltfRig(scene, *skin, *clip, file);
}

Result<io::RigFile> ReadGltfRig(const std::string& path, const io::RigFileChoice& choice) {
  Result<GltfScene> scene = io::ReadGltf(path);
  if (!scene.ok()) return scene.error();
  return ChosenGltfRig(*scene, choice, BaseName(path));
}

}  // namespace marionette::gltf
