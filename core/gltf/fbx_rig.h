// An FBX file as a Marionette rig and its clips: the file as a scene (io::ReadFbxScene: units
// and axes converted, every influence, every animation stack), then the glTF import's mapping
// (gltf_rig.h), so that the editor and every verb pose and key FBX characters as they do glTF.
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/io/rig_file.h"

namespace marionette::gltf {

// Errors name the file: one assimp cannot read, one without a skin ("no skin: there is no
// skeleton to pose"), a choice the file lacks. Warnings: the scene's, then the mapping's.
Result<io::RigFile> ReadFbxRig(const std::string& path, const io::RigFileChoice& choice = {});

}  // namespace marionette::gltf
