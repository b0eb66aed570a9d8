// Forward kinematics in single precision, the fast kernel beside the double reference
// (forward_kinematics.h): the same T_i = T_parent(i) · rest_T_i · R_i · rest_T_i⁻¹ (rest space ->
// posed space; roots get the root translation last), into AffineF transforms (affine_f.h).
//
// Two stages per block of 8 bones (bone 8 b + lane):
//   1. the locals L_i = rest_T_i · R_i · rest_T_i⁻¹ = [A R A⁻¹ | t − A R A⁻¹ t], where
//      rest_T_i = [A | t], of the 8 bones at once, one bone per lane (structure of arrays), from A,
//      A⁻¹ and t put in that form once (SkeletonF::From) and the rotations given in it
//      (RotationBlocksF): 8-lane multiply-adds only, no shuffles;
//   2. T_i = T_parent · L_i bone by bone, parent before child (a parent in the same block is
//      already done): column j is Σ_k T_parent.col(k) L_i(k, j) (+ T_parent's translation for
//      j = 3), 4-lane multiply-adds with each L_i(k, j) broadcast from memory.
// Only stage 2 is on the chain from bone to bone.
//
// Precision (tests/support/float_contract.h, TransformErrorPerExtent): every bone's posed head
// and tip within 1e-6 × the skeleton's extent (the largest absolute coordinate of the rest or
// posed heads and tips) of the double result, and every linear part's entries within 1e-6 ×
// max(1, their magnitude), for skeletons up to 64 bones deep (measured: 5.8e-7 on a 64-bone chain,
// at most 4.8e-7 on the shared rigs; rounding grows with depth). A translation entry itself is
// not bounded so: it is where the rest-space origin goes, and carries the linear part's rounding
// times the distance from the origin to the bone.
#pragma once

#include <span>
#include <vector>

#include "core/base/affine_f.h"
#include "core/kinematics/pose.h"
#include "core/rig/skeleton.h"

namespace marionette::kinematics {

// 3x3 matrices of 8 bones, one per lane: m[i][j][lane] = entry (i, j) of bone 8 b + lane.
struct alignas(32) Matrix3Block {
  Float8 m[3][3];
};

// The rest transforms of 8 bones, one per lane: rest_T = [a | t], rest_T⁻¹ = [a_inverse | ·].
// Lanes past the last bone hold the identity.
struct RestBlock {
  Matrix3Block a, a_inverse;
  Float8 t[3];
};

// What FK needs of a skeleton, in float, computed once.
struct SkeletonF {
  std::vector<int> parents;     // #bones, -1 for a root, parent before child
  std::vector<RestBlock> rest;  // ceil(#bones / 8)

  static SkeletonF From(const rig::Skeleton& skeleton);
  int size() const { return static_cast<int>(parents.size()); }
};

// Local rotations R_i, 8 bones a block (Matrix3Block), ceil(#bones / 8) blocks; lanes past the
// last bone are ignored.
using RotationBlocksF = std::vector<Matrix3Block>;

// Inputs: `skeleton`; rotations: the local rotations R_i (ceil(#bones / 8) blocks), or R_i · K_i
// for a pose with scales (forward_kinematics.h); root_translation (rest-space units);
// translations: #bones bone translations d_i (canonical frames, rest-space units), or empty.
// Output: *transforms resized to #bones, T_i as above.
void ForwardKinematicsF(const SkeletonF& skeleton, std::span<const Matrix3Block> rotations,
                        const Vec3& root_translation, AffineFList* transforms,
                        std::span<const Vec3> translations = {});

// The rotations of `pose` in blocks into *rotations (resized; the lanes past the last bone are
// the identity).
void RotationsF(const Pose& pose, RotationBlocksF* rotations);

// Bone `bone`'s lane of *rotations (which has its block) set to r.
void SetRotationF(int bone, const Mat3& r, RotationBlocksF* rotations);

// Bone `bone`'s lane of *rotations times k (3x3, on the right): R_i becomes R_i · K_i.
void ScaleRotationF(int bone, const Mat3& k, RotationBlocksF* rotations);

}  // namespace marionette::kinematics
