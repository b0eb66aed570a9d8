#include "app/cli/ik_verb.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/cli/cli_args.h"
#include "app/cli/option_groups.h"
#include "core/base/error_location.h"
#include "core/edit/open_rig_file.h"
#include "core/frame/evaluate_frame.h"
#include "core/ik/fast_solver.h"
#include "core/ik/seed_solver.h"
#include "core/io/json_writer.h"
#include "core/io/pose_file_reader.h"

namespace marionette::cli {
namespace {

constexpr const char* kDescription =
    "Solves inverse kinematics.\n"
    "Moves the bones so each target bone's tip reaches its target (posed space, rig units), "
    "within the rig's joint limits, and writes the pose as JSON (format marionette-ik, "
    "version 1; its \"pose\" is what eval --pose reads).";

struct TargetArg {
  std::string bone;  // index or name, resolved after loading
  Vec3 position = Vec3::Zero();
};

struct ChainArg {
  std::string bone;  // index or name, resolved after loading
  int length = 0;
};

struct IkOptions {
  std::string input, output, from_pose, solver = "fast";
  io::RigFileChoice choice;
  std::vector<TargetArg> targets;
  std::vector<ChainArg> chains;
  std::vector<std::string> pins, position_pins, locks;
  int max_iterations = -1;  // -1: the solver's default
  double tolerance = -1;    // -1: 1e-6 × rig size
};

// "BONE=x,y,z"; NaN and inf are accepted here and judged by the solver's validation.
bool ParseTarget(const std::string& text, TargetArg* target) {
  const size_t eq = text.rfind('=');
  std::vector<double> xyz;
  if (eq != std::string::npos && eq > 0) {
    std::stringstream list(text.substr(eq + 1));
    std::string item;
    while (std::getline(list, item, ',')) {
      char* end = nullptr;
      const double v = std::strtod(item.c_str(), &end);
      if (item.empty() || *end != '\0') break;
      xyz.push_back(v);
    }
  }
  if (eq == std::string::npos || eq == 0 || xyz.size() != 3) return false;
  target->bone = text.substr(0, eq);
  target->position = Vec3(xyz[0], xyz[1], xyz[2]);
  return true;
}

// "BONE=N" with N a whole number ≥ 0.
bool ParseChain(const std::string& text, ChainArg* chain) {
  const size_t eq = text.rfind('=');
  const std::optional<int> n =
      eq == std::string::npos ? std::nullopt : ParseInt(text.substr(eq + 1));
  if (eq == std::string::npos || eq == 0 || !n || *n < 0) return false;
  chain->bone = text.substr(0, eq);
  chain->length = *n;
  return true;
}

// A bone given as an index or a name; -1 when neither matches.
int ResolveBone(const rig::Skeleton& skeleton, const std::string& text) {
  const std::optional<int> index = ParseInt(text);
  if (index) return *index >= 0 && *index < skeleton.size() ? *index : -1;
  return skeleton.FindBone(text);
}

// The chain length of `bone`: the last --chain for it, else the input's handle set-up on it,
// else 0 (up to the root).
int ChainOf(const rig::Skeleton& skeleton, const io::RigFile& input, const IkOptions& options,
            int bone) {
  int length = 0;
  if (const rig::IkHandleSetup* h = rig::FindHandle(input.ik_handles, bone)) length = h->chain;
  for (const ChainArg& chain : options.chains) {
    if (ResolveBone(skeleton, chain.bone) == bone) length = chain.length;
  }
  return length;
}

Result<ik::IkProblem> BuildProblem(const io::RigFile& input, const IkOptions& options) {
  const rig::Skeleton& skeleton = input.rig.skeleton;
  ik::IkProblem problem;
  auto resolve = [&](const std::string& text, const char* what) -> Result<int> {
    const int bone = ResolveBone(skeleton, text);
    if (bone < 0) return Error{std::string(what) + " " + text + ": no such bone"};
    return bone;
  };
  for (const ChainArg& chain : options.chains) {
    if (Result<int> bone = resolve(chain.bone, "--chain"); !bone.ok()) return bone.error();
  }
  for (const TargetArg& target : options.targets) {
    Result<int> bone = resolve(target.bone, "--target");
    if (!bone.ok()) return bone.error();
    problem.handles.push_back(
        {*bone, target.position, 1.0, ChainOf(skeleton, input, options, *bone)});
  }
  for (const bool position_only : {false, true}) {
    for (const std::string& pin : position_only ? options.position_pins : options.pins) {
      Result<int> bone = resolve(pin, position_only ? "--pin-position" : "--pin");
      if (!bone.ok()) return bone.error();
      problem.pins.push_back({*bone, !position_only, ChainOf(skeleton, input, options, *bone)});
    }
  }
  for (const std::string& lock : options.locks) {
    Result<int> bone = resolve(lock, "--lock");
    if (!bone.ok()) return bone.error();
    problem.locked_bones.push_back(*bone);
  }
  const Status valid = ik::ValidateIkProblem(skeleton, problem);
  if (!valid.ok()) return valid.error();
  return problem;
}

ik::IkResult Solve(const rig::Skeleton& skeleton, const ik::IkProblem& problem,
                   const std::vector<Vec3>& start, const IkOptions& options) {
  const double tolerance = options.tolerance >= 0 ? options.tolerance : 1e-6 * skeleton.RestSize();
  if (options.solver == "seed") {
    ik::SeedSolverOptions seed;
    seed.tolerance = tolerance;
    seed.max_iterations = options.max_iterations >= 0 ? options.max_iterations : 1000;
    return ik::SolveSeed(skeleton, problem, start, seed);
  }
  ik::FastSolverOptions fast;
  fast.tolerance = tolerance;
  if (options.max_iterations >= 0) fast.max_iterations = options.max_iterations;
  return ik::SolveFast(skeleton, problem, start, fast);
}

// [[x, y, z],\n  [x, y, z], ...]: one triple a line.
void WriteTriples(const std::vector<Vec3>& values, io::JsonWriter* json) {
  json->BeginArray();
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) json->NewLine(2);
    json->Vec3(values[i]);
  }
  json->EndArray();
}

std::string IkJson(const io::RigFile& input, const IkOptions& options, const ik::IkResult& r) {
  io::JsonWriter json;
  json.BeginObject().Key("format").String("marionette-ik").Key("version").Int(1);
  json.Key("input").String(BaseName(input.path)).Key("solver").String(options.solver);
  json.NewLine(1).Key("energy").Number(r.energy).Key("iterations").Int(r.iterations);
  json.Key("seconds")
      .Number(r.seconds)
      .Key("stop_reason")
      .String(ik::StopReasonName(r.stop_reason));
  json.NewLine(1).Key("pose");
  WriteTriples(r.xzx, &json);
  json.NewLine(1).Key("tips");
  WriteTriples(frame::EvaluatePose(input.rig, r.xzx).tips, &json);
  json.EndObject();
  return json.Finish();
}

int RunIk(const IkOptions& options) {
  Result<io::RigFile> input =
      edit::OpenRigFile(options.input, {.automatic_weights = false, .choice = options.choice});
  if (!input.ok()) return ReportError("ik", input.error().message);
  for (const std::string& warning : input->warnings) Warn(warning);
  const rig::Skeleton& skeleton = input->rig.skeleton;
  Result<ik::IkProblem> problem = BuildProblem(*input, options);
  if (!problem.ok()) {
    return ReportError("ik", BaseName(options.input) + ": " + problem.error().message);
  }
  std::vector<Vec3> start(static_cast<size_t>(skeleton.size()), Vec3::Zero());
  if (!options.from_pose.empty()) {
    Result<std::vector<Vec3>> pose = io::ReadPoseFile(options.from_pose, skeleton.size());
    if (!pose.ok()) return ReportError("ik", pose.error().message);
    start = std::move(pose).value();
  }
  const ik::IkResult result = Solve(skeleton, *problem, start, options);
  return WriteOutput("ik", options.output, IkJson(*input, options, result));
}

// --target, --pin, --pin-position, --chain and --lock: which bones the solve moves and holds.
void AddBoneOptions(CLI::App* verb, IkOptions* options) {
  AddParsedOption(
      verb, "--target", "BONE=x,y,z", "pull BONE's tip (index or name) to x,y,z (repeatable)",
      "expected BONE=x,y,z",
      [options](const std::string& value) {
        options->targets.emplace_back();
        return ParseTarget(value, &options->targets.back());
      },
      true)
      ->required();
  AddRepeatable(verb, "--pin", "BONE", &options->pins,
                "hold BONE's tip and orientation as in the start pose (planted; the seed\n"
                "solver holds the tip only) (repeatable)");
  AddRepeatable(verb, "--pin-position", "BONE", &options->position_pins,
                "hold BONE's tip only; the bone may turn about it (repeatable)");
  AddParsedOption(
      verb, "--chain", "BONE=N",
      "a target or pin on BONE moves it and at most N ancestors (0: up to the root;\n"
      "default: the file's IK handle set-up, else 0)",
      "expected BONE=N with N a whole number ≥ 0 (0: to the root)",
      [options](const std::string& value) {
        options->chains.emplace_back();
        return ParseChain(value, &options->chains.back());
      },
      true);
  AddRepeatable(verb, "--lock", "BONE", &options->locks, "keep BONE's angles (repeatable)");
}

// --solver, --from-pose, --max-iters and --tolerance: how it solves.
void AddSolverOptions(CLI::App* verb, IkOptions* options) {
  AddParsedOption(verb, "--solver", "seed|fast",
                  "the lecture's gradient descent, or the fast solver (default)",
                  "expected seed or fast", [options](const std::string& value) {
                    options->solver = value;
                    return value == "seed" || value == "fast";
                  });
  verb->add_option("--from-pose", options->from_pose,
                   "start pose (a pose file; default: the rest pose)")
      ->type_name("FILE");
  AddIntOption(verb, "--max-iters", "N", "iteration cap (default: seed 1000, fast 100 per descent)",
               &options->max_iterations, 0);
  AddNumberOption(verb, "--tolerance", "T",
                  "stop when every tip is within T (default 1e-6 x rig size)", &options->tolerance,
                  0.0);
}

void AddIkOptions(CLI::App* verb, IkOptions* options) {
  AddInput(verb, &options->input, "a seed rig, BVH, glTF or keyframe file");
  AddClipAndSkin(verb, &options->choice);
  AddBoneOptions(verb, options);
  AddSolverOptions(verb, options);
  AddOutput(verb, &options->output, "OUT|-", "the output file, or - for standard output");
}

}  // namespace

Verb AddIkVerb(CLI::App* root) {
  return MakeVerb<IkOptions>(root, "ik", kDescription, AddIkOptions, nullptr, RunIk);
}

}  // namespace marionette::cli
