// Runs the real marionette executable as a child process and captures what it prints.
#pragma once

#include <string>

namespace marionette::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs `<environment> MARIONETTE_EXECUTABLE <arguments>` through the shell (arguments are shell
// words; `environment` is a command prefix such as "env -u DISPLAY", or empty).
CommandResult RunMarionette(const std::string& arguments, const std::string& environment = "");

}  // namespace marionette::testing
