// `marionette render INPUT [--time T] [--anim FILE] -o OUT.png [--size WxH] [--camera ...]`:
// one frame drawn offscreen with the editor's renderer (docs/CLI.md).
#pragma once

#include <CLI/CLI.hpp>

#include "app/cli/verb.h"

namespace marionette::cli {

// Declares the verb on `root`; its run returns the exit code (0, 1 when no OpenGL display can be
// had or the image cannot be written, 2 for bad usage or input).
Verb AddRenderVerb(CLI::App* root);

}  // namespace marionette::cli
