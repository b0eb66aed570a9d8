// `marionette export INPUT -o OUT.glb|OUT.gltf`: the rig, its mesh and skin, and its keyframes
// as a glTF 2.0 animation (edit::ExportDocument).
#pragma once

#include <CLI/CLI.hpp>

#include "app/cli/verb.h"

namespace marionette::cli {

// Declares the verb on `root`; its run returns the exit code (0, 1 when the file cannot be written,
// 2 for bad usage or input).
Verb AddExportVerb(CLI::App* root);

}  // namespace marionette::cli
