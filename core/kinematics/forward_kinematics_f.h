// Forward kinematics in single precision, the fast kernel beside the double reference
// (forward_kinematics.h): the same T_i = T_parent(i) · rest_T_i · R_i · rest_T_i⁻¹ (rest space ->
// posed space; roots get the root translation last), on AffineF transforms (affine_f.h), each
// product 6 multiply-adds on 8 lanes, the constant operands (rest_T_i, rest_T_i⁻¹) in their
// product forms once. Only T_parent · local is on the chain from bone to bone; the locals are
// independent of each other and overlap with it. (Going through the posed bone frames W_i =
// T_i · rest_T_i = W_parent · rest_T_parent⁻¹ rest_T_i · R_i saves shuffles but puts two products
// on that chain, and measured slower.)
//
// Precision: every entry within 1e-6 × (1 + the largest translation) of the double result for
// skeletons up to 64 bones deep (measured 2.6e-7 on a 64-bone chain; rounding grows with
// depth).
#pragma once

#include <span>
#include <vector>

#include "core/base/affine_f.h"
#include "core/kinematics/pose.h"
#include "core/rig/skeleton.h"

namespace marionette::kinematics {

// What FK needs of a skeleton, in float, computed once, in the operand forms of the products
// (affine_f.h).
struct SkeletonF {
  std::vector<int> parents;                 // #bones, -1 for a root, parent before child
  std::vector<AffineFColumns> rest;         // #bones, rest_T_i
  std::vector<AffineFSpread> rest_inverse;  // #bones, rest_T_i⁻¹

  static SkeletonF From(const rig::Skeleton& skeleton);
  int size() const { return static_cast<int>(parents.size()); }
};

// Inputs: `skeleton`; rotations: #bones local rotations R_i (each an AffineF whose linear part
// is R_i, translation ignored); root_translation (rest-space units).
// Output: *transforms resized to #bones, T_i as above.
void ForwardKinematicsF(const SkeletonF& skeleton, std::span<const AffineF> rotations,
                        const Vec3& root_translation, AffineFList* transforms);

// The rotations of `pose` as AffineF (linear part R_i, no translation) into *rotations.
void RotationsF(const Pose& pose, AffineFList* rotations);

}  // namespace marionette::kinematics
