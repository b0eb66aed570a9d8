#include "app/cli/export_verb.h"

#include <cmath>
#include <iostream>
#include <optional>

#include "app/cli/cli_args.h"
#include "app/cli/option_groups.h"
#include "core/edit/open_document.h"

namespace marionette::cli {
namespace {

constexpr const char* kDescription =
    "Writes the rig and its keys as glTF 2.0.\n"
    "A node per bone, the mesh with its materials and textures, its skin and the keyframes: .glb "
    "is binary, .gltf is text with the buffer embedded. Every clip becomes an animation: imported "
    "quaternion, translation and scale tracks key for key (the editor's translation and scale "
    "keys as CUBICSPLINE), Euler-angle tracks as LINEAR rotation keys placed so that the motion "
    "stays within --tolerance of Marionette's at any time, so another tool plays what Marionette "
    "plays. Prints the keys written and the worst error found on stderr.";

struct ExportOptions {
  std::string input, output;
  io::RigFileChoice choice;
  std::optional<double> tolerance;  // rest-space units; nothing: 1e-5 × the rig's size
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
  edit::ExportReport report;
  const Status written =
      edit::ExportDocument(*opened->document, options.output, options.tolerance, &report);
  if (!written.ok()) {
    return ReportError("export", written.error().message, kExitFailure);
  }
  std::cerr << "marionette export: " << edit::DescribeExport(report) << "\n";
  return kExitOk;
}

void AddExportOptions(CLI::App* verb, ExportOptions* options) {
  AddInput(verb, &options->input,
           "a seed rig (.json with bones), BVH motion (.bvh), glTF (.gltf, .glb: every\n"
           "animation, on the skin --skin picks), or a keyframe file");
  AddOutput(verb, &options->output, "OUT.glb|OUT.gltf",
            "the .glb or .gltf file (written atomically)");
  AddClipAndSkin(verb, &options->choice);
  AddParsedOption(verb, "--tolerance", "T",
                  "keys placed adaptively so the exported motion stays within T (rest-space\n"
                  "units) of Marionette's own at any time (default: 1e-5 x the rig's size; 0:\n"
                  "a key at every frame)",
                  "not a finite number ≥ 0", [options](const std::string& value) {
                    const std::optional<double> t = ParseDouble(value);
                    const bool ok = t && std::isfinite(*t) && *t >= 0;
                    if (ok) options->tolerance = *t;
                    return ok;
                  });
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
