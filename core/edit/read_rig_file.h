// Reading any file that is a rig by itself: a seed rig (.json), BVH motion capture (.bvh) or
// glTF 2.0 (.gltf, .glb), as the editor and the verbs open them.
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/io/seed_rig_reader.h"

namespace marionette::edit {

// io::ReadBvhRig for a BVH path, gltf::ReadGltfRig for glTF, io::ReadSeedRig otherwise.
Result<io::SeedRig> ReadRigFile(const std::string& path);

}  // namespace marionette::edit
