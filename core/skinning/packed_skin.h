// PackedSkin: a mesh and its skin weights packed once (at load, or when the weights change) for
// the float skinning kernels (linear_blend_skinning_f.h, dual_quaternion_skinning_f.h).
//
// Vertices come in blocks of kSkinBlock, each skinned as one: its blends are transposed so that
// the transform runs across the block's vertices, one vertex per lane. Block b holds vertices
// [kSkinBlock·b, kSkinBlock·b + n) (n = kSkinBlock but for the last block) and has slots[b]
// influence slots per vertex, the most any of its vertices has, at least 1: vertex v's slot k is
// entry first[b] + (v − kSkinBlock·b) · slots[b] + k of `bones` and `weights`. Shorter vertices are
// padded with bone 0 and weight 0. A vertex without influences has rest_weight 1 (else 0): the
// kernels add rest_weight times the identity to its blend, so it keeps its rest position and normal
// as LinearBlendSkinning keeps them. Weights are the SkinWeights' as stored (negative ones too),
// rounded to float.
#pragma once

#include <cstdint>
#include <vector>

#include "core/base/math_types.h"
#include "core/rig/skin_weights.h"

namespace marionette::skinning {

inline constexpr int kSkinBlock = 8;  // vertices per block: one 8-lane vector of floats

struct PackedSkin {
  int vertex_count = 0;
  int bone_count = 0;  // 1 + the largest bone index of the weights (0 with none)
  // Rest positions and normals by block and coordinate: block b's x of lane l at 3·kSkinBlock·b +
  // l, its y at + kSkinBlock, its z at + 2·kSkinBlock (rest space); lanes past the last vertex 0.
  // Normals empty when the mesh has none.
  std::vector<float> positions;  // #blocks × 3 × kSkinBlock
  std::vector<float> normals;    // #blocks × 3 × kSkinBlock or empty
  std::vector<int32_t> first;    // #blocks + 1 offsets into bones and weights
  std::vector<int32_t> slots;    // #blocks
  std::vector<int32_t> bones;
  // bones[k] × sizeof(AffineF): where slot k's transform starts in a table of AffineF, in bytes
  // (the LBS kernel's addresses without a multiply per influence).
  std::vector<int32_t> offsets;
  std::vector<float> weights;
  std::vector<float> rest_weight;  // #blocks × kSkinBlock: 1 for a vertex without influences

  int block_count() const { return static_cast<int>(slots.size()); }
  bool has_normals() const { return !normals.empty(); }
};

// Packs rest_positions #V by 3, rest_normals #V by 3 or 0 rows, and `weights` over #V vertices
// (or empty: every vertex keeps its rest position).
PackedSkin PackSkin(const MatX3d& rest_positions, const MatX3d& rest_normals,
                    const rig::SkinWeights& weights);

}  // namespace marionette::skinning
