// Writes a seed rig: the JSON skeleton with its PLY mesh and DMAT weights, the files ReadSeedRig
// reads back (format: seed_rig_reader.h and ../shared/data/README.md).
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/rig/rig.h"

namespace marionette::io {

// The seed rig JSON of `skeleton`, ending with a newline:
//
//   {"model": {"file": <model_file>}, "weights": {"file": <weights_file>},
//    "bones": [{"name", "parent_id", "weight_id", "length", "rest_T", "xzx_min", "xzx_max"}, ...],
//    "ik_constraints": [<bone>, ...]}
//
// Bones are in skeleton order (parent_id, weight_id = weight_column and the ik_constraints are
// skeleton indices, which ReadSeedRig keeps because the order is already parent-before-child);
// rest_T is 4 row-major rows (canonical frame -> rest space, last row 0 0 0 1); length in the
// rig's units, limits in degrees; numbers with 17 significant digits. An empty file name omits
// its section; empty `ik_handle_bones` (skeleton indices) omits "ik_constraints".
std::string SeedRigJsonText(const rig::Skeleton& skeleton, const std::string& model_file,
                            const std::string& weights_file,
                            const std::vector<int>& ik_handle_bones);

// Writes `rig` as the seed rig `json_path` (e.g. "out/arm.json"): first <stem>.ply (WritePly)
// when the rig has a mesh and <stem>.dmat (WriteDmat of weights.ToDense) when it has weights,
// in the JSON's folder, then the JSON naming them (SeedRigJsonText). Every file is written
// atomically; the first error is returned (it names the file) and later files are not written.
// The animation clip is not part of `rig` and is not written.
Status WriteSeedRig(const rig::Rig& rig, const std::vector<int>& ik_handle_bones,
                    const std::string& json_path);

}  // namespace marionette::io
