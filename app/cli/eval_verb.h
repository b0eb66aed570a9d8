// `marionette eval INPUT [opts] -o OUT`: bone transforms, tips and skinned vertices (DESIGN §5).
#pragma once

#include <string>
#include <vector>

namespace marionette::cli {

// args: everything after "eval". Returns the exit code (0, 1 or 2); messages go to stderr.
int RunEval(const std::vector<std::string>& args);

// The verb's --help text.
const char* EvalHelp();

}  // namespace marionette::cli
