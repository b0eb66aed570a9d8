// Skins a mesh by the chosen method: linear blend skinning (linear_blend_skinning.h) or
// dual-quaternion skinning (dual_quaternion_skinning.h), the CPU reference of shaders/skin.vert.
#pragma once

#include <string>
#include <string_view>

#include "core/base/math_types.h"
#include "core/rig/skin_weights.h"
#include "core/skinning/skinning_method.h"

namespace marionette::skinning {

// Inputs: rest_positions #V by 3 (rest space); rest_normals #V by 3 or 0 rows (then no normals
// are written); weights over #V vertices (or empty: the mesh stays at rest); transforms #bones
// (rest -> posed space, from FK). Outputs: *positions #V by 3 and *normals #V by 3 unit (posed
// space, normals only when rest_normals has rows). Returns the number of vertices that DQS
// skinned by LBS because a bone that moves them is not rigid (0 for LBS).
int SkinMesh(SkinningMethod method, const MatX3d& rest_positions, const MatX3d& rest_normals,
             const rig::SkinWeights& weights, const AffineList& transforms, MatX3d* positions,
             MatX3d* normals);

// The warning for `fallbacks` > 0 vertices skinned by LBS under DQS, naming `rig`.
std::string DqsFallbackWarning(std::string_view rig, int fallbacks);

}  // namespace marionette::skinning
