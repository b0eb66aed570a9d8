// Reading any file that is a rig by itself: a seed rig (.json) or BVH motion capture (.bvh).
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/io/seed_rig_reader.h"

namespace marionette::io {

// Whether `path` ends in ".bvh" (any case).
bool IsBvhPath(const std::string& path);

// ReadBvhRig for a BVH path, ReadSeedRig otherwise.
Result<SeedRig> ReadRigFile(const std::string& path);

}  // namespace marionette::io
