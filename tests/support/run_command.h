// Runs the real marionette executable as a child process and captures what it prints.
#pragma once

#include <string>

namespace marionette::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs `MARIONETTE_EXECUTABLE <arguments>` through the shell (arguments are shell words).
CommandResult RunMarionette(const std::string& arguments);

}  // namespace marionette::testing
