// Dual-quaternion skinning in single precision, the fast kernel beside the double reference
// (dual_quaternion_skinning.h): the same blend b_j = Σ_i w_ij s_ij q_i (s_ij = −1 where q_i's real
// part faces away from the vertex's first influence), v_j = (b_j / ‖b_j‖) v̂_j, on a PackedSkin
// and AffineF bone transforms. Each influence is one 8-lane multiply-add (the real and dual
// parts together); the blends of a block are turned into rotations and translations 8 lanes at
// a time.
//
// Falls back to LBS (linear_blend_skinning_f.h's result for the vertex, up to rounding) where the
// double kernel does: a nonzero weight on a bone that is not rigid, or a blended real part with |r|
// ≤ 1e-6 Σ|w|. Rigid here is IsRigid with kRigidToleranceF: a rotation rounded to float is
// orthonormal to about 1e-7, not to the double kernel's 1e-9, so a transform scaled or sheared
// by less than 1e-5 counts as rigid (its vertices then differ from the double kernel's LBS
// fallback by about that much times the extent).
//
// Precision: as LinearBlendSkinningF (1e-6 × the extent for positions, normals within 1e-6).
#pragma once

#include <span>

#include "core/base/affine_f.h"
#include "core/base/math_types.h"
#include "core/skinning/packed_skin.h"

namespace marionette::skinning {

inline constexpr double kRigidToleranceF = 1e-5;

// Inputs and outputs as LinearBlendSkinningF. Returns the number of vertices skinned by LBS.
int DualQuaternionSkinningF(const PackedSkin& skin, std::span<const AffineF> transforms,
                            MatX3f* positions, MatX3f* normals);

}  // namespace marionette::skinning
