#include "core/io/bvh_rig.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/base/error_location.h"
#include "core/kinematics/rotation_to_euler_angles.h"
#include "core/rig/make_bone.h"

namespace marionette::io {
namespace {

constexpr double kFree = 1e10;  // degrees: no limit

// Rest-space positions of every joint (#joints): the offsets summed from the root down.
std::vector<Vec3> RestPositions(const BvhFile& bvh) {
  std::vector<Vec3> positions;
  for (const BvhJoint& joint : bvh.joints) {
    const Vec3 parent =
        joint.parent < 0 ? Vec3::Zero() : positions[static_cast<size_t>(joint.parent)];
    positions.push_back(parent + joint.offset);
  }
  return positions;
}

// Every joint's first child joint in file order (#joints, -1 for none), found in one pass.
std::vector<int> FirstChildren(const BvhFile& bvh) {
  std::vector<int> first(bvh.joints.size(), -1);
  for (size_t c = bvh.joints.size(); c-- > 0;) {  // backwards, so that the first child wins
    const int parent = bvh.joints[c].parent;
    if (parent >= 0) first[static_cast<size_t>(parent)] = static_cast<int>(c);
  }
  return first;
}

// Where joint j's bone ends: its first child joint, else its End Site, else the joint itself.
Vec3 BoneTip(const BvhFile& bvh, const std::vector<Vec3>& rest, int first_child, int j) {
  if (first_child >= 0) return rest[static_cast<size_t>(first_child)];
  const BvhJoint& joint = bvh.joints[static_cast<size_t>(j)];
  return rest[static_cast<size_t>(j)] + joint.end_site.value_or(Vec3::Zero());
}

// The first of +Z, +Y, +X least parallel to `direction` (unit).
Vec3 BendAxis(const Vec3& direction) {
  Vec3 best = Vec3::UnitZ();
  for (const Vec3& axis : {Vec3(Vec3::UnitY()), Vec3(Vec3::UnitX())}) {
    if (std::abs(axis.dot(direction)) < std::abs(best.dot(direction)) - 1e-12) best = axis;
  }
  return best;
}

rig::Bone JointBone(const BvhFile& bvh, const std::vector<Vec3>& rest, int first_child, int j) {
  const BvhJoint& joint = bvh.joints[static_cast<size_t>(j)];
  const Vec3 tail = rest[static_cast<size_t>(j)], tip = BoneTip(bvh, rest, first_child, j);
  rig::Bone bone;
  if ((tip - tail).norm() > 0) {
    bone = rig::MakeBone(joint.name, joint.parent, tail, tip, BendAxis((tip - tail).normalized()));
  } else {
    bone.name = joint.name;
    bone.parent = joint.parent;
    bone.rest_T.translation() = tail;
  }
  bone.xzx_min = Vec3::Constant(-kFree);
  bone.xzx_max = Vec3::Constant(kFree);
  return bone;
}

bool HasChannel(const BvhJoint& joint, bool rotation) {
  for (BvhChannel c : joint.channels) {
    const bool is_rotation =
        c == BvhChannel::kXrotation || c == BvhChannel::kYrotation || c == BvhChannel::kZrotation;
    if (is_rotation == rotation) return true;
  }
  return false;
}

// One linear key per frame: the joint's rotation as twist-bend-twist angles of its bone.
animation::Track RotationTrack(const BvhFile& bvh, const rig::Bone& bone, int j) {
  animation::Track track;
  track.bone = j;
  const Mat3 axes = bone.rest_T.linear();
  Vec3 previous = Vec3::Zero();
  for (Eigen::Index f = 0; f < bvh.frames.rows(); ++f) {
    const Mat3 q = BvhLocalTransform(bvh, j, static_cast<int>(f)).linear();
    previous = kinematics::RotationToEulerAngles(axes.transpose() * q * axes, previous);
    track.keys.push_back(
        {static_cast<double>(f) * bvh.frame_time, previous, animation::Interpolation::kLinear});
  }
  return track;
}

// A joint's position channels as its bone's translation track, one linear key per frame: the
// joint's move from its offset, in its bone's canonical frame.
animation::VectorTrack TranslationTrack(const BvhFile& bvh, const rig::Bone& bone, int j) {
  animation::VectorTrack track;
  track.bone = j;
  const Vec3 offset = bvh.joints[static_cast<size_t>(j)].offset;
  const Mat3 axes = bone.rest_T.linear();
  for (Eigen::Index f = 0; f < bvh.frames.rows(); ++f) {
    const Vec3 at = BvhLocalTransform(bvh, j, static_cast<int>(f)).translation();
    track.keys.push_back(
        {static_cast<double>(f) * bvh.frame_time, axes.transpose() * (at - offset)});
  }
  return track;
}

void AddMotion(const BvhFile& bvh, RigFile* out) {
  for (int j = 0; j < static_cast<int>(bvh.joints.size()); ++j) {
    const BvhJoint& joint = bvh.joints[static_cast<size_t>(j)];
    const rig::Bone& bone = out->rig.skeleton.bone(j);
    if (HasChannel(joint, true)) out->clip.tracks.push_back(RotationTrack(bvh, bone, j));
    if (HasChannel(joint, false)) out->clip.translations.push_back(TranslationTrack(bvh, bone, j));
  }
}

}  // namespace

Result<RigFile> BvhRig(const BvhFile& bvh, std::string_view file) {
  const std::vector<Vec3> rest = RestPositions(bvh);
  const std::vector<int> first_children = FirstChildren(bvh);
  std::vector<rig::Bone> bones;
  for (int j = 0; j < static_cast<int>(bvh.joints.size()); ++j) {
    bones.push_back(JointBone(bvh, rest, first_children[static_cast<size_t>(j)], j));
  }
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(bones), file);
  if (!skeleton.ok()) return skeleton.error();
  RigFile out;
  std::string name(BaseName(file));
  if (const size_t dot = name.rfind('.'); dot != std::string::npos && dot > 0) name.resize(dot);
  out.rig.name = name;
  out.rig.skeleton = std::move(skeleton).value();
  out.clip.name = name;
  AddMotion(bvh, &out);
  out.range = animation::TimeRange{1.0 / bvh.frame_time, 0,
                                   std::max(0, static_cast<int>(bvh.frames.rows()) - 1)};
  return out;
}

Result<RigFile> ReadBvhRig(const std::string& path) {
  Result<BvhFile> bvh = ReadBvh(path);
  if (!bvh.ok()) return bvh.error();
  return BvhRig(*bvh, BaseName(path));
}

}  // namespace marionette::io
