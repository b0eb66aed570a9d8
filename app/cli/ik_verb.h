// `marionette ik INPUT --target BONE=x,y,z ... -o OUT`: inverse kinematics (docs/CLI.md).
#pragma once

#include <CLI/CLI.hpp>

#include "app/cli/verb.h"

namespace marionette::cli {

// Declares the verb on `root`; its run returns the exit code (0, 1 or 2; messages on stderr).
Verb AddIkVerb(CLI::App* root);

}  // namespace marionette::cli
