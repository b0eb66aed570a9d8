#include "app/cli/weights_verb.h"

#include <chrono>
#include <iostream>

#include "app/cli/cli_args.h"
#include "core/edit/open_rig_file.h"
#include "core/io/dmat_writer.h"
#include "core/skinning/bone_heat_weights.h"

namespace marionette::cli {
namespace {

struct WeightsOptions {
  std::string input, output;
};

bool ParseWeightsArgs(const std::vector<std::string>& args, WeightsOptions* options,
                      std::string* error) {
  ArgCursor cursor(args);
  while (!cursor.done()) {
    const std::string arg = cursor.Take();
    if (arg == "-o") {
      if (!cursor.TakeValue(arg, &options->output, error)) return false;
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
  if (error->empty() && options->output.empty()) *error = "missing -o OUT.dmat (or -o -)";
  if (error->empty() && options->output != "-" && !options->output.ends_with(".dmat")) {
    *error = "the output must end in .dmat (got \"" + options->output + "\")";
  }
  return error->empty();
}

}  // namespace

const char* WeightsHelp() {
  return "usage: marionette weights INPUT -o OUT.dmat|-\n"
         "Computes the automatic skin weights the editor gives a mesh without weights (bone heat\n"
         "diffusion, at most 8 influences per vertex, each row summing to 1) and writes them as\n"
         "an ASCII DMAT file: one row per mesh vertex, one column per weight column of the rig\n"
         "(a seed rig's weight_id; a glTF joint's index), the layout a seed rig's weights.file\n"
         "reads. The rig's own weights, if it has any, are not used.\n"
         "  INPUT   a seed rig (.json with bones), glTF (.gltf, .glb), or a keyframe file\n"
         "  -o OUT  the DMAT file (written atomically), or - for standard output\n"
         "Exit codes: 0 success, 1 the weights could not be computed or written, 2 bad usage or\n"
         "bad input (no mesh, no bone with a weight column).\n";
}

int RunWeights(const std::vector<std::string>& args) {
  if (WantsHelp(args)) {
    std::cout << WeightsHelp();
    return kExitOk;
  }
  WeightsOptions options;
  std::string error;
  if (!ParseWeightsArgs(args, &options, &error)) return UsageError("weights", error);
  Result<io::RigFile> input = edit::OpenRigFile(options.input);
  if (!input.ok()) return ReportError("weights", input.error().message);
  const rig::Rig& rig = input->rig;
  if (!rig.has_mesh()) return ReportError("weights", options.input + ": the rig has no mesh");
  const auto start = std::chrono::steady_clock::now();
  Result<rig::SkinWeights> weights = skinning::BoneHeatWeights(rig.mesh, rig.skeleton);
  if (!weights.ok()) {
    return ReportError("weights", options.input + ": " + weights.error().message, kExitFailure);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "marionette weights: " << rig.mesh.vertex_count() << " vertices, up to "
            << weights->max_influences() << " influences each, in " << seconds << " s\n";
  return WriteOutput("weights", options.output, io::DmatText(weights->ToDense(rig.skeleton)));
}

}  // namespace marionette::cli
