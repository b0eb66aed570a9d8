#include "app/cli/option_groups.h"

#include <utility>

#include "app/cli/cli_args.h"
#include "core/base/format_number.h"

namespace marionette::cli {

void Check(bool failed, const std::string& message) {
  if (failed) throw CLI::ValidationError(message);
}

CLI::Option* AddParsedOption(CLI::App* verb, const std::string& name, const std::string& type,
                             const std::string& description, const std::string& expected,
                             std::function<bool(const std::string&)> parse, bool repeatable) {
  const std::string shown = name.substr(0, name.find(','));
  CLI::Option* option = verb->add_option_function<std::string>(
      name,
      [shown, expected, parse = std::move(parse)](const std::string& value) {
        Check(!parse(value), shown + " " + value + ": " + expected);
      },
      description);
  option->type_name(type);
  if (repeatable) {
    option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->expected(1)->trigger_on_parse();
  }
  return option;
}

CLI::Option* AddRepeatable(CLI::App* verb, const std::string& name, const std::string& type,
                           std::vector<std::string>* values, const std::string& description) {
  return AddParsedOption(
      verb, name, type, description, "",
      [values](const std::string& value) {
        values->push_back(value);
        return true;
      },
      true);
}

CLI::Option* AddIntOption(CLI::App* verb, const std::string& name, const std::string& type,
                          const std::string& description, int* value, int min) {
  return AddParsedOption(verb, name, type, description,
                         "not a whole number ≥ " + std::to_string(min),
                         [value, min](const std::string& text) {
                           const std::optional<int> n = ParseInt(text);
                           if (n && *n >= min) *value = *n;
                           return n && *n >= min;
                         });
}

CLI::Option* AddNumberOption(CLI::App* verb, const std::string& name, const std::string& type,
                             const std::string& description, double* value, double min) {
  return AddParsedOption(verb, name, type, description, "not a number ≥ " + FormatNumber(min),
                         [value, min](const std::string& text) {
                           const std::optional<double> x = ParseDouble(text);
                           if (x && *x >= min) *value = *x;
                           return x && *x >= min;
                         });
}

void AddInput(CLI::App* verb, std::string* input, const std::string& description, bool optional) {
  verb->add_option("INPUT", *input, description)->type_name("")->required(!optional);
}

void AddOutput(CLI::App* verb, std::string* output, const std::string& type,
               const std::string& description) {
  verb->add_option("-o,--output", *output, description)->type_name(type)->required();
}

void AddTimes(CLI::App* verb, std::vector<double>* times, const std::string& description) {
  AddParsedOption(
      verb, "--time", "T", description, "not a finite number of seconds",
      [times](const std::string& value) {
        const std::optional<double> t = ParseDouble(value);
        if (t) times->push_back(*t);
        return t.has_value();
      },
      true);
}

void AddTime(CLI::App* verb, double* time, const std::string& description) {
  AddParsedOption(verb, "--time", "T", description, "not a finite number of seconds",
                  [time](const std::string& value) {
                    const std::optional<double> t = ParseDouble(value);
                    if (t) *time = *t;
                    return t.has_value();
                  });
}

void AddAnim(CLI::App* verb, std::string* anim_file, const std::string& description) {
  verb->add_option("--anim", *anim_file, description)->type_name("FILE");
}

void AddClip(CLI::App* verb, std::string* clip) {
  verb->add_option("--clip", *clip,
                   "the clip (a glTF animation), by index or name (default: the first; a\n"
                   "keyframe file: its own)")
      ->type_name("N|NAME");
}

void AddSkin(CLI::App* verb, std::string* skin) {
  verb->add_option("--skin", *skin,
                   "the skin that is the rig (glTF), by index or name (default: the first; a\n"
                   "keyframe file: its own)")
      ->type_name("N|NAME");
}

void AddClipAndSkin(CLI::App* verb, io::RigFileChoice* choice) {
  AddClip(verb, &choice->clip);
  AddSkin(verb, &choice->skin);
}

void AddSkinning(CLI::App* verb, skinning::SkinningMethod* method, const std::string& description) {
  AddParsedOption(verb, "--skinning", "lbs|dqs", description, "not lbs or dqs",
                  [method](const std::string& value) {
                    const std::optional<skinning::SkinningMethod> parsed =
                        skinning::ParseSkinningMethod(value);
                    if (parsed) *method = *parsed;
                    return parsed.has_value();
                  });
}

void CheckExtension(const std::string& output, const std::vector<std::string>& extensions,
                    bool allows_stdout) {
  if (output.empty() || (allows_stdout && output == "-")) return;
  std::string list;
  for (const std::string& extension : extensions) {
    if (output.ends_with(extension)) return;
    list += (list.empty() ? "" : " or ") + extension;
  }
  Check(true, "the output must end in " + list + " (got \"" + output + "\")");
}

std::string MissingMessage(const CLI::Option& option) {
  if (option.get_positional()) return "missing " + option.get_name();
  const std::string name = option.get_snames().empty() ? "--" + option.get_lnames().front()
                                                       : "-" + option.get_snames().front();
  std::string type = option.get_type_name();
  const bool allows_stdout = type.ends_with("|-");
  if (allows_stdout) type.resize(type.size() - 2);
  return "missing " + name + " " + type + (allows_stdout ? " (use -o - for stdout)" : "");
}

const CLI::Option* FirstMissing(const CLI::App& verb) {
  for (const CLI::Option* option : verb.get_options()) {
    if (option->get_required() && option->count() == 0) return option;
  }
  return nullptr;
}

}  // namespace marionette::cli
