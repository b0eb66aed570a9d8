// The options the verbs share, declared once on a CLI11 subcommand with the same names, help and
// messages in every verb. A bad value throws CLI::ValidationError with one line that names the
// option and the value ("--time abc: not a finite number of seconds"); RunCommandLine reports it
// and exits 2.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/io/rig_file.h"
#include "core/skinning/skinning_method.h"

namespace marionette::cli {

// INPUT, the file a verb reads (positional), required unless `optional`.
void AddInput(CLI::App* verb, std::string* input, const std::string& description,
              bool optional = false);
// -o OUT (also --output): the file a verb writes ("-" for standard output where the verb allows
// it; RequireOutput says so).
// `type` is what the help shows: "OUT|-" when "-" (standard output) is allowed. It is required:
// without it the error is MissingMessage's.
void AddOutput(CLI::App* verb, std::string* output, const std::string& type,
               const std::string& description);
// --time T, repeatable (eval): seconds, each a finite number.
void AddTimes(CLI::App* verb, std::vector<double>* times, const std::string& description);
// --time T, once (render).
void AddTime(CLI::App* verb, double* time, const std::string& description);
// --anim FILE: a keyframe file whose keys replace INPUT's animation.
void AddAnim(CLI::App* verb, std::string* anim_file, const std::string& description);
// --clip N|NAME and --skin N|NAME: the clip and skin a file opens with (io::RigFileChoice).
void AddClip(CLI::App* verb, std::string* clip);
void AddSkin(CLI::App* verb, std::string* skin);
// Both, into *choice.
void AddClipAndSkin(CLI::App* verb, io::RigFileChoice* choice);
// --skinning lbs|dqs.
void AddSkinning(CLI::App* verb, skinning::SkinningMethod* method, const std::string& description);

// A valued option whose text `parse` turns into the value: parse returns false for a bad value,
// which is then reported as "NAME VALUE: <expected>". `repeatable`: it may be given many times
// (parse sees each).
CLI::Option* AddParsedOption(CLI::App* verb, const std::string& name, const std::string& type,
                             const std::string& description, const std::string& expected,
                             std::function<bool(const std::string&)> parse,
                             bool repeatable = false);
// A whole number ≥ `min` ("--stride 0: not a whole number ≥ 1") into *value.
CLI::Option* AddIntOption(CLI::App* verb, const std::string& name, const std::string& type,
                          const std::string& description, int* value, int min);
// A finite number ≥ `min` ("--tolerance -1: not a number ≥ 0") into *value.
CLI::Option* AddNumberOption(CLI::App* verb, const std::string& name, const std::string& type,
                             const std::string& description, double* value, double min);
// A string option that may be given many times, each appended to *values.
CLI::Option* AddRepeatable(CLI::App* verb, const std::string& name, const std::string& type,
                           std::vector<std::string>* values, const std::string& description);

// The message for a required option that was not given: "missing INPUT", "missing --target
// BONE=x,y,z", "missing -o OUT.png (use -o - for stdout)" (a type ending in "|-" allows "-").
std::string MissingMessage(const CLI::Option& option);
// The first required option of `verb` that was not given, or nullptr.
const CLI::Option* FirstMissing(const CLI::App& verb);

// -o's file must end in one of `extensions` ("-" also passes when `allows_stdout`; an empty
// output is left to MissingMessage): "the output must end in .glb or .gltf (got \"a.obj\")".
void CheckExtension(const std::string& output, const std::vector<std::string>& extensions,
                    bool allows_stdout);

// Throws CLI::ValidationError(message) when `failed` (a verb's checks once its options are read,
// in its CLI11 callback).
void Check(bool failed, const std::string& message);

}  // namespace marionette::cli
