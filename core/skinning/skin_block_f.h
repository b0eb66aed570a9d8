// What the float skinning kernels share (linear_blend_skinning_f.cpp,
// dual_quaternion_skinning_f.cpp): a view of one PackedSkin block, the block's coordinates as
// 8-lane vectors (one vertex per lane), the 8x8 transpose that turns eight per-vertex blends into
// per-entry vectors, renormalising, and writing lanes back as interleaved x y z rows.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "core/base/affine_f.h"
#include "core/skinning/packed_skin.h"

namespace marionette::skinning {

static_assert(kSkinBlock == 8, "a block is one 8-lane vector per coordinate");

struct BlockView {
  int begin = 0;                     // first vertex
  int count = 0;                     // vertices, ≤ kSkinBlock
  int slots = 0;                     // per vertex
  const int32_t* bones = nullptr;    // count × slots
  const int32_t* offsets = nullptr;  // count × slots, PackedSkin::offsets
  const float* weights = nullptr;    // count × slots
};

inline BlockView ViewOf(const PackedSkin& skin, int block) {
  const size_t b = static_cast<size_t>(block);
  const int begin = block * kSkinBlock;
  return BlockView{begin,
                   std::min(kSkinBlock, skin.vertex_count - begin),
                   skin.slots[b],
                   skin.bones.data() + skin.first[b],
                   skin.offsets.data() + skin.first[b],
                   skin.weights.data() + skin.first[b]};
}

// x, y and z of a block's vertices (lane l = vertex begin + l): PackedSkin::positions or normals.
struct Lanes3 {
  Float8 x, y, z;
};

inline Lanes3 LoadBlock(const std::vector<float>& by_block, int block) {
  Lanes3 v;
  const float* p = by_block.data() + static_cast<size_t>(block) * 3 * kSkinBlock;
  std::memcpy(&v.x, p, sizeof(Float8));
  std::memcpy(&v.y, p + kSkinBlock, sizeof(Float8));
  std::memcpy(&v.z, p + 2 * kSkinBlock, sizeof(Float8));
  return v;
}

// out[j][l] = rows[l][j]: eight rows of 8 lanes transposed (unpack, shuffle, then half swaps).
inline void Transpose8(const Float8 rows[8], Float8 out[8]) {
  Float8 t[8], u[8];
  for (int i = 0; i < 4; ++i) {
    t[2 * i] = __builtin_shufflevector(rows[2 * i], rows[2 * i + 1], 0, 8, 1, 9, 4, 12, 5, 13);
    t[2 * i + 1] =
        __builtin_shufflevector(rows[2 * i], rows[2 * i + 1], 2, 10, 3, 11, 6, 14, 7, 15);
  }
  for (int i = 0; i < 2; ++i) {
    const Float8 &a = t[4 * i], &b = t[4 * i + 1], &c = t[4 * i + 2], &d = t[4 * i + 3];
    u[4 * i] = __builtin_shufflevector(a, c, 0, 1, 8, 9, 4, 5, 12, 13);
    u[4 * i + 1] = __builtin_shufflevector(a, c, 2, 3, 10, 11, 6, 7, 14, 15);
    u[4 * i + 2] = __builtin_shufflevector(b, d, 0, 1, 8, 9, 4, 5, 12, 13);
    u[4 * i + 3] = __builtin_shufflevector(b, d, 2, 3, 10, 11, 6, 7, 14, 15);
  }
  for (int j = 0; j < 4; ++j) {
    out[j] = __builtin_shufflevector(u[j], u[4 + j], 0, 1, 2, 3, 8, 9, 10, 11);
    out[4 + j] = __builtin_shufflevector(u[j], u[4 + j], 4, 5, 6, 7, 12, 13, 14, 15);
  }
}

// The entries of eight blended AffineFs (lane l = the block's vertex l), by entry: the result of
// transposing their lo and hi halves. m[j][i] is entry (i, j) of the 3x4 matrix.
struct BlockMatrices {
  Float8 m[4][3] = {};

  BlockMatrices() = default;
  BlockMatrices(const Float8 lo[8], const Float8 hi[8]) {
    Float8 a[8], b[8];
    Transpose8(lo, a);  // columns 0 and 1: a[4 j + i]
    Transpose8(hi, b);  // column 2 and the translation
    for (int i = 0; i < 3; ++i) {
      m[0][i] = a[i];
      m[1][i] = a[4 + i];
      m[2][i] = b[i];
      m[3][i] = b[4 + i];
    }
  }
  // Adds weight[l] times the identity to lane l (8 weights).
  void AddIdentity(const float* weight) {
    Float8 w;
    std::memcpy(&w, weight, sizeof(w));
    for (int i = 0; i < 3; ++i) m[i][i] += w;
  }
  // Lane l set to the entries of t.
  void SetLane(int l, const Float8& lo, const Float8& hi) {
    for (int i = 0; i < 3; ++i) {
      m[0][i][l] = lo[i];
      m[1][i][l] = lo[4 + i];
      m[2][i][l] = hi[i];
      m[3][i][l] = hi[4 + i];
    }
  }
  // The linear part applied to the lanes of v, plus the translation when `point`.
  EIGEN_ALWAYS_INLINE Lanes3 Apply(const Lanes3& v, bool point) const {
    const auto row = [&](int i) {
      const Float8 linear = m[0][i] * v.x + m[1][i] * v.y + m[2][i] * v.z;
      return point ? linear + m[3][i] : linear;
    };
    return Lanes3{row(0), row(1), row(2)};
  }
};

// v divided by its length, lane by lane; zero vectors stay zero. The exact IEEE square root and
// division, vectorised across the lanes (the core builds with -fno-math-errno, so sqrt has no
// errno path to keep it scalar).
inline Lanes3 Unit(const Lanes3& v) {
  const Float8 length2 = v.x * v.x + v.y * v.y + v.z * v.z;
  Float8 inverse;
  for (int l = 0; l < kSkinBlock; ++l) inverse[l] = 1.0f / __builtin_sqrtf(length2[l]);
  inverse = length2 > 0 ? inverse : Float8{};
  return Lanes3{v.x * inverse, v.y * inverse, v.z * inverse};
}

// Writes lanes [0, count) as interleaved rows x y z to out (count × 3 floats): three vector
// stores for a full block.
inline void StoreRows(const Lanes3& v, int count, float* out) {
  const Float8 a0 = __builtin_shufflevector(v.x, v.y, 0, 8, 0, 1, 9, 0, 2, 10);
  const Float8 a1 = __builtin_shufflevector(v.x, v.y, 0, 3, 11, 0, 4, 12, 0, 5);
  const Float8 a2 = __builtin_shufflevector(v.x, v.y, 13, 0, 6, 14, 0, 7, 15, 0);
  const Float8 r0 = __builtin_shufflevector(a0, v.z, 0, 1, 8, 3, 4, 9, 6, 7);
  const Float8 r1 = __builtin_shufflevector(a1, v.z, 10, 1, 2, 11, 4, 5, 12, 7);
  const Float8 r2 = __builtin_shufflevector(a2, v.z, 0, 13, 2, 3, 14, 5, 6, 15);
  if (count == kSkinBlock) {  // three vector stores
    std::memcpy(out, &r0, sizeof(Float8));
    std::memcpy(out + kSkinBlock, &r1, sizeof(Float8));
    std::memcpy(out + 2 * kSkinBlock, &r2, sizeof(Float8));
    return;
  }
  for (int l = 0; l < count; ++l) {  // lane by lane: no library call to clobber the registers
    out[3 * l] = v.x[l];
    out[3 * l + 1] = v.y[l];
    out[3 * l + 2] = v.z[l];
  }
}

}  // namespace marionette::skinning
