#include "app/cli/weights_verb.h"

#include <chrono>
#include <iostream>

#include "app/cli/cli_args.h"
#include "app/cli/option_groups.h"
#include "core/edit/open_rig_file.h"
#include "core/io/dmat_writer.h"
#include "core/skinning/bone_heat_weights.h"

namespace marionette::cli {
namespace {

constexpr const char* kDescription =
    "Writes automatic (bone heat) skin weights as a DMAT file.\n"
    "Computes the weights the editor gives a mesh without weights (bone heat diffusion, at "
    "most 8 influences per vertex, each row summing to 1) and writes them as an ASCII DMAT "
    "file: one row per mesh vertex, one column per weight column of the rig (a seed rig's "
    "weight_id; a glTF joint's index), the layout a seed rig's weights.file reads. The rig's "
    "own weights, if it has any, are not used.";

struct WeightsOptions {
  std::string input, output;
  io::RigFileChoice choice;
};

int RunWeights(const WeightsOptions& options) {
  Result<io::RigFile> input =
      edit::OpenRigFile(options.input, {.automatic_weights = false, .choice = options.choice});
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

void AddWeightsOptions(CLI::App* verb, WeightsOptions* options) {
  AddInput(verb, &options->input,
           "a seed rig (.json with bones), glTF (.gltf, .glb), or a keyframe file");
  AddOutput(verb, &options->output, "OUT.dmat|-",
            "the DMAT file (written atomically), or - for standard output");
  AddSkin(verb, &options->choice.skin);
}

void CheckWeightsOptions(const WeightsOptions& options) {
  CheckExtension(options.output, {".dmat"}, true);
}

}  // namespace

Verb AddWeightsVerb(CLI::App* root) {
  return MakeVerb<WeightsOptions>(root, "weights", kDescription, AddWeightsOptions,
                                  CheckWeightsOptions, RunWeights);
}

}  // namespace marionette::cli
