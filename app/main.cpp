// marionette: the editor (no verb) or one command-line verb (DESIGN §5).
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli_args.h"
#include "app/cli/eval_verb.h"
#include "app/cli/export_verb.h"
#include "app/cli/ik_verb.h"
#include "app/cli/info_verb.h"
#include "app/cli/render_verb.h"
#include "app/cli/weights_verb.h"
#include "app/ui/editor_window.h"

namespace {

const char* kUsage =
    "usage: marionette [FILE]              open the editor (no FILE: the default character)\n"
    "       marionette --benchmark-frames N [FILE]   time N frames of playback and of an IK drag\n"
    "       marionette eval INPUT [opts] -o OUT   evaluate bone transforms, tips, vertices\n"
    "       marionette ik INPUT --target BONE=x,y,z ... -o OUT   solve inverse kinematics\n"
    "       marionette render INPUT --time T -o OUT.png [--size WxH]   draw one frame offscreen\n"
    "       marionette export INPUT -o OUT.glb    write the rig and its keys as glTF 2.0\n"
    "       marionette info INPUT                 describe what a file holds\n"
    "       marionette weights INPUT -o OUT.dmat  write automatic (bone heat) skin weights\n"
    "Run `marionette VERB --help` for a verb's options.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace marionette;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return app::RunEditorWindow("");
  const std::string verb = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (verb == "eval") return cli::RunEval(rest);
  if (verb == "info") return cli::RunInfo(rest);
  if (verb == "ik") return cli::RunIk(rest);
  if (verb == "render") return cli::RunRender(rest);
  if (verb == "export") return cli::RunExport(rest);
  if (verb == "weights") return cli::RunWeights(rest);
  if (verb == "--help" || verb == "-h" || verb == "help") {
    std::cout << kUsage;
    return cli::kExitOk;
  }
  if (verb == "--benchmark-frames") {
    const std::optional<int> frames = args.size() >= 2 ? cli::ParseInt(args[1]) : std::nullopt;
    if (!frames || *frames < 1 || args.size() > 3) {
      std::cerr << "marionette: usage: marionette --benchmark-frames N [FILE]\n";
      return cli::kExitBadInput;
    }
    return app::RunEditorWindow(args.size() == 3 ? args[2] : "", {.benchmark_frames = *frames});
  }
  if (!verb.empty() && verb[0] == '-') {
    std::cerr << "marionette: unknown option " << verb << "\n" << kUsage;
    return cli::kExitBadInput;
  }
  if (args.size() > 1) {
    std::cerr << "marionette: unknown verb \"" << verb << "\"\n" << kUsage;
    return cli::kExitBadInput;
  }
  return app::RunEditorWindow(verb);
}
