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

}  // namespace marionette::testing
