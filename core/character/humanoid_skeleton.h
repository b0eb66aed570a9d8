// The default character's skeleton: a 32-bone humanoid in an A-pose, built in code.
//
// Rest space: metres, +y up, the character faces +z, its left side is +x; feet on y ≈ 0.
// Bones: hips (root), spine.001–spine.003, neck, head, and per side (.L at +x, .R its mirror
// image in x = 0): clavicle, upper_arm, forearm, hand, thumb.01–02, finger.01–03, thigh, shin,
// foot, toe.
//
// Frames: canonical x runs along the bone; canonical y is the direction the tip moves for a
// positive bend (θ2): forward for hips, spine, neck, head, upper arms, forearms and thighs;
// backward for shins; up for clavicles, feet and toes; towards the palm for hands, fingers and
// thumbs. So elbows, knees and fingers bend one way: their θ2 range is [0, max]. A .R bone's frame
// is the mirror of its .L bone's with z negated (right-handed), so a mirrored pose has equal bends
// and negated twists, and the .R twist limits are the .L ones negated.
//
// IK (rig::Bone::stiffness, preferred_xzx): hips 0.95, spine 0.85, neck 0.7, clavicles 0.5 and
// hands 0.3 stiff on every channel, the forearms' and shins' last twist 0.8, the feet's bend and
// twist 0.6, the rest 0; forearms and shins prefer (0°, 90°, 0°), so a straight elbow folds
// forward and a straight knee backward.
#pragma once

#include "core/rig/skeleton.h"

namespace marionette::character {

// The skeleton; every bone has a weight column (its index).
rig::Skeleton HumanoidSkeleton();

}  // namespace marionette::character
