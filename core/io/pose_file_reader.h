// Reads a pose file: one twist-bend-twist rotation per bone.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/math_types.h"
#include "core/base/result.h"

namespace marionette::io {

// The #bones xzx angles (degrees, θ1 θ2 θ3 per DESIGN §2) of the pose file at `path`: a JSON array
// with one [θ1, θ2, θ3] per bone in skeleton order, or an object whose "pose" member is that array
// (the IK output format). Errors name the file and the JSON path: a count other than
// `bone_count`, an entry that is not an array of 3 ("[4]: expected an array of 3 elements"), a
// non-number ("[4][1]: not a number (got a string)"), invalid JSON ("line L, column C").
Result<std::vector<Vec3>> ReadPoseFile(const std::string& path, int bone_count);

// The same for the pose file's text already in memory; errors name `file`.
Result<std::vector<Vec3>> ParsePoseFile(std::string_view text, std::string_view file,
                                        int bone_count);

}  // namespace marionette::io
