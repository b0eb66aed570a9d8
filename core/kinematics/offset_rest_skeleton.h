// The skeleton whose rest pose is `skeleton` with its bones translated (and its roots moved by a
// root translation), so that rotation-only solvers (IK) pose a rig whose clip moves bones.
//
// With P_i the transform of bone i under identity rotations and the translations (pure
// translations, rest space), the new rest_T_i is P_i · rest_T_i. Forward kinematics of any
// rotations R on the new skeleton gives T'_i with T'_i · P_i = T_i, the transforms of R with
// the translations on `skeleton`: the bones' tips and heads are the same (their lengths are
// kept). Scales are not carried (a scaled bone would make rest_T non-rigid).
#pragma once

#include <span>

#include "core/base/math_types.h"
#include "core/rig/skeleton.h"

namespace marionette::kinematics {

// Inputs: `skeleton`; root_translation (rest-space units); translations: #bones bone translations
// (canonical frames, rest-space units) or empty. Output: the moved skeleton (same bones, order
// and names).
rig::Skeleton OffsetRestSkeleton(const rig::Skeleton& skeleton, const Vec3& root_translation,
                                 std::span<const Vec3> translations);

}  // namespace marionette::kinematics
