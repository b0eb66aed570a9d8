#include "core/skinning/linear_blend_skinning_f.h"

#include <bit>
#include <cassert>
#include <cstdint>
#include <cstring>

#include "core/base/parallel_for.h"
#include "core/skinning/linear_blend_skinning.h"
#include "core/skinning/skin_block_f.h"

namespace marionette::skinning {
namespace {

// The transform `offset` bytes into the table (PackedSkin::offsets).
EIGEN_ALWAYS_INLINE const AffineF& At(const AffineF* table, int32_t offset) {
  return *reinterpret_cast<const AffineF*>(reinterpret_cast<const char*>(table) + offset);
}

// Where offsets[k] of an even k sits in the 64-bit word of offsets[k] and offsets[k + 1].
constexpr int kEvenShift = std::endian::native == std::endian::little ? 0 : 32;

// Σ_k w[k] At(transforms, offsets[k]) over `slots` influences (Slots > 0: known at compile
// time, so the loop unrolls), as two sums (even and odd k) added at the end: a single chain of
// multiply-adds would wait on each one's latency. Each pair of offsets is one 64-bit load split in
// registers: loads, not arithmetic, bound this loop.
template <int Slots>
EIGEN_ALWAYS_INLINE void Blend(const AffineF* transforms, const int32_t* offsets, const float* w,
                               int slots, Float8* lo, Float8* hi) {
  const int n = Slots > 0 ? Slots : slots;
  Float8 lo0{}, hi0{}, lo1{}, hi1{};
  int k = 0;
  for (; k + 1 < n; k += 2) {
    uint64_t pair;
    std::memcpy(&pair, offsets + k, sizeof(pair));
    const AffineF& even = At(transforms, static_cast<int32_t>(pair >> kEvenShift));
    const AffineF& odd = At(transforms, static_cast<int32_t>(pair >> (32 - kEvenShift)));
    lo0 += w[k] * even.lo;
    hi0 += w[k] * even.hi;
    lo1 += w[k + 1] * odd.lo;
    hi1 += w[k + 1] * odd.hi;
  }
  if (k < n) {
    lo0 += w[k] * At(transforms, offsets[k]).lo;
    hi0 += w[k] * At(transforms, offsets[k]).hi;
  }
  *lo = lo0 + lo1;
  *hi = hi0 + hi1;
}

// One block's blended matrices: each vertex's blended on its own (lanes past the mesh blend to
// zero), then transposed so positions and normals are transformed 8 vertices at a time.
template <int Slots>
EIGEN_ALWAYS_INLINE BlockMatrices BlendBlock(const PackedSkin& skin, const AffineF* transforms,
                                             int block) {
  const BlockView b = ViewOf(skin, block);
  Float8 lo[kSkinBlock], hi[kSkinBlock];
#pragma GCC unroll 8
  for (int l = 0; l < kSkinBlock; ++l) {  // every lane: past the mesh, padding blends to 0
    Blend<Slots>(transforms, b.offsets + l * b.slots, b.weights + l * b.slots, b.slots, &lo[l],
                 &hi[l]);
  }
  BlockMatrices m(lo, hi);
  m.AddIdentity(skin.rest_weight.data() + b.begin);  // vertices without influence: at rest
  return m;
}

// The block's positions and renormalised normals under its matrices m, written as rows.
// Whole: the block has kSkinBlock vertices (every block but a short last one).
template <bool Whole>
EIGEN_ALWAYS_INLINE void WriteBlock(const PackedSkin& skin, const BlockMatrices& m, int block,
                                    float* out_p, float* out_n) {
  const int begin = block * kSkinBlock;
  const int count = Whole ? kSkinBlock : skin.vertex_count - begin;
  StoreRows(m.Apply(LoadBlock(skin.positions, block), true), count, out_p + 3 * begin);
  if (out_n == nullptr) return;
  StoreRows(Unit(m.Apply(LoadBlock(skin.normals, block), false)), count, out_n + 3 * begin);
}

// Blocks [first, last), all of the same slot count, in one loop: the kernel's constants (the
// transposes' and stores' lane patterns) stay in registers from block to block. A short last
// block of the mesh comes after the loop.
template <int Slots>
void SkinRun(const PackedSkin& skin, const AffineF* transforms, int first, int last, float* out_p,
             float* out_n) {
  const bool short_last = last == skin.block_count() && skin.vertex_count % kSkinBlock != 0;
  const int whole_end = short_last ? last - 1 : last;
  for (int block = first; block < whole_end; ++block) {
    WriteBlock<true>(skin, BlendBlock<Slots>(skin, transforms, block), block, out_p, out_n);
  }
  if (whole_end < last) {
    WriteBlock<false>(skin, BlendBlock<Slots>(skin, transforms, whole_end), whole_end, out_p,
                      out_n);
  }
}

using RunFunction = void (*)(const PackedSkin&, const AffineF*, int, int, float*, float*);

// The kernel for blocks of `slots` slots: unrolled for the common counts.
RunFunction KernelFor(int slots) {
  switch (slots) {
    case 1:
      return &SkinRun<1>;
    case 2:
      return &SkinRun<2>;
    case 3:
      return &SkinRun<3>;
    case 4:
      return &SkinRun<4>;
    case 8:
      return &SkinRun<8>;
    default:
      return &SkinRun<0>;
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
  for (int block = first_block; block < last_block;) {  // runs of blocks of one slot count
    const int slots = skin.slots[static_cast<size_t>(block)];
    int end = block + 1;
    while (end < last_block && skin.slots[static_cast<size_t>(end)] == slots) ++end;
    KernelFor(slots)(skin, table, block, end, positions->data(), out_n);
    block = end;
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
