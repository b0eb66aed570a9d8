#include "app/cli/cli_args.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/io/write_file_atomic.h"

namespace marionette::cli {

bool ArgCursor::TakeValue(const std::string& name, std::string* value, std::string* error) {
  if (done()) {
    *error = name + " needs a value";
    return false;
  }
  *value = Take();
  return true;
}

bool WantsHelp(const std::vector<std::string>& args) {
  for (const std::string& arg : args) {
    if (arg == "--help" || arg == "-h") return true;
  }
  return false;
}

int ReportError(const std::string& verb, const std::string& message, int exit_code) {
  std::cerr << "marionette " << verb << ": " << message << "\n";
  return exit_code;
}

int UsageError(const std::string& verb, const std::string& message) {
  return ReportError(verb, message + " (see marionette " + verb + " --help)");
}

int WriteOutput(const std::string& verb, const std::string& output, const std::string& text) {
  if (output == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
  }
  const Status status = io::WriteFileAtomic(output, text);
  if (!status.ok()) {
    std::cerr << "marionette " << verb << ": " << status.error().message << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

std::optional<double> ParseDouble(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> ParseInt(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

bool ParseSkinningOption(const std::string& value, skinning::SkinningMethod* method,
                         std::string* error) {
  const std::optional<skinning::SkinningMethod> parsed = skinning::ParseSkinningMethod(value);
  if (!parsed) {
    *error = "--skinning " + value + ": not lbs or dqs";
    return false;
  }
  *method = *parsed;
  return true;
}

}  // namespace marionette::cli
