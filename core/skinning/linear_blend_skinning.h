// CPU linear blend skinning, the reference the GPU shader is tested against (DESIGN §2):
// v_j = Σ_i w_ij T_i v̂_j. The bone matrices are blended first (M_j = Σ_i w_ij T_i), then each
// vertex is transformed once; normals go through the blended 3x3 part and are renormalised.
#pragma once

#include "core/base/math_types.h"
#include "core/rig/skin_weights.h"

namespace marionette::skinning {

// Meshes with more vertices than this are skinned on several threads (ParallelFor, by blocks of
// vertices; the result is bit-identical to one thread's), by this and the float kernels.
inline constexpr int kParallelSkinningVertices = 50'000;

// Inputs: rest_positions #V by 3 (rest space); rest_normals #V by 3 or 0 rows (then no normals
// are written); weights over #V vertices; transforms #bones (rest -> posed space, from FK).
// Outputs: *positions #V by 3 (posed space); *normals #V by 3 unit (posed space), only when
// rest_normals has rows. A vertex without influences keeps its rest position and normal, and so
// does every vertex when `weights` is empty (a mesh whose rig has no skin weights).
void LinearBlendSkinning(const MatX3d& rest_positions, const MatX3d& rest_normals,
                         const rig::SkinWeights& weights, const AffineList& transforms,
                         MatX3d* positions, MatX3d* normals);

}  // namespace marionette::skinning
