// Linear blend skinning in single precision, the fast kernel beside the double reference
// (linear_blend_skinning.h): the same formula, M_j = Σ_i w_ij T_i, v_j = M_j v̂_j, n_j =
// normalise(M_j's 3x3 part n̂_j), on a PackedSkin and AffineF bone transforms. Each influence is
// two 8-lane multiply-adds (a whole AffineF); normals are renormalised a block at a time.
//
// Precision (docs/PERFORMANCE.md, "Float kernels"): every coordinate within 1e-6 × the extent of
// the double result, where the extent is the largest absolute coordinate of the rest or posed
// mesh (float keeps about 7 digits of a coordinate, so a mesh far from its origin keeps fewer
// digits of its size); normals within 1e-6. Tested on every shared rig and the default character.
#pragma once

#include <span>

#include "core/base/affine_f.h"
#include "core/base/math_types.h"
#include "core/skinning/packed_skin.h"

namespace marionette::skinning {

// Inputs: `skin` (PackSkin); transforms: ≥ skin.bone_count entries (rest -> posed space).
// Outputs: *positions #V by 3 (posed space); *normals #V by 3 unit (posed space), only when the
// skin has normals (else left alone; null allowed). Meshes above kParallelSkinningVertices are
// split over threads (linear_blend_skinning.h). Vertices [begin, end) of blocks
// [first_block, last_block) only in the ranged form (the rows of the other vertices are left
// as they are; the outputs must already have #V rows): threads split a mesh by blocks.
void LinearBlendSkinningF(const PackedSkin& skin, std::span<const AffineF> transforms,
                          MatX3f* positions, MatX3f* normals);
void LinearBlendSkinningBlocksF(const PackedSkin& skin, std::span<const AffineF> transforms,
                                int first_block, int last_block, MatX3f* positions,
                                MatX3f* normals);

}  // namespace marionette::skinning
