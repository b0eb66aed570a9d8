// Skeleton: bones in parent-before-child order, validated on creation.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/rig/bone.h"

namespace marionette::rig {

class Skeleton {
 public:
  Skeleton() = default;

  // Validates and orders `bones`. Checks: parent indices in [-1, #bones), no parent cycles,
  // rest_T finite and rigid (|RᵀR − I| ≤ 1e-6, det R > 0), finite non-negative lengths,
  // finite limits with min ≤ max, unique names. Bones are reordered parent-before-child when
  // needed (stable: an already ordered list is unchanged); source_index() maps back.
  // Errors name `file` and the bone as "bones[i]" with i the index in the input list.
  static Result<Skeleton> Create(std::vector<Bone> bones, std::string_view file);

  int size() const { return static_cast<int>(bones_.size()); }
  const Bone& bone(int i) const { return bones_[static_cast<size_t>(i)]; }
  // rest_T⁻¹ of bone i (rest space -> canonical frame), computed once at creation.
  const Affine& rest_inverse(int i) const { return rest_inverse_[static_cast<size_t>(i)]; }
  std::span<const Bone> bones() const { return bones_; }

  // Index of the bone in the list given to Create(), for bone i of this skeleton.
  int source_index(int i) const { return source_index_[static_cast<size_t>(i)]; }
  // Inverse of source_index(): this skeleton's index of input bone `source`.
  int FromSourceIndex(int source) const;

  // Index of the bone called `name`, or -1.
  int FindBone(std::string_view name) const;

  // The children of bone i, in index order.
  std::vector<int> Children(int i) const;

  // Largest distance between two rest tips or tails: a size for tolerances (1 if degenerate).
  double RestSize() const;

 private:
  std::vector<Bone> bones_;
  std::vector<int> source_index_;
  AffineList rest_inverse_;
};

}  // namespace marionette::rig
