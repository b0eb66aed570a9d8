// Small skeletons built in code for tests whose values are derived by hand.
#pragma once

#include <vector>

#include "core/rig/rig.h"
#include "core/rig/skeleton.h"

namespace marionette::testing {

// A bone with rest_T = translation(tail) · rotation(rotation), unlimited (±180° on each channel).
rig::Bone MakeBone(int parent, const Vec3& tail, double length,
                   const Mat3& rotation = Mat3::Identity());

// The rigid map: rotation by `degrees` about `axis` (through the origin), then `translation`.
Affine RigidTransform(const Vec3& axis, double degrees, const Vec3& translation);

// Rotation by `degrees` about the line through `pivot` along `axis`.
Affine RotationAbout(const Vec3& axis, double degrees, const Vec3& pivot);

// A straight chain of `count` bones along +x, each of length `length`, bone 0 at the origin,
// every channel limited to ±`limit_degrees`.
rig::Skeleton MakeChain(int count, double length, double limit_degrees = 180);

// MakeChain as a rig named "chain", without a mesh.
rig::Rig MakeChainRig(int count, double length);

// A 22-bone humanoid in a T-pose, for the IK benchmark and tests (lighter than the default
// character's 32 bones of core/character, and without its stiffness: the solver's plain case).
// Metres, y up, facing +z: hips (root), 3 spine bones, neck, head, and per side clavicle, upper
// arm, forearm, hand, thigh, shin, foot, toes (names "hand_l", "foot_r", ...). Elbows and knees
// bend one way (θ2 in [0, 150]°) with locked or small twists.
rig::Skeleton MakeTPoseHumanoid();

}  // namespace marionette::testing
