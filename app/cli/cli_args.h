// What the verbs share beyond their options (option_groups.h): exit codes, the one way to report
// an error or a warning, writing the output, and number parsing.
#pragma once

#include <optional>
#include <string>

namespace marionette::cli {

// Exit codes of every verb (DESIGN §5).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // failure while running (e.g. cannot write the output)
inline constexpr int kExitBadInput = 2;  // bad usage or bad input

// "Exit codes: 0 success, 1 failure while running, 2 bad usage or bad input." (help footers).
std::string ExitCodesText();

// Writes a verb's output: to standard output for "-", else atomically to the file. Returns the
// exit code; a failure is reported as ReportError does, with exit code 1.
int WriteOutput(const std::string& verb, const std::string& output, const std::string& text);

// Prints "marionette <verb>: <message>" on stderr and returns `exit_code`.
int ReportError(const std::string& verb, const std::string& message, int exit_code = kExitBadInput);
// A usage error: as ReportError with " (see marionette <verb> --help)" added; returns 2. An empty
// `verb` is the command line as a whole ("marionette: ... (see marionette --help)").
int UsageError(const std::string& verb, const std::string& message);
// Prints "warning: <message>" on stderr (the message names the file it is about).
void Warn(const std::string& message);

// Parses a whole decimal number (no trailing characters, finite); nullopt otherwise.
std::optional<double> ParseDouble(const std::string& text);
std::optional<int> ParseInt(const std::string& text);

}  // namespace marionette::cli
