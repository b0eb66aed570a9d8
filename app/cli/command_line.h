// The whole command line (DESIGN §5), declared with CLI11: `marionette [FILE]` and
// `marionette --benchmark-frames N [FILE]` open the editor; `marionette VERB ...` runs one verb.
// Help is generated from the declarations (`marionette --help`, `marionette VERB --help`). Every
// usage error goes one way: "marionette VERB: <message> (see marionette VERB --help)" on stderr
// and exit code 2.
#pragma once

#include <functional>
#include <string>

namespace marionette::cli {

struct EditorLaunch {
  std::string file;          // "" = the default character
  int benchmark_frames = 0;  // > 0: time this many frames and quit
};

// Reads argv and runs what it asks for; `open_editor` runs the editor window. Returns the exit
// code.
int RunCommandLine(int argc, const char* const* argv,
                   const std::function<int(const EditorLaunch&)>& open_editor);

}  // namespace marionette::cli
