// Command-line parsing shared by the verbs: a cursor over argv with typed option values.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/skinning/skinning_method.h"

namespace marionette::cli {

// Exit codes of every verb (DESIGN §5).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // failure while running (e.g. cannot write the output)
inline constexpr int kExitBadInput = 2;  // bad usage or bad input

// Thrown nowhere: parse functions return false and fill `error` with one line.
class ArgCursor {
 public:
  explicit ArgCursor(std::vector<std::string> args) : args_(std::move(args)) {}

  bool done() const { return next_ >= args_.size(); }
  std::string Take() { return args_[next_++]; }

  // The value after option `name`; false (with *error) when it is missing.
  bool TakeValue(const std::string& name, std::string* value, std::string* error);

 private:
  std::vector<std::string> args_;
  size_t next_ = 0;
};

// True when any argument is --help or -h.
bool WantsHelp(const std::vector<std::string>& args);

// Writes a verb's output: to standard output for "-", else atomically to the file. Returns the
// exit code; a failure is reported on stderr as "marionette <verb>: <message>".
int WriteOutput(const std::string& verb, const std::string& output, const std::string& text);

// Prints "marionette <verb>: <message>" on stderr and returns `exit_code`.
int ReportError(const std::string& verb, const std::string& message, int exit_code = kExitBadInput);
// A usage error: as ReportError with " (see marionette <verb> --help)" added; returns 2.
int UsageError(const std::string& verb, const std::string& message);

// Parses a whole decimal number (no trailing characters, finite); nullopt otherwise.
std::optional<double> ParseDouble(const std::string& text);
std::optional<int> ParseInt(const std::string& text);

// The value of --skinning ("lbs" or "dqs") into *method; false with *error otherwise.
bool ParseSkinningOption(const std::string& value, skinning::SkinningMethod* method,
                         std::string* error);

}  // namespace marionette::cli
