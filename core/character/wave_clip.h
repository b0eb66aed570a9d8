// The default character's demo clip: a 3 s wave of the right arm, made to loop.
#pragma once

#include "core/animation/track.h"
#include "core/rig/skeleton.h"

namespace marionette::character {

// Keys (Catmull-Rom, seconds, xzx degrees) on the humanoid skeleton (HumanoidSkeleton): the right
// arm rises with the elbow bent and the forearm up, sways side to side three times with the hand
// flapping, and comes back down; the head turns towards the hand and the chest leans a little.
// Starts and ends at rest, so it loops. Every sampled angle stays inside the bones' limits.
animation::Clip WaveClip(const rig::Skeleton& skeleton);

}  // namespace marionette::character
