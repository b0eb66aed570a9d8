// Copy/paste of poses by bone name, and mirrored paste for rigs with left/right pairs.
//
// Mirroring is across the plane x = 0 of rest space (the character's left-right plane when it
// faces ±z with y up). A bone's local rotation R (canonical frame, rest_T rotation A) acts in
// rest space as W = A R Aᵀ; its mirror image is M W M with M = diag(−1, 1, 1), and on the
// counterpart bone B (rest rotation A_B) that is R_B = A_Bᵀ M A R Aᵀ M A_B, converted back to
// twist-bend-twist angles nearest the counterpart's current angles. Applied to every bone of a
// rig whose rest pose is mirror-symmetric, the posed skeleton becomes the mirror image of the
// original. Bones without a side (spine, head) mirror onto themselves.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/math_types.h"
#include "core/rig/skeleton.h"

namespace marionette::edit {

// A copied pose: xzx degrees by bone name.
using PoseClipboard = std::map<std::string, Vec3>;

// The counterpart's name: swaps ".L"/".R", "_L"/"_R", ".l"/".r", "_l"/"_r" (at the end),
// "Left"/"Right", "left"/"right" (anywhere), "l_"/"r_", "L_"/"R_" (at the start). "" for a
// name without a side.
std::string MirroredBoneName(std::string_view name);

// The pose (#bones xzx degrees) of `bones` as a clipboard.
PoseClipboard CopyPose(const rig::Skeleton& skeleton, const std::vector<Vec3>& pose,
                       const std::vector<int>& bones);

// Writes clipboard entries onto bones of the same name in *pose; returns how many matched.
int PastePose(const rig::Skeleton& skeleton, const PoseClipboard& clipboard,
              std::vector<Vec3>* pose);

// Writes each entry, mirrored, onto its counterpart (or itself without a side); returns how
// many matched. Angles are clamped to the counterpart's limits.
int PastePoseMirrored(const rig::Skeleton& skeleton, const PoseClipboard& clipboard,
                      std::vector<Vec3>* pose);

// The mirrored twist-bend-twist angles for bone `to` of bone `from`'s angles (see above),
// nearest `reference`.
Vec3 MirrorAngles(const rig::Skeleton& skeleton, int from, int to, const Vec3& xzx,
                  const Vec3& reference);

}  // namespace marionette::edit
