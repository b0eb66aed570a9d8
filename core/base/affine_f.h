// AffineF: a rigid or affine 3D transform in single precision, laid out for SIMD: the four
// columns of the 3x4 matrix [A | t], each padded to 4 floats, in one 64-byte block (one cache
// line) held as two 8-lane vectors:
//   lo = A.col(0), 0, A.col(1), 0        hi = A.col(2), 0, t, 1.
// A point p maps to A p + t = c0 px + c1 py + c2 pz + c3: two 8-lane multiply-adds and one fold
// of the halves, no horizontal sums; a weighted sum of transforms (linear blend skinning) is two
// multiply-adds per bone. The float kernels (docs/PERFORMANCE.md, "Float kernels") use it; the
// double reference keeps Eigen's Affine3d. Vectors are GCC/clang vector extensions: 8 lanes of
// float is one AVX register (two SSE ones where that is all the target has). 8 rather than 16
// lanes: on the machines measured, 512-bit multiply-adds ran at a third of the 256-bit rate
// (docs/PERFORMANCE.md).
#pragma once

#include <vector>

#include "core/base/math_types.h"

namespace marionette {

using Float8 = float __attribute__((vector_size(32)));  // 8 lanes: two columns
using Float4 = float __attribute__((vector_size(16)));  // 4 lanes: one column

struct alignas(64) AffineF {
  Float8 lo;  // columns 0 and 1 (x, y, z, 0 each)
  Float8 hi;  // column 2 (x, y, z, 0) and the translation (x, y, z, 1)

  static constexpr Float8 kIdentityLo = {1, 0, 0, 0, 0, 1, 0, 0};
  static constexpr Float8 kIdentityHi = {0, 0, 1, 0, 0, 0, 0, 1};
  static AffineF Identity() { return AffineF{kIdentityLo, kIdentityHi}; }
  // The float of each entry of t (rounded to nearest).
  static AffineF FromAffine(const Affine& t);
  Affine ToAffine() const;
  // Entry (i, j) of the 3x4 matrix, i < 3, j < 4.
  float operator()(int i, int j) const { return j < 2 ? lo[4 * j + i] : hi[4 * (j - 2) + i]; }
};

using AffineFList = std::vector<AffineF>;  // 64-byte aligned by operator new (C++17)

// The float of every transform of `transforms` into *out (resized), or returned.
void ToAffineF(const AffineList& transforms, AffineFList* out);
AffineFList ToAffineF(const AffineList& transforms);

// The sum of the halves of v: lanes 0–3 plus lanes 4–7.
inline Float4 FoldHalves(const Float8& v) {
  return __builtin_shufflevector(v, v, 0, 1, 2, 3) + __builtin_shufflevector(v, v, 4, 5, 6, 7);
}

// m applied to (x, y, z, h): c0 x + c1 y + c2 z + c3 h, with h = 1 for a point and 0 for a
// direction. Lanes 0–2 are the result; lane 3 is h.
inline Float4 Apply(const Float8& lo, const Float8& hi, float x, float y, float z, float h) {
  return FoldHalves(lo * Float8{x, x, x, x, y, y, y, y} + hi * Float8{z, z, z, z, h, h, h, h});
}

}  // namespace marionette
