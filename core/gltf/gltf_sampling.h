// Sampling glTF 2.0 animation channels exactly as the specification says (DESIGN §2): STEP holds
// the previous key, LINEAR interpolates (rotations by shortest-path slerp), CUBICSPLINE is a
// Hermite spline of (in-tangent, value, out-tangent) triples with tangents scaled by the key
// interval; times outside the keys clamp to the first or last key of that channel.
#pragma once

#include "core/base/math_types.h"
#include "core/io/gltf_scene.h"

namespace marionette::gltf {

// A translation or scale channel at time t (seconds).
Vec3 SampleVec3(const io::GltfChannel& channel, double t);
// A rotation channel at time t: a unit quaternion (keys are normalised before interpolating, as
// files round them).
Quat SampleRotation(const io::GltfChannel& channel, double t);

}  // namespace marionette::gltf
