#include "core/skinning/linear_blend_skinning_f.h"

#include <cassert>

#include "core/base/parallel_for.h"
#include "core/skinning/linear_blend_skinning.h"
#include "core/skinning/skin_block_f.h"

namespace marionette::skinning {
namespace {

// The transform `offset` bytes into the table (PackedSkin::offsets).
EIGEN_ALWAYS_INLINE const AffineF& At(const AffineF* table, int32_t offset) {
  return *reinterpret_cast<const AffineF*>(reinterpret_cast<const char*>(table) + offset);
}

// Σ_k w[k] At(transforms, offsets[k]) over `slots` influences (Slots > 0: known at compile
// time, so the loop unrolls), as two sums (even and odd k) added at the end: a single chain of
// multiply-adds would wait on each one's latency, and a dense rig has 18 or more influences.
template <int Slots>
EIGEN_ALWAYS_INLINE void Blend(const AffineF* transforms, const int32_t* offsets, const float* w,
                               int slots, Float8* lo, Float8* hi) {
  const int n = Slots > 0 ? Slots : slots;
  Float8 lo0 = w[0] * At(transforms, offsets[0]).lo, hi0 = w[0] * At(transforms, offsets[0]).hi;
  if (Slots > 0 && Slots <= 4) {  // short: one chain, and the block's other lanes overlap it
    for (int k = 1; k < n; ++k) {
      lo0 += w[k] * At(transforms, offsets[k]).lo;
      hi0 += w[k] * At(transforms, offsets[k]).hi;
    }
    *lo = lo0;
    *hi = hi0;
    return;
  }
  Float8 lo1{}, hi1{};
  int k = 1;
  for (; k + 1 < n; k += 2) {
    lo0 += w[k] * At(transforms, offsets[k]).lo;
    hi0 += w[k] * At(transforms, offsets[k]).hi;
    lo1 += w[k + 1] * At(transforms, offsets[k + 1]).lo;
    hi1 += w[k + 1] * At(transforms, offsets[k + 1]).hi;
  }
  if (k < n) {
    lo0 += w[k] * At(transforms, offsets[k]).lo;
    hi0 += w[k] * At(transforms, offsets[k]).hi;
  }
  *lo = lo0 + lo1;
  *hi = hi0 + hi1;
}

// One block: each vertex's matrices blended on its own (lanes past the mesh blend to zero), then
// transposed so positions and normals are transformed and renormalised 8 vertices at a time.
template <int Slots>
void SkinBlock(const PackedSkin& skin, const AffineF* transforms, int block, float* out_p,
               float* out_n) {
  const BlockView b = ViewOf(skin, block);
  Float8 lo[kSkinBlock], hi[kSkinBlock];
  for (int l = 0; l < kSkinBlock; ++l) {  // every lane: past the mesh, padding blends to 0
    Blend<Slots>(transforms, b.offsets + l * b.slots, b.weights + l * b.slots, b.slots, &lo[l],
                 &hi[l]);
  }
  BlockMatrices m(lo, hi);
  m.AddIdentity(skin.rest_weight.data() + b.begin);  // vertices without influence: at rest
  StoreRows(m.Apply(LoadBlock(skin.positions, block), true), b.count, out_p + 3 * b.begin);
  if (out_n == nullptr) return;
  StoreRows(Unit(m.Apply(LoadBlock(skin.normals, block), false)), b.count, out_n + 3 * b.begin);
}

using BlockFunction = void (*)(const PackedSkin&, const AffineF*, int, float*, float*);

// The kernel for a block of `slots` slots: unrolled for the common counts.
BlockFunction KernelFor(int slots) {
  switch (slots) {
    case 1:
      return &SkinBlock<1>;
    case 2:
      return &SkinBlock<2>;
    case 3:
      return &SkinBlock<3>;
    case 4:
      return &SkinBlock<4>;
    case 8:
      return &SkinBlock<8>;
    default:
      return &SkinBlock<0>;
  }
}

}  // namespace

void LinearBlendSkinningBlocksF(const PackedSkin& skin, std::span<const AffineF> transforms,
                                int first_block, int last_block, MatX3f* positions,
                                MatX3f* normals) {
  assert(static_cast<int>(transforms.size()) >= skin.bone_count);
  assert(positions->rows() == skin.vertex_count);
  float* out_n = skin.has_normals() && normals != nullptr ? normals->data() : nullptr;
  // Without weights every slot is padding on bone 0 with weight 0: any transform serves.
  static const AffineF kPadding = AffineF::Identity();
  const AffineF* table = transforms.empty() ? &kPadding : transforms.data();
  for (int block = first_block; block < last_block; ++block) {
    KernelFor(skin.slots[static_cast<size_t>(block)])(skin, table, block, positions->data(), out_n);
  }
}

void LinearBlendSkinningF(const PackedSkin& skin, std::span<const AffineF> transforms,
                          MatX3f* positions, MatX3f* normals) {
  positions->resize(skin.vertex_count, 3);
  if (skin.has_normals() && normals != nullptr) normals->resize(skin.vertex_count, 3);
  if (skin.vertex_count <= kParallelSkinningVertices) {
    LinearBlendSkinningBlocksF(skin, transforms, 0, skin.block_count(), positions, normals);
    return;
  }
  ParallelFor(skin.block_count(), 512, [&](int first, int last) {
    LinearBlendSkinningBlocksF(skin, transforms, first, last, positions, normals);
  });
}

}  // namespace marionette::skinning
