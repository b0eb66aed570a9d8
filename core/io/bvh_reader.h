// Reads BVH motion capture files (Biovision Hierarchy): the joint hierarchy and the motion frames.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/math_types.h"
#include "core/base/result.h"

namespace marionette::io {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

struct BvhJoint {
  std::string name;
  int parent = -1;             // index into BvhFile::joints, −1 for a root
  Vec3 offset = Vec3::Zero();  // from the parent joint (or the origin), the file's units
  std::vector<BvhChannel> channels;
  int first_channel = 0;         // index of the joint's first value in a frame
  std::optional<Vec3> end_site;  // the End Site's offset from this joint, if it has one
};

struct BvhFile {
  std::vector<BvhJoint> joints;  // in file order: every parent before its children
  int channel_count = 0;         // values per frame, the sum over the joints
  double frame_time = 0;         // seconds per frame, > 0
  // #frames by channel_count; rotations in degrees, positions in the file's units.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> frames;
};

// Parses BVH text: "HIERARCHY", one or more "ROOT name { OFFSET x y z CHANNELS n c1 .. cn
// (JOINT name { ... } | End Site { OFFSET x y z })* }", then "MOTION", "Frames: F",
// "Frame Time: dt" and F lines of channel_count numbers. Channel names are X/Y/Zposition and
// X/Y/Zrotation in any order and number (≤ 6). Every error names `file` and the line ("walk.bvh:
// line 40: frame 3 has 62 values, expected 63"): unknown keywords and channels, a CHANNELS
// count that differs from the names listed, duplicate joint names, a frame with the wrong number
// of values, a value that is not a finite number, fewer or more frames than "Frames:" says, a
// frame time ≤ 0, the end of the file inside the hierarchy, and joints nested more than 256 deep.
Result<BvhFile> ParseBvh(std::string_view text, std::string_view file);

// Reads and parses the BVH file at `path` (errors name its base name).
Result<BvhFile> ReadBvh(const std::string& path);

// Joint `joint`'s local transform in frame `frame`: T(offset + position channels) · R, where R is
// the product of its rotation channels in the order listed (e.g. "Zrotation Xrotation Yrotation"
// gives Rz · Rx · Ry), angles in degrees. The joint's global transform is its parent's times this.
Affine BvhLocalTransform(const BvhFile& bvh, int joint, int frame);

}  // namespace marionette::io
