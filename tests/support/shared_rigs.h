// Every rig file of the shared data (../shared/data): the seed rigs (seed-rigs/*.json) and the
// glTF samples (gltf/**/*.gltf and *.glb), for tests that check a property on all of them.
#pragma once

#include <string>
#include <vector>

namespace marionette::testing {

// Absolute paths, sorted; empty when the shared data folder is absent.
std::vector<std::string> SharedRigFiles();

}  // namespace marionette::testing
