// `marionette weights INPUT -o OUT.dmat`: the automatic (bone heat) skin weights the editor
// computes for a mesh without weights, written as a DMAT file so that a pipeline can keep them.
#pragma once

#include <CLI/CLI.hpp>

#include "app/cli/verb.h"

namespace marionette::cli {

// Declares the verb on `root`; its run returns the exit code (0, 1 when the weights cannot be
// computed or written, 2 for bad usage or input).
Verb AddWeightsVerb(CLI::App* root);

}  // namespace marionette::cli
