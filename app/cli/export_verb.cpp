#include "app/cli/export_verb.h"

#include <iostream>

#include "app/cli/cli_args.h"
#include "app/cli/option_groups.h"
#include "core/edit/open_document.h"

namespace marionette::cli {
namespace {

constexpr const char* kDescription =
    "Writes the rig and its keys as glTF 2.0.\n"
    "A node per bone, the mesh, its skin and the keyframes: .glb is binary, .gltf is text with "
    "the buffer embedded. Every clip becomes an animation: imported quaternion, translation and "
    "scale tracks key for key, Euler-angle tracks baked at every frame of the range (LINEAR "
    "rotation keys, slerp between frames), so another tool plays what Marionette plays.";

struct ExportOptions {
  std::string input, output;
  io::RigFileChoice choice;
  skinning::SkinningMethod skinning = skinning::SkinningMethod::kLinearBlend;
};

int RunExport(const ExportOptions& options) {
  Result<edit::OpenedDocument> opened = edit::OpenDocument(options.input, options.choice);
  if (!opened.ok()) {
    return ReportError("export", opened.error().message);
  }
  for (const std::string& warning : opened->warnings) Warn(warning);
  if (options.skinning == skinning::SkinningMethod::kDualQuaternion) {
    std::cerr << "marionette export: note: glTF skins are linear blend skinning (LBS); "
              << options.output << " is written with LBS, not DQS\n";
  }
  const Status written = edit::ExportDocument(*opened->document, options.output);
  if (!written.ok()) {
    return ReportError("export", written.error().message, kExitFailure);
  }
  return kExitOk;
}

void AddExportOptions(CLI::App* verb, ExportOptions* options) {
  AddInput(verb, &options->input,
           "a seed rig (.json with bones), BVH motion (.bvh), glTF (.gltf, .glb: every\n"
           "animation, on the skin --skin picks), or a keyframe file");
  AddOutput(verb, &options->output, "OUT.glb|OUT.gltf",
            "the .glb or .gltf file (written atomically)");
  AddClipAndSkin(verb, &options->choice);
  AddSkinning(verb, &options->skinning,
              "glTF skins are linear blend skinning, so the file is LBS either way; with\n"
              "dqs a note on stderr says so");
}

void CheckExportOptions(const ExportOptions& options) {
  CheckExtension(options.output, {".glb", ".gltf"}, false);
}

}  // namespace

Verb AddExportVerb(CLI::App* root) {
  return MakeVerb<ExportOptions>(root, "export", kDescription, AddExportOptions, CheckExportOptions,
                                 RunExport);
}

}  // namespace marionette::cli
