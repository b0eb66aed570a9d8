// `marionette weights INPUT -o OUT.dmat`: the automatic (bone heat) skin weights the editor
// computes for a mesh without weights, written as a DMAT file so that a pipeline can keep them.
#pragma once

#include <string>
#include <vector>

namespace marionette::cli {

// args: everything after "weights". Returns the exit code.
int RunWeights(const std::vector<std::string>& args);

const char* WeightsHelp();

}  // namespace marionette::cli
