// `marionette info INPUT`: what a file holds (bones, meshes, weights, keys, limits), in words.
#pragma once

#include <CLI/CLI.hpp>

#include "app/cli/verb.h"

namespace marionette::cli {

// Declares the verb on `root`; its run returns the exit code (0, or 2 for bad usage or input; the
// description goes to stdout).
Verb AddInfoVerb(CLI::App* root);

}  // namespace marionette::cli
