#include "app/cli/eval_verb.h"

#include <iostream>

#include "app/cli/cli_args.h"
#include "app/cli/gltf_input.h"
#include "app/cli/option_groups.h"
#include "app/cli/range_times.h"
#include "core/base/error_location.h"
#include "core/edit/open_rig_file.h"
#include "core/frame/eval_document.h"
#include "core/frame/rig_frame_source.h"
#include "core/gltf/gltf_eval_document.h"
#include "core/io/eval_binary_writer.h"
#include "core/io/eval_json_writer.h"
#include "core/io/file_kind.h"
#include "core/io/gltf_reader.h"
#include "core/io/pose_file_reader.h"
#include "core/skinning/skin_mesh.h"

namespace marionette::cli {
namespace {

constexpr const char* kDescription =
    "Evaluates a rig at given times.\n"
    "Writes bone transforms T_i (3x4 row-major), bone tips and skinned vertex positions as "
    "JSON (format marionette-eval, version 1), or as binary arrays (--format npz|raw).";

struct EvalOptions {
  std::string input;
  std::string output;
  std::string pose_file;
  std::string anim_file;  // a keyframe file whose keys replace the input's animation
  std::string clip;       // the clip (glTF: the animation), by index or name ("" = the first)
  std::string skin;       // the skin, by index or name ("" = glTF: every skin; else the first)
  std::vector<double> times;
  int stride = 1;
  bool with_vertices = true;
  skinning::SkinningMethod skinning = skinning::SkinningMethod::kLinearBlend;
  std::string format;          // json, npz or raw; "" = by OUT's extension (.npz, .raw), else json
  std::string dtype;           // float32 or float64 (npz and raw); "" = float64
  bool float_kernels = false;  // --precision float
};

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// The format asked for, or the one OUT's extension names.
std::string FormatOf(const EvalOptions& options) {
  if (!options.format.empty()) return options.format;
  if (EndsWith(options.output, ".npz")) return "npz";
  if (EndsWith(options.output, ".raw")) return "raw";
  return "json";
}

// The document in the format asked for.
Result<std::string> Encode(const io::EvalDocument& document, const EvalOptions& options) {
  const std::string format = FormatOf(options);
  const io::EvalDtype dtype =
      options.dtype == "float32" ? io::EvalDtype::kFloat32 : io::EvalDtype::kFloat64;
  if (format == "npz") return io::WriteEvalNpz(document, dtype);
  if (format == "raw") return io::WriteEvalRaw(document, dtype);
  return io::WriteEvalJson(document);
}

int WriteDocument(const io::EvalDocument& document, const EvalOptions& options) {
  Result<std::string> bytes = Encode(document, options);
  if (!bytes.ok()) return ReportError("eval", options.output + ": " + bytes.error().message);
  return WriteOutput("eval", options.output, *bytes);
}

// The combinations the options cannot express one by one (throws CLI::ValidationError).
void CheckEvalOptions(const EvalOptions& options) {
  Check(options.input.empty() && options.anim_file.empty(), "missing INPUT");
  Check(!options.pose_file.empty() && !options.times.empty(),
        "use either --pose or --time/--range, not both");
  Check(!options.pose_file.empty() && !options.anim_file.empty(),
        "use either --pose or --anim, not both");
  const bool gltf = io::IsGltfPath(options.input);
  Check(gltf && (!options.pose_file.empty() || !options.anim_file.empty()),
        "--pose and --anim take Marionette rigs; a glTF input plays its own clips (--clip)");
  Check(gltf && options.skinning != skinning::SkinningMethod::kLinearBlend,
        "--skinning dqs takes Marionette rigs; a glTF input is evaluated as glTF says (LBS)");
  Check(gltf && options.float_kernels,
        "--precision float takes Marionette rigs; a glTF input is evaluated in double");
  Check(!options.dtype.empty() && FormatOf(options) == "json",
        "--dtype is for the binary formats (--format npz or raw)");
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
  io::EvalDocument document = frame::EvalDocumentOf(
      source,
      {.input = BaseName(input.path),
       .times = options.times,
       .stride = options.stride,
       .with_vertices = options.with_vertices,
       .frame = {.method = options.skinning, .float_kernels = options.float_kernels}},
      fallbacks);
  if (options.times.empty()) document.samples.back().rest = options.pose_file.empty();
  return document;
}

// INPUT with its own animation; with --anim, the keyframe file's keys instead (and without INPUT,
// the rig that file names).
Result<io::RigFile> LoadEvalInput(const EvalOptions& options) {
  const edit::OpenRigFileOptions open{.automatic_weights = options.with_vertices,
                                      .choice = {options.clip, options.skin}};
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
  Result<int> skin = -1;
  if (!options.skin.empty()) {
    std::vector<std::string> names;
    for (const io::GltfSkin& s : scene->skins) names.push_back(s.name);
    skin = io::ChooseByIndexOrName("skin", options.skin, names, BaseName(options.input));
    if (!skin.ok()) return skin.error();
  }
  return gltf::GltfEvalDocument(*scene, BaseName(options.input), *clip, options.times,
                                options.stride, options.with_vertices, *skin);
}

int RunEval(const EvalOptions& options) {
  if (io::IsGltfPath(options.input)) {
    Result<io::EvalDocument> document = EvaluateGltf(options);
    if (!document.ok()) return ReportError("eval", document.error().message);
    return WriteDocument(*document, options);
  }
  Result<io::RigFile> input = LoadEvalInput(options);
  if (!input.ok()) return ReportError("eval", input.error().message);
  for (const std::string& warning : input->warnings) Warn(warning);
  int fallbacks = 0;
  Result<io::EvalDocument> document = EvaluateAll(*input, options, &fallbacks);
  if (!document.ok()) return ReportError("eval", document.error().message);
  if (fallbacks > 0) Warn(skinning::DqsFallbackWarning(input->rig.name, fallbacks));
  return WriteDocument(*document, options);
}

void AddEvalOptions(CLI::App* verb, EvalOptions* options) {
  AddInput(verb, &options->input,
           "a seed rig (.json with bones), glTF (.gltf, .glb), BVH motion (.bvh), or a\n"
           "keyframe file (.keys.json, or .json with \"format\": \"marionette-keys\"): the\n"
           "rig it names with its keys",
           true);
  AddTimes(verb, &options->times,
           "sample the animation at T seconds (repeatable); none = the rest pose");
  verb->add_option_function<std::string>(
          "--range",
          [options](const std::string& value) {
            Result<std::vector<double>> times = RangeTimes(value);
            Check(!times.ok(),
                  "--range " + value + ": " + (times.ok() ? "" : times.error().message));
            options->times.insert(options->times.end(), times->begin(), times->end());
          },
          "sample at START, START + STEP, ... up to END seconds (repeatable; in order\n"
          "with --time); split over the threads by sample")
      ->type_name("START:END:STEP")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->expected(1)
      ->trigger_on_parse();
  AddAnim(verb, &options->anim_file,
          "a keyframe file whose keys are the animation instead of INPUT's own (matched\n"
          "by bone name); without INPUT, the rig is the one FILE names");
  verb->add_option("--pose", options->pose_file,
                   "a JSON array of [θ1, θ2, θ3] per bone, degrees (instead of --time and\n"
                   "--anim)")
      ->type_name("FILE");
  AddClip(verb, &options->clip);
  AddSkin(verb, &options->skin);
  AddSkinning(verb, &options->skinning,
              "linear blend (default, the lecture's formula) or dual-quaternion skinning of\n"
              "the vertices (Marionette rigs)");
  AddIntOption(verb, "--stride", "K", "write every K-th vertex (default 1)", &options->stride, 1);
  verb->add_flag_callback(
      "--no-vertices", [options] { options->with_vertices = false; }, "write no vertex positions");
  AddParsedOption(verb, "--format", "json|npz|raw",
                  "json (default), or binary arrays for NumPy and game tools: npz\n"
                  "(numpy.load) or raw (a JSON header line, then the arrays); OUT ending in\n"
                  ".npz or .raw picks it too (docs/CLI.md)",
                  "not json, npz or raw", [options](const std::string& value) {
                    options->format = value;
                    return value == "json" || value == "npz" || value == "raw";
                  });
  AddParsedOption(verb, "--precision", "double|float",
                  "double (default: the reference) or float: sampling, FK and skinning by\n"
                  "the fast float kernels, within 1e-6 of the extent of the double result\n"
                  "(docs/CLI.md)",
                  "not double or float", [options](const std::string& value) {
                    options->float_kernels = value == "float";
                    return value == "double" || value == "float";
                  });
  AddParsedOption(verb, "--dtype", "float32|float64", "the binary arrays' type (default float64)",
                  "not float32 or float64", [options](const std::string& value) {
                    options->dtype = value;
                    return value == "float32" || value == "float64";
                  });
  AddOutput(verb, &options->output, "OUT|-", "the output file, or - for standard output");
}

}  // namespace

Verb AddEvalVerb(CLI::App* root) {
  return MakeVerb<EvalOptions>(root, "eval", kDescription, AddEvalOptions, CheckEvalOptions,
                               RunEval);
}

}  // namespace marionette::cli
