// CPU dual-quaternion skinning (Kavan et al. 2007, DESIGN §2), an option beside
// LinearBlendSkinning and never the default. Per vertex j, with q_i the unit dual quaternion of
// bone i's T_i: b_j = Σ_i w_ij s_ij q_i, s_ij = −1 when the real part of q_i has a negative dot
// product with that of the vertex's first influence (antipodality: q and −q are the same
// transform), else +1; v_j = (b_j / ‖b_j‖) v̂_j. Unlike LBS, a blend of rigid transforms stays
// rigid, so twisted joints keep their volume instead of collapsing ("candy wrapper").
#pragma once

#include "core/base/math_types.h"
#include "core/rig/skin_weights.h"

namespace marionette::skinning {

// Inputs and outputs as LinearBlendSkinning: rest_positions #V by 3 (rest space); rest_normals
// #V by 3 or 0 rows (then no normals are written); weights over #V vertices; transforms #bones
// (rest -> posed space, from FK). Outputs: *positions #V by 3 (posed space); *normals #V by 3
// unit (posed space, the rest normal rotated by the blended rotation and renormalised), only when
// rest_normals has rows. A vertex without a nonzero weight keeps its rest position and normal,
// and so does every vertex when `weights` is empty.
//
// Weights are blended as stored, negative ones included. Normalising b_j divides out the overall
// weight scale: weights w and c·w (c ≠ 0, negative too) give the same vertex, so rows need not
// sum to 1, and where all influences share one rigid T the vertex is T v̂ whatever the weights
// (with Σ w ≠ 0; LBS would give (Σ w) T v̂). Only the weights' ratios matter, except on
// vertices that fall back to LBS.
//
// Fallback to LBS: a vertex is skinned by LBS, with the result LinearBlendSkinning gives it (up
// to rounding), when it has a nonzero weight on a bone whose T_i is not rigid (IsRigid with
// kRigidTolerance: scale, shear or reflection), or when its blended real part is (near) zero,
// |r| ≤ 1e-6 Σ_i |w_ij| (opposing weights cancel: no rotation to normalise). Returns the number
// of such vertices (0 when all were dual-quaternion skinned), so the caller can warn once.
int DualQuaternionSkinning(const MatX3d& rest_positions, const MatX3d& rest_normals,
                           const rig::SkinWeights& weights, const AffineList& transforms,
                           MatX3d* positions, MatX3d* normals);

}  // namespace marionette::skinning
