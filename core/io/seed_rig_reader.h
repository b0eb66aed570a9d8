// Reads a seed rig: the lecture assignment's JSON skeleton with its PLY mesh and DMAT weights
// (format: ../shared/data/README.md).
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/io/rig_file.h"

namespace marionette::io {

class JsonDocument;

// The seed rig of the JSON file at `json_path`.
//
// Bones ("bones": array, required): parent_id, weight_id (-1 = no weight column), length,
// rest_T (4x4 row-major rows, canonical frame -> rest space, rigid), xzx_min/xzx_max (degrees),
// optional name ("bone_<i>" otherwise). The skeleton may reorder bones parent-before-child; all
// indices in the result (tracks, ik_handles) are skeleton indices; ik_constraints (an int or an
// array of ints) become handles with chains to the root, not pinned.
// "model.file" / "weights.file" are relative to the JSON's folder. No "model": no mesh. A weights
// file that does not exist: no weights and a warning; one that exists must be a regular file (not a
// device or folder) holding a valid DMAT with one row per mesh vertex. "fk_animation" (optional):
// [{bone_id, keys: [{t (seconds), xzx (degrees)}]}], times finite and strictly increasing, at most
// one entry per bone. The rig and clip are named after the JSON file without extension. Errors
// name the file and the JSON path ("robot-arm.json: bones[3].rest_T[1][2]: not a number (got a
// string)"); errors inside the PLY or DMAT name that file.
Result<RigFile> ReadSeedRig(const std::string& json_path);

// The same for the JSON already parsed from `json_path` (its folder finds the mesh and weights).
Result<RigFile> ReadSeedRig(const JsonDocument& document, const std::string& json_path);

}  // namespace marionette::io
