// Gives a rig that has a mesh but no skin weights automatic ones (bone heat, BoneHeatWeights).
#pragma once

#include <string>
#include <vector>

#include "core/rig/rig.h"

namespace marionette::skinning {

// When `rig` has a mesh, no weights and at least one bone with a weight column, computes bone
// heat weights and appends a note saying so to *notes; when that fails, appends why and leaves
// the rig without weights. Returns whether weights were computed.
bool EnsureSkinWeights(rig::Rig* rig, std::vector<std::string>* notes);

}  // namespace marionette::skinning
