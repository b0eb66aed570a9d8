// `marionette export INPUT -o OUT.glb|OUT.gltf`: the rig, its mesh and skin, and its keyframes
// as a glTF 2.0 animation (edit::ExportDocument).
#pragma once

#include <string>
#include <vector>

namespace marionette::cli {

// args: everything after "export". Returns the exit code.
int RunExport(const std::vector<std::string>& args);

const char* ExportHelp();

}  // namespace marionette::cli
