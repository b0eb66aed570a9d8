// A Marionette rig with its clip as a glTF 2.0 scene (export; io::WriteGltf writes it).
//
// Nodes: one per bone, in skeleton order, named as the bone, with the bone's parent; then, for a
// rig with a mesh, a last root node holding the mesh (and the skin when the rig has weights).
// A bone's node is its canonical frame: global(node) at rest = rest_T, so its local transform is
// rest_T(parent)⁻¹ · rest_T (rigid: translation and rotation, scale 1), and the skin's
// inverseBindMatrix is rest_T⁻¹ (joint matrices are the identity at rest). A pose with local
// rotations R_i (kinematics::Pose) gives global(node) = T_i · rest_T, i.e. the local rotation
// L_i · R_i, and a root translation τ adds τ to every root's translation.
// Skin: joints = every bone node in skeleton order, skeleton = the first root, written even
// without a mesh (importers then still see a skeleton); JOINTS_0/1 and
// WEIGHTS_0/1 from the rig's weights (bone index = joint index), renormalised, unused slots
// joint 0 weight 0. A vertex without influences cannot be written (glTF weights sum to 1): it
// gets weight 1 on the first bone. Zero normals (vertices on no triangle) become +y.
// Animation: Catmull-Rom on Euler angles is not a quaternion spline, so the clip is baked: at
// every frame of the range (from frame max(0, start) — glTF times are ≥ 0 — to the end), each
// bone with a track gets its rotation key, LINEAR (slerp between frames, quaternions kept on
// one side so consecutive keys have a non-negative dot product), and each root gets a LINEAR
// translation channel when the clip has root translation. At the frames the glTF evaluation
// equals Marionette's up to float32 rounding. No tracks and no translation: no animation.
#pragma once

#include "core/animation/time_range.h"
#include "core/animation/track.h"
#include "core/io/gltf_scene.h"
#include "core/rig/rig.h"

namespace marionette::gltf {

io::GltfScene RigGltfScene(const rig::Rig& rig, const animation::Clip& clip,
                           const animation::TimeRange& range);

}  // namespace marionette::gltf
