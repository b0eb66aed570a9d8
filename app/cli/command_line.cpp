#include "app/cli/command_line.h"

#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "app/cli/cli_args.h"
#include "app/cli/eval_verb.h"
#include "app/cli/export_verb.h"
#include "app/cli/help_formatter.h"
#include "app/cli/ik_verb.h"
#include "app/cli/info_verb.h"
#include "app/cli/option_groups.h"
#include "app/cli/render_verb.h"
#include "app/cli/verb.h"
#include "app/cli/weights_verb.h"

namespace marionette::cli {
namespace {

constexpr const char* kDescription =
    "Marionette: pose and keyframe skinned characters.\n"
    "Without a verb it opens the editor on FILE (a seed rig, BVH, glTF or keyframe file; none: "
    "the default character).";

// The editor's own options on the root command.
void AddEditorOptions(CLI::App* root, EditorLaunch* launch) {
  root->add_option("FILE", launch->file, "the file to open in the editor")->type_name("");
  AddIntOption(root, "--benchmark-frames", "N",
               "time N frames of playback and of an IK drag, then quit", &launch->benchmark_frames,
               1);
}

// The verb being read when an error came: the parsed subcommand, if any.
std::string VerbOf(CLI::App& root) {
  const std::vector<CLI::App*> parsed = root.get_subcommands();
  return parsed.empty() ? "" : parsed.front()->get_name();
}

// The first argument nothing took: "unknown option --colour" or "unexpected argument b.json".
std::string ExtrasMessage(CLI::App& root, const CLI::ExtrasError& error) {
  const std::vector<CLI::App*> parsed = root.get_subcommands();
  const std::vector<std::string> extras =
      parsed.empty() ? root.remaining() : parsed.front()->remaining();
  if (extras.empty()) return error.what();
  const std::string& first = extras.front();
  return (first.size() > 1 && first[0] == '-' ? "unknown option " : "unexpected argument ") + first;
}

// The message when a required option is missing: the verb's own check first, else the option.
std::string MissingError(const std::vector<Verb>& verbs) {
  for (const Verb& verb : verbs) {
    if (!verb.command->parsed()) continue;
    try {
      verb.check();
    } catch (const CLI::ValidationError& error) {
      return error.what();
    }
    if (const CLI::Option* missing = FirstMissing(*verb.command)) return MissingMessage(*missing);
  }
  return "a required option is missing";
}

}  // namespace

int RunCommandLine(int argc, const char* const* argv,
                   const std::function<int(const EditorLaunch&)>& open_editor) {
  CLI::App root(kDescription, "marionette");
  root.formatter(std::make_shared<HelpFormatter>());
  root.set_help_flag("-h,--help", "print this help and exit");
  root.footer("Run `marionette VERB --help` for a verb's options.\n" + ExitCodesText());
  root.require_subcommand(0, 1);
  EditorLaunch launch;
  AddEditorOptions(&root, &launch);
  const std::vector<Verb> verbs = {AddEvalVerb(&root),   AddIkVerb(&root),   AddRenderVerb(&root),
                                   AddExportVerb(&root), AddInfoVerb(&root), AddWeightsVerb(&root)};
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << root.help();
    return kExitOk;
  } catch (const CLI::RequiredError&) {
    return UsageError(VerbOf(root), MissingError(verbs));
  } catch (const CLI::ExtrasError& error) {
    return UsageError(VerbOf(root), ExtrasMessage(root, error));
  } catch (const CLI::ArgumentMismatch& error) {
    const std::string what = error.what();
    return UsageError(VerbOf(root), what.substr(0, what.find(':')) + " needs a value");
  } catch (const CLI::ParseError& error) {
    return UsageError(VerbOf(root), error.what());
  }
  for (const Verb& verb : verbs) {
    if (!verb.command->parsed()) continue;
    try {
      verb.check();
    } catch (const CLI::ValidationError& error) {
      return UsageError(verb.command->get_name(), error.what());
    }
    return verb.run();
  }
  return open_editor(launch);
}

}  // namespace marionette::cli
