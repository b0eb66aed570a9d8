#include "app/cli/eval_verb.h"

#include <iostream>

#include "app/cli/cli_args.h"
#include "app/cli/gltf_input.h"
#include "core/base/error_location.h"
#include "core/edit/open_rig_file.h"
#include "core/frame/eval_document.h"
#include "core/frame/rig_frame_source.h"
#include "core/gltf/gltf_eval_document.h"
#include "core/io/eval_json_writer.h"
#include "core/io/file_kind.h"
#include "core/io/gltf_reader.h"
#include "core/io/pose_file_reader.h"
#include "core/skinning/skin_mesh.h"

namespace marionette::cli {
namespace {

struct EvalOptions {
  std::string input;
  std::string output;
  std::string pose_file;
  std::string anim_file;  // a keyframe file whose keys replace the input's animation
  std::string clip;       // glTF: the animation, by index or name ("" = the first)
  std::vector<double> times;
  int stride = 1;
  bool with_vertices = true;
  skinning::SkinningMethod skinning = skinning::SkinningMethod::kLinearBlend;
};

bool ParseOption(const std::string& arg, ArgCursor* cursor, EvalOptions* options,
                 std::string* error) {
  std::string value;
  if (arg == "--no-vertices") {
    options->with_vertices = false;
    return true;
  }
  if (arg != "--time" && arg != "--pose" && arg != "--anim" && arg != "--stride" && arg != "-o" &&
      arg != "--clip" && arg != "--skinning") {
    *error = "unknown option " + arg;
    return false;
  }
  if (!cursor->TakeValue(arg, &value, error)) return false;
  if (arg == "-o") {
    options->output = value;
  } else if (arg == "--pose") {
    options->pose_file = value;
  } else if (arg == "--anim") {
    options->anim_file = value;
  } else if (arg == "--clip") {
    options->clip = value;
  } else if (arg == "--skinning") {
    return ParseSkinningOption(value, &options->skinning, error);
  } else if (arg == "--time") {
    const std::optional<double> t = ParseDouble(value);
    if (!t) *error = "--time " + value + ": not a finite number of seconds";
    if (t) options->times.push_back(*t);
    return t.has_value();
  } else {
    const std::optional<int> k = ParseInt(value);
    if (!k || *k < 1) *error = "--stride " + value + ": not a whole number ≥ 1";
    if (k && *k >= 1) options->stride = *k;
    return k && *k >= 1;
  }
  return true;
}

bool ParseEvalArgs(const std::vector<std::string>& args, EvalOptions* options, std::string* error) {
  ArgCursor cursor(args);
  while (!cursor.done()) {
    const std::string arg = cursor.Take();
    if (!arg.empty() && arg[0] == '-' && arg != "-") {
      if (!ParseOption(arg, &cursor, options, error)) return false;
    } else if (options->input.empty()) {
      options->input = arg;
    } else {
      *error = "unexpected argument " + arg;
      return false;
    }
  }
  if (options->input.empty() && options->anim_file.empty()) *error = "missing INPUT";
  if (options->output.empty() && error->empty()) *error = "missing -o OUT (use -o - for stdout)";
  if (!options->pose_file.empty() && !options->times.empty() && error->empty()) {
    *error = "use either --pose or --time, not both";
  }
  if (!options->pose_file.empty() && !options->anim_file.empty() && error->empty()) {
    *error = "use either --pose or --anim, not both";
  }
  const bool gltf = io::IsGltfPath(options->input);
  if (gltf && (!options->pose_file.empty() || !options->anim_file.empty()) && error->empty()) {
    *error = "--pose and --anim take Marionette rigs; a glTF input plays its own clips (--clip)";
  }
  if (!gltf && !options->clip.empty() && error->empty()) *error = "--clip is for glTF inputs";
  if (gltf && options->skinning != skinning::SkinningMethod::kLinearBlend && error->empty()) {
    *error = "--skinning dqs takes Marionette rigs; a glTF input is evaluated as glTF says (LBS)";
  }
  return error->empty();
}

// The samples the options ask for: the --pose, the rest pose, or the animation at each --time.
// *fallbacks: the most vertices DQS skinned by LBS in one sample.
Result<io::EvalDocument> EvaluateAll(const io::RigFile& input, const EvalOptions& options,
                                     int* fallbacks) {
  std::vector<Vec3> pose;
  if (options.times.empty() && !options.pose_file.empty()) {
    Result<std::vector<Vec3>> read = io::ReadPoseFile(options.pose_file, input.rig.skeleton.size());
    if (!read.ok()) return read.error();
    pose = std::move(read).value();
  }
  const frame::RigFrameSource source(input.rig, input.clip, std::move(pose));
  io::EvalDocument document = frame::EvalDocumentOf(source,
                                                    {.input = BaseName(input.path),
                                                     .times = options.times,
                                                     .stride = options.stride,
                                                     .with_vertices = options.with_vertices,
                                                     .frame = {.method = options.skinning}},
                                                    fallbacks);
  if (options.times.empty()) document.samples.back().rest = options.pose_file.empty();
  return document;
}

// INPUT with its own animation; with --anim, the keyframe file's keys instead (and without INPUT,
// the rig that file names).
Result<io::RigFile> LoadEvalInput(const EvalOptions& options) {
  const edit::OpenRigFileOptions open{.automatic_weights = options.with_vertices};
  if (options.input.empty()) return edit::OpenKeyframeFile(options.anim_file, open);
  Result<io::RigFile> input = edit::OpenRigFile(options.input, open);
  if (!input.ok() || options.anim_file.empty()) return input;
  const Status keys = edit::ApplyKeyframeFile(options.anim_file, &*input);
  if (!keys.ok()) return keys.error();
  return input;
}

// A glTF INPUT, by the specification's evaluation (core/gltf/gltf_eval_document.h).
Result<io::EvalDocument> EvaluateGltf(const EvalOptions& options) {
  Result<io::GltfScene> scene = io::ReadGltf(options.input);
  if (!scene.ok()) return scene.error();
  Result<int> clip = ResolveClip(*scene, options.clip, BaseName(options.input));
  if (!clip.ok()) return clip.error();
  return gltf::GltfEvalDocument(*scene, BaseName(options.input), *clip, options.times,
                                options.stride, options.with_vertices);
}

}  // namespace

const char* EvalHelp() {
  return "usage: marionette eval INPUT [--time T]... [--anim FILE] [--pose FILE] [--stride K]\n"
         "                       [--skinning lbs|dqs] [--no-vertices] -o OUT|-\n"
         "       marionette eval --anim FILE [--time T]... [--stride K] [--no-vertices] -o OUT|-\n"
         "Evaluates a rig: bone transforms T_i (3x4 row-major), bone tips, and skinned vertex\n"
         "positions, as JSON (format marionette-eval, version 1).\n"
         "  INPUT          a seed rig (.json with bones), glTF (.gltf, .glb), BVH motion\n"
         "                 (.bvh), or a keyframe file (.keys.json, or .json with \"format\":\n"
         "                 \"marionette-keys\"): the rig it names with its keys\n"
         "  --time T       sample the animation at T seconds (repeatable); none = rest pose\n"
         "  --anim FILE    a keyframe file whose keys are the animation instead of INPUT's own\n"
         "                 (matched by bone name); without INPUT, the rig is the one FILE names\n"
         "  --pose FILE    a JSON array of [θ1, θ2, θ3] per bone, degrees (instead of --time and\n"
         "                 --anim)\n"
         "  --clip N|NAME  glTF: the animation to sample, by index or name (default: the first)\n"
         "  --skinning lbs|dqs  linear blend (default, the lecture's formula) or dual-quaternion\n"
         "                 skinning of the vertices (Marionette rigs)\n"
         "  --stride K     write every K-th vertex (default 1)\n"
         "  --no-vertices  write no vertex positions\n"
         "  -o OUT         output file, or - for standard output\n"
         "Exit codes: 0 success, 1 failure while running, 2 bad usage or bad input.\n";
}

int RunEval(const std::vector<std::string>& args) {
  if (WantsHelp(args)) {
    std::cout << EvalHelp();
    return kExitOk;
  }
  EvalOptions options;
  std::string error;
  if (!ParseEvalArgs(args, &options, &error)) {
    return UsageError("eval", error);
  }
  if (io::IsGltfPath(options.input)) {
    Result<io::EvalDocument> document = EvaluateGltf(options);
    if (!document.ok()) {
      return ReportError("eval", document.error().message);
    }
    return WriteOutput("eval", options.output, io::WriteEvalJson(*document));
  }
  Result<io::RigFile> input = LoadEvalInput(options);
  if (!input.ok()) {
    return ReportError("eval", input.error().message);
  }
  for (const std::string& warning : input->warnings) std::cerr << "warning: " << warning << "\n";
  int fallbacks = 0;
  Result<io::EvalDocument> document = EvaluateAll(*input, options, &fallbacks);
  if (!document.ok()) {
    return ReportError("eval", document.error().message);
  }
  if (fallbacks > 0) {
    std::cerr << "warning: " << skinning::DqsFallbackWarning(input->rig.name, fallbacks) << "\n";
  }
  return WriteOutput("eval", options.output, io::WriteEvalJson(*document));
}

}  // namespace marionette::cli
