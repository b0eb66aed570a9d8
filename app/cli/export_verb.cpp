#include "app/cli/export_verb.h"

#include <iostream>

#include "app/cli/cli_args.h"
#include "core/edit/open_document.h"

namespace marionette::cli {
namespace {

struct ExportOptions {
  std::string input, output;
  skinning::SkinningMethod skinning = skinning::SkinningMethod::kLinearBlend;
};

bool ParseExportArgs(const std::vector<std::string>& args, ExportOptions* options,
                     std::string* error) {
  ArgCursor cursor(args);
  while (!cursor.done()) {
    const std::string arg = cursor.Take();
    std::string value;
    if (arg == "-o") {
      if (!cursor.TakeValue(arg, &options->output, error)) return false;
    } else if (arg == "--skinning") {
      if (!cursor.TakeValue(arg, &value, error)) return false;
      if (!ParseSkinningOption(value, &options->skinning, error)) return false;
    } else if (arg.size() > 1 && arg[0] == '-') {
      *error = "unknown option " + arg;
      return false;
    } else if (options->input.empty()) {
      options->input = arg;
    } else {
      *error = "unexpected argument " + arg;
      return false;
    }
  }
  if (options->input.empty()) *error = "missing INPUT";
  if (error->empty() && options->output.empty()) *error = "missing -o OUT.glb or OUT.gltf";
  if (error->empty() && !options->output.ends_with(".glb") && !options->output.ends_with(".gltf")) {
    *error = "the output must end in .glb or .gltf (got \"" + options->output + "\")";
  }
  return error->empty();
}

}  // namespace

const char* ExportHelp() {
  return "usage: marionette export INPUT -o OUT.glb|OUT.gltf [--skinning lbs|dqs]\n"
         "Writes INPUT's rig (a node per bone), mesh, skin and keyframes as glTF 2.0: .glb is\n"
         "binary, .gltf is text with the buffer embedded. The animation is baked at every frame\n"
         "of the range (LINEAR rotation keys, slerp between frames), so another tool plays what\n"
         "Marionette plays.\n"
         "  INPUT   a seed rig (.json with bones), BVH motion (.bvh), glTF (.gltf, .glb: its\n"
         "          first skin and animation), or a keyframe file\n"
         "  --skinning lbs|dqs  glTF skins are linear blend skinning, so the file is LBS either\n"
         "          way; with dqs a note on stderr says so\n"
         "Exit codes: 0 success, 1 the file could not be written, 2 bad usage or bad input.\n";
}

int RunExport(const std::vector<std::string>& args) {
  if (WantsHelp(args)) {
    std::cout << ExportHelp();
    return kExitOk;
  }
  ExportOptions options;
  std::string error;
  if (!ParseExportArgs(args, &options, &error)) {
    return UsageError("export", error);
  }
  Result<edit::OpenedDocument> opened = edit::OpenDocument(options.input);
  if (!opened.ok()) {
    return ReportError("export", opened.error().message);
  }
  for (const std::string& warning : opened->warnings) std::cerr << "warning: " << warning << "\n";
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

}  // namespace marionette::cli
