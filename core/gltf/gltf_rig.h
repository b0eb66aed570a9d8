// A glTF 2.0 scene as a Marionette rig and clip, so that the editor, `ik`, `render` and `export`
// pose and key glTF characters (`eval` and `info` keep the specification's own evaluation,
// gltf_evaluation.h).
//
// Rest space is the skin's mesh space (bind space); the rest pose is the bind pose.
// Bones: the joints of the first skin, in its order, named after their nodes ("joint_<i>" when
// a node has no name or a name already taken); a bone's parent is its nearest ancestor node
// that is a joint. A joint's bind frame is inverseBindMatrix⁻¹ (orthonormalised); its bone runs
// from the joint to its first child joint (canonical x toward it, length the distance), and
// canonical y is the first of the bind frame's z, x, y axes not within 25° of the bone. A joint
// without a child joint continues its parent's direction at half its parent's length (a lone
// root keeps its bind frame, length 0). Limits are free; weight column = joint index.
// Mesh: every primitive of the nodes that use the first skin, in node order, in mesh space, with
// their JOINTS/WEIGHTS (renormalised; vertices whose weights sum to 0 stay at rest). Normals are
// computed when a primitive has none. Meshes of other skins or without a skin are left out.
// Motion (animation `animation`): a joint's rotation channel becomes a quaternion track
// (animation::Track::quaternion) whose keys are a · k · b (and so its tangents), with a, b the
// constant rotations that take the node's local rotation to the bone's canonical frame; left
// and right products commute with slerp, normalisation and the cubic spline, so sampling the
// track gives exactly what the specification gives, at any time. STEP, LINEAR and CUBICSPLINE
// keep their interpolation. The root joint's translation channel becomes the root translation
// (LINEAR keys are exact; STEP and CUBICSPLINE are sampled at their keys, with a warning).
// Translation channels of other joints, scale channels and animated non-joint nodes cannot be
// represented; they are left out with a warning when their values change.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"
#include "core/io/rig_file.h"

namespace marionette::gltf {

// `animation`: an index into scene.animations, −1 for none. Errors name `file`: a scene without
// a skin, or joints that do not form a valid skeleton.
Result<io::RigFile> GltfRig(const io::GltfScene& scene, int animation, std::string_view file);

// io::ReadGltf then GltfRig with the first animation (if any).
Result<io::RigFile> ReadGltfRig(const std::string& path);

}  // namespace marionette::gltf
