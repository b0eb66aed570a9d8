// A glTF 2.0 scene as a Marionette rig and clip, so that the editor, `ik`, `render` and `export`
// pose and key glTF characters (`eval` and `info` keep the specification's own evaluation,
// gltf_evaluation.h).
//
// Rest space is the skin's mesh space (bind space); the rest pose is the bind pose.
// Bones: the joints of the chosen skin (the first by default), in its order, named after their
// nodes ("joint_<i>" when a node has no name or a name already taken); a bone's parent is its
// nearest ancestor node that is a joint. A joint's bind frame is inverseBindMatrix⁻¹
// (orthonormalised); its bone runs from the joint to its first child joint (canonical x toward it,
// length the distance), and canonical y is the first of the bind frame's z, x, y axes not within
// 25° of the bone. A joint without a child joint continues its parent's direction at half its
// parent's length (a lone root keeps its bind frame, length 0). Limits are free; weight column =
// joint index. Mesh: every primitive of the nodes that use the chosen skin, in node order, in mesh
// space, with their JOINTS/WEIGHTS (renormalised; vertices whose weights sum to 0 stay at rest).
// Normals are computed when a primitive has none. Meshes of other skins or without a skin are left
// out. Motion (animation `animation`): each joint's node channels map to its bone's tracks by
// constant maps (the nodes between joints, the bind matrices and the bone's frame): rotation to a
// quaternion track (animation::Track::quaternion) with keys a · k · b, translation to a
// translation track c + σ·A·t and scale to a scale track σ'·s along the bone's scale axes
// (rig::Bone::scale_axes), tangents mapped likewise. The maps are affine in the channels' values,
// so STEP, LINEAR and CUBICSPLINE keep their keys and the rig evaluates as the specification
// does, at any time. A joint's constant node transform that differs from its bind pose becomes
// a one-key track. Bind matrices or nodes between joints that shear or scale unevenly cannot be
// held by a bone: a warning, and the nearest similarity is used. Animated nodes that are not
// joints are left out with a warning.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"
#include "core/io/rig_file.h"

namespace marionette::gltf {

// `skin`: an index into scene.skins (the rig's skeleton and mesh); `animation`: an index into
// scene.animations, the clip opened (RigFile::clip and clip_index), −1 for the rest pose. Every
// animation becomes one of RigFile::clips, in the file's order (named after it, or after the
// file); a file without animations has one clip of the rest pose. Errors name `file`: a scene
// without a skin, or joints that do not form a valid skeleton.
Result<io::RigFile> GltfRig(const io::GltfScene& scene, int skin, int animation,
                            std::string_view file);

// GltfRig with the skin and clip `choice` names (the first of each by default); a choice the
// scene lacks is an error listing what it has.
Result<io::RigFile> ChosenGltfRig(const io::GltfScene& scene, const io::RigFileChoice& choice,
                                  std::string_view file);

// io::ReadGltf then GltfRig with the chosen skin and clip (io::RigFileChoice: the first of each
// by default). A choice the file lacks is an error listing what it has.
Result<io::RigFile> ReadGltfRig(const std::string& path, const io::RigFileChoice& choice = {});

}  // namespace marionette::gltf
