#include "core/kinematics/euler_angles_to_rotations_f.h"

#include <numbers>

namespace marionette::kinematics {
namespace {

using Int8 = int32_t __attribute__((vector_size(32)));

constexpr int kLanes = 8;

Float8 Splat(float v) { return Float8{v, v, v, v, v, v, v, v}; }

// Lanes of a where mask is set (all ones), else b.
Float8 Select(const Int8& mask, const Float8& a, const Float8& b) { return mask ? a : b; }

// The angles of bones [first, first + 8) by channel into x (lanes past the end: 0°).
void Channels(std::span<const Float4> xzx, size_t first, Float8 x[3]) {
  alignas(32) float c[3][kLanes] = {};
  for (size_t l = 0; l < kLanes && first + l < xzx.size(); ++l) {
    for (int k = 0; k < 3; ++k) c[k][l] = xzx[first + l][k];
  }
  for (int k = 0; k < 3; ++k) __builtin_memcpy(&x[k], c[k], sizeof(Float8));
}

}  // namespace

void SinCosDegrees(const Float8& degrees, Float8* sine, Float8* cosine) {
  // q = the nearest integer to degrees / 90 (adding and removing 1.5 · 2^23 rounds to nearest).
  const Float8 magic = Splat(12582912.0f);
  const Float8 q = (degrees * Splat(1.0f / 90) + magic) - magic;
  // r = degrees − 90 q exactly, with or without a fused multiply-add: 64 q is exact (a power of
  // two), and so is 26 q for |q| < 2^24 / 26; both subtractions take numbers within a factor of
  // two of each other (Sterbenz). So r is exact for |degrees| below about 5.8e7°.
  const Float8 r = (degrees - q * Splat(64)) - q * Splat(26);
  const Float8 x = r * Splat(static_cast<float>(std::numbers::pi / 180)), x2 = x * x;
  // Taylor polynomials to x⁹ and x¹⁰ on |x| ≤ π/4 (truncation below 2e-9 and 2e-10).
  const Float8 s =
      x * (Splat(1) +
           x2 * (Splat(-1.0f / 6) + x2 * (Splat(1.0f / 120) +
                                          x2 * (Splat(-1.0f / 5040) + x2 * Splat(1.0f / 362880)))));
  const Float8 c =
      Splat(1) +
      x2 * (Splat(-0.5f) + x2 * (Splat(1.0f / 24) +
                                 x2 * (Splat(-1.0f / 720) +
                                       x2 * (Splat(1.0f / 40320) + x2 * Splat(-1.0f / 3628800)))));
  // Quadrant q mod 4: (sin, cos) = (s, c), (c, −s), (−s, −c), (−c, s).
  const Int8 n = __builtin_convertvector(q, Int8);
  const Int8 odd = (n & 1) != 0;
  const Float8 sin_abs = Select(odd, c, s), cos_abs = Select(odd, s, c);
  *sine = Select((n & 2) != 0, -sin_abs, sin_abs);
  *cosine = Select(((n + 1) & 2) != 0, -cos_abs, cos_abs);
}

void EulerAnglesToRotationsF(std::span<const Float4> xzx_degrees, RotationBlocksF* rotations) {
  rotations->resize((xzx_degrees.size() + kLanes - 1) / kLanes);
  for (size_t b = 0; b < rotations->size(); ++b) {
    Float8 theta[3], s1, c1, s2, c2, s3, c3;
    Channels(xzx_degrees, b * kLanes, theta);
    SinCosDegrees(theta[0], &s1, &c1);
    SinCosDegrees(theta[1], &s2, &c2);
    SinCosDegrees(theta[2], &s3, &c3);
    // Rx(θ3) · Rz(θ2) · Rx(θ1) multiplied out, as EulerAnglesToRotation has it.
    Float8(&m)[3][3] = (*rotations)[b].m;
    m[0][0] = c2;
    m[0][1] = -s2 * c1;
    m[0][2] = s2 * s1;
    m[1][0] = c3 * s2;
    m[1][1] = c3 * c2 * c1 - s3 * s1;
    m[1][2] = -c3 * c2 * s1 - s3 * c1;
    m[2][0] = s3 * s2;
    m[2][1] = s3 * c2 * c1 + c3 * s1;
    m[2][2] = -s3 * c2 * s1 + c3 * c1;
  }
}

}  // namespace marionette::kinematics
