// The one way to open a file as a rig, for the editor, every verb and the tests: a seed rig
// (.json with bones), BVH motion (.bvh), glTF 2.0 (.gltf, .glb) or a keyframe file (a name
// ending in ".keys.json", or a ".json" whose "format" is "marionette-keys") with the rig it names.
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/io/rig_file.h"

namespace marionette::edit {

struct OpenRigFileOptions {
  // Compute bone-heat weights for a mesh that has none (skinning::EnsureSkinWeights, with its
  // note in the warnings). Only what skins the mesh asks for them: they take seconds on a large
  // mesh.
  bool automatic_weights = false;
  // The skin and clip to open (glTF files may have several; `--skin`, `--clip`): "" = the
  // first, or a keyframe file's own. A choice the file lacks is an error listing what it has.
  io::RigFileChoice choice;
};

// Opens `path` by its kind. A file that does not exist, or whose kind is none of the above, gives
// one error naming it ("foo.obj: unsupported file type \".obj\" (expected ...)"); errors inside a
// file name the file and the place. A keyframe file is parsed once: its header, then the rig it
// names (which must not be another keyframe file), then its keys matched to that rig by bone name
// (a fingerprint that differs is a warning); its range is the file's. The warnings are those of
// the rig, then those of the keys.
Result<io::RigFile> OpenRigFile(const std::string& path, const OpenRigFileOptions& options = {});

// Opens `path` as a keyframe file whatever its name, with the rig it names (`eval --anim`): a
// file that is not one fails on its "format" ("tiny.json: format: missing").
Result<io::RigFile> OpenKeyframeFile(const std::string& path,
                                     const OpenRigFileOptions& options = {});

// Reads the keyframe file at `path` against file->rig's skeleton (bones matched by name): its
// keys replace file->clip, its IK handles file->ik_handles and its range file->range; its
// warnings are appended. On error *file is unchanged.
Status ApplyKeyframeFile(const std::string& path, io::RigFile* file);

}  // namespace marionette::edit
