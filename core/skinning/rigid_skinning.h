// Rigid skinning: each vertex follows only its heaviest bone, v_j = T_h(j) v̂_j.
#pragma once

#include "core/base/math_types.h"
#include "core/rig/skin_weights.h"

namespace marionette::skinning {

// Inputs as LinearBlendSkinning: rest_positions #V by 3, rest_normals #V by 3 or empty,
// transforms #bones (rest -> posed). Outputs *positions (and *normals when given) #V by 3,
// posed space. Vertices without influences keep their rest position, and so does every vertex
// when `weights` is empty.
void RigidSkinning(const MatX3d& rest_positions, const MatX3d& rest_normals,
                   const rig::SkinWeights& weights, const AffineList& transforms, MatX3d* positions,
                   MatX3d* normals);

}  // namespace marionette::skinning
