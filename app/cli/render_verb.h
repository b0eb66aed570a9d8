// `marionette render INPUT [--time T] [--anim FILE] -o OUT.png [--size WxH] [--camera ...]`:
// one frame drawn offscreen with the editor's renderer (docs/CLI.md).
#pragma once

#include <string>
#include <vector>

namespace marionette::cli {

// Runs the verb on the arguments after "render"; returns the exit code (0, 1 when no OpenGL
// display can be had or the image cannot be written, 2 for bad usage or input).
int RunRender(const std::vector<std::string>& args);

}  // namespace marionette::cli
