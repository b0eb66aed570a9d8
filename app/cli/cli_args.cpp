#include "app/cli/cli_args.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/base/printable_text.h"
#include "core/base/result.h"
#include "core/io/write_file_atomic.h"

namespace marionette::cli {
namespace {

std::string Prefix(const std::string& verb) {
  return verb.empty() ? "marionette: " : "marionette " + verb + ": ";
}

}  // namespace

std::string ExitCodesText() {
  return "Exit codes: 0 success, 1 failure while running, 2 bad usage or bad input.";
}

int ReportError(const std::string& verb, const std::string& message, int exit_code) {
  std::cerr << Prefix(verb) << PrintableText(message) << "\n";
  return exit_code;
}

int UsageError(const std::string& verb, const std::string& message) {
  const std::string command = verb.empty() ? "marionette" : "marionette " + verb;
  return ReportError(verb, message + " (see " + command + " --help)");
}

void Warn(const std::string& message) {
  std::cerr << "warning: " << PrintableText(message) << "\n";
}

int WriteOutput(const std::string& verb, const std::string& output, const std::string& text) {
  if (output == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
  }
  const Status status = io::WriteFileAtomic(output, text);
  if (!status.ok()) return ReportError(verb, status.error().message, kExitFailure);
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

}  // namespace marionette::cli
