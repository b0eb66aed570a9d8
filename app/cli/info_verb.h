// `marionette info INPUT`: what a file holds (bones, meshes, weights, keys, limits), in words.
#pragma once

#include <string>
#include <vector>

namespace marionette::cli {

// args: everything after "info". Returns the exit code; the description goes to stdout.
int RunInfo(const std::vector<std::string>& args);

const char* InfoHelp();

}  // namespace marionette::cli
