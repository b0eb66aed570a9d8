// `marionette eval INPUT [opts] -o OUT`: bone transforms, tips and skinned vertices (DESIGN §5).
#pragma once

#include <CLI/CLI.hpp>

#include "app/cli/verb.h"

namespace marionette::cli {

// Declares the verb on `root`; its run returns the exit code (0, 1 or 2; messages on stderr).
Verb AddEvalVerb(CLI::App* root);

}  // namespace marionette::cli
