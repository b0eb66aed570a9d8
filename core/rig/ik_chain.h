// The bones an IK handle's chain spans (rig::IkHandleSetup::chain, ik::IkHandle::chain).
#pragma once

#include <vector>

#include "core/rig/skeleton.h"

namespace marionette::rig {

// `bone` and at most `chain` of its ancestors, nearest first; chain 0 = every ancestor up to the
// root (Blender's chain_count minus one). `bone` must be a bone of `skeleton`, chain ≥ 0.
std::vector<int> ChainBones(const Skeleton& skeleton, int bone, int chain);

}  // namespace marionette::rig
