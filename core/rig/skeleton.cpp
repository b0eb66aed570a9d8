#include "core/rig/skeleton.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "core/base/error_location.h"

namespace marionette::rig {
namespace {

constexpr double kRigidTolerance = 1e-6;

std::string BonePlace(size_t i) { return "bones[" + std::to_string(i) + "]"; }

bool AllFinite(const Bone& bone) {
  return bone.rest_T.matrix().allFinite() && std::isfinite(bone.length) &&
         bone.xzx_min.allFinite() && bone.xzx_max.allFinite();
}

// Empty when the bone's own fields are valid, else the problem.
std::string CheckBoneFields(const Bone& bone, int bone_count) {
  if (!AllFinite(bone)) return "not a finite number (NaN or infinity)";
  if (bone.parent < -1 || bone.parent >= bone_count) {
    return "parent " + std::to_string(bone.parent) + " out of range [-1, " +
           std::to_string(bone_count) + ")";
  }
  if (bone.length < 0) return "negative length";
  const Mat3 r = bone.rest_T.linear();
  if (!(r.transpose() * r).isApprox(Mat3::Identity(), kRigidTolerance) || r.determinant() <= 0) {
    return "rest_T is not rigid (rotation part not orthonormal with determinant +1)";
  }
  const Eigen::Vector4d last_row = bone.rest_T.matrix().row(3);
  if ((last_row - Eigen::Vector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > kRigidTolerance) {
    return "rest_T last row is not (0, 0, 0, 1)";
  }
  if ((bone.xzx_min.array() > bone.xzx_max.array()).any()) return "xzx_min is above xzx_max";
  return {};
}

// Parent-before-child order by repeated sweeps (stable). Fails on a cycle; *cycle_bone is then
// one input index on it.
bool TopologicalOrder(const std::vector<Bone>& bones, std::vector<int>* order, int* cycle_bone) {
  const size_t n = bones.size();
  std::vector<bool> placed(n, false);
  order->clear();
  while (order->size() < n) {
    const size_t before = order->size();
    for (size_t i = 0; i < n; ++i) {
      const int p = bones[i].parent;
      if (!placed[i] && (p < 0 || placed[static_cast<size_t>(p)])) {
        placed[i] = true;
        order->push_back(static_cast<int>(i));
      }
    }
    if (order->size() == before) {
      *cycle_bone =
          static_cast<int>(std::find(placed.begin(), placed.end(), false) - placed.begin());
      return false;
    }
  }
  return true;
}

}  // namespace

Result<Skeleton> Skeleton::Create(std::vector<Bone> bones, std::string_view file) {
  const int n = static_cast<int>(bones.size());
  std::unordered_set<std::string> names;
  for (size_t i = 0; i < bones.size(); ++i) {
    const std::string problem = CheckBoneFields(bones[i], n);
    if (!problem.empty()) return MakeError(file, BonePlace(i), problem);
    if (bones[i].name.empty()) bones[i].name = "bone_" + std::to_string(i);
    if (!names.insert(bones[i].name).second) {
      return MakeError(file, BonePlace(i), "duplicate bone name \"" + bones[i].name + "\"");
    }
  }
  std::vector<int> order;
  int cycle_bone = -1;
  if (!TopologicalOrder(bones, &order, &cycle_bone)) {
    return MakeError(file, BonePlace(static_cast<size_t>(cycle_bone)), "cycle in the parent chain");
  }
  std::vector<int> new_index(bones.size());
  for (size_t k = 0; k < order.size(); ++k)
    new_index[static_cast<size_t>(order[k])] = static_cast<int>(k);
  Skeleton skeleton;
  for (int source : order) {
    Bone bone = std::move(bones[static_cast<size_t>(source)]);
    if (bone.parent >= 0) bone.parent = new_index[static_cast<size_t>(bone.parent)];
    skeleton.bones_.push_back(std::move(bone));
    skeleton.source_index_.push_back(source);
    skeleton.rest_inverse_.push_back(skeleton.bones_.back().rest_T.inverse(Eigen::Isometry));
  }
  return skeleton;
}

int Skeleton::FromSourceIndex(int source) const {
  const auto it = std::find(source_index_.begin(), source_index_.end(), source);
  return it == source_index_.end() ? -1 : static_cast<int>(it - source_index_.begin());
}

int Skeleton::FindBone(std::string_view name) const {
  for (int i = 0; i < size(); ++i) {
    if (bones_[static_cast<size_t>(i)].name == name) return i;
  }
  return -1;
}

std::vector<int> Skeleton::Children(int i) const {
  std::vector<int> children;
  for (int c = 0; c < size(); ++c) {
    if (bone(c).parent == i) children.push_back(c);
  }
  return children;
}

double Skeleton::RestSize() const {
  if (bones_.empty()) return 1.0;
  Eigen::AlignedBox3d box;
  for (const Bone& b : bones_) {
    box.extend(b.rest_T.translation());
    box.extend(b.rest_T * Vec3(b.length, 0, 0));
  }
  const double diagonal = box.diagonal().norm();
  return diagonal > 0 ? diagonal : 1.0;
}

}  // namespace marionette::rig
