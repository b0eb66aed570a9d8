// A BVH file as a Marionette rig and clip (the lecture's motion capture): bones from the joint
// offsets, one key per frame.
//
// Rest pose: every joint's rotation channels at 0 and its position channels at 0, so joint j
// sits at the sum of the offsets from its root down to it (the file's units and axes).
// Bones: one per joint, in file order, named as in the file, parent as in the file, no weight
// column, limits free (±1e10°). A joint's bone runs from the joint to its first child joint, or
// to its End Site when it has no child joint; it has length 0 when that point is the joint
// itself (or there is none). Canonical frame (bone.h): x along the bone, y the part of the first
// of +Z, +Y, +X least parallel to it that is perpendicular to x (rig::MakeBone); a bone of
// length 0 has the file's axes.
// Motion: the joint's rotation Q in frame f (its rotation channels multiplied in the order
// listed, io::BvhLocalTransform) becomes the key at f · frame time of angles xzx with
// R(xzx) = R0ᵀ Q R0 (R0 the bone's canonical axes), which rotates the bone about its joint as Q
// does; the angles are taken nearest to the previous frame's, so they do not jump by 360°. Keys
// are linear. A joint's position channels (the root's, or any other joint's) become its bone's
// translation track (animation::VectorTrack), one linear key per frame: R0ᵀ p, p the channels'
// values (the joint's move from its offset). The range is frame 0 to F − 1 at 1 / frame time
// frames per second.
#pragma once

#include <string_view>

#include "core/base/result.h"
#include "core/io/bvh_reader.h"
#include "core/io/rig_file.h"

namespace marionette::io {

// The rig (skeleton only: no mesh, no weights, no IK handles), clip and range of `bvh`. `file`
// names the rig, the clip and the warnings. Errors (from rig::Skeleton::Create) name `file`.
Result<RigFile> BvhRig(const BvhFile& bvh, std::string_view file);

// ReadBvh then BvhRig.
Result<RigFile> ReadBvhRig(const std::string& path);

}  // namespace marionette::io
