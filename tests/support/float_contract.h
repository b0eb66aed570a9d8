// The float kernels' precision contract (docs/PERFORMANCE.md, "Float kernels"), measured.
//
// Positions: the largest coordinate difference from the double result divided by the extent,
// the largest absolute coordinate of the rest or the double posed mesh; the contract is ≤ 1e-6.
// Normals: the largest coordinate difference from the double unit normal, times
// min(1, ‖Σ_k w_k A_k n̂‖) (the length of the vertex's unnormalised blended normal: a blend of
// rotations that turn the normal apart is short, and renormalising it magnifies rounding by its
// inverse in any precision); the contract is ≤ 1e-6.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/base/math_types.h"
#include "core/rig/rig.h"
#include "core/rig/skin_weights.h"

namespace marionette::testing {

double PositionErrorPerExtent(const MatX3d& rest, const MatX3d& reference, const MatX3f& actual);

// `reference` are the double kernel's unit normals (#V by 3); `actual` the float kernel's. With
// empty `weights` no error is scaled (DQS: its normals are rotated, never shortened).
double ScaledNormalError(const MatX3d& rest_normals, const rig::SkinWeights& weights,
                         const AffineList& transforms, const MatX3d& reference,
                         const MatX3f& actual);

// Forward kinematics, per bone i: the posed head and tip (T_i applied to the rest head,
// rest_T_i's translation, and to the rest tip, rest_T_i · (length, 0, 0)) against the double
// ones, divided by the extent, the largest absolute coordinate of the rest or the double posed
// heads and tips (at least 1); and the entries of T_i's linear part against the double ones,
// divided by max(1, their largest magnitude). The larger of the two; the contract is ≤ 1e-6.
// (A transform's translation is where the rest-space origin goes, far from most bones: its error
// is the linear part's times that distance, and is no measure of what is drawn.)
double TransformErrorPerExtent(const rig::Skeleton& s, const AffineList& reference,
                               const AffineList& actual);

// Random twist-bend-twist angles (#bones, degrees), each channel uniform within its limits, or
// in ±180° where a channel has none (min == max == 0).
std::vector<Vec3> RandomInLimitAngles(const rig::Skeleton& s, std::mt19937* rng);

// The largest errors of the float skinning kernels against the double ones on a rig, over
// random poses: each channel uniform within its limits (±180° where a channel is free of
// limits), a root translation in [-1, 1]³ × the rig's rest size.
struct FloatSkinningErrors {
  double lbs_position = 0, lbs_normal = 0;     // LinearBlendSkinningF against LinearBlendSkinning
  double dqs_position = 0, dqs_normal = 0;     // DualQuaternionSkinningF against the double DQS
  int dqs_fallbacks = 0, dqs_fallbacks_f = 0;  // vertices skinned by LBS, summed over the poses
};

FloatSkinningErrors MeasureFloatSkinning(const rig::Rig& rig, int poses, std::uint32_t seed);

}  // namespace marionette::testing
