// Where the default character (assets/, generated at build time) is on disk.
#pragma once

#include <string>

namespace marionette::app {

// The default character's keyframe file, the first that exists of:
//   $MARIONETTE_DEFAULT_CHARACTER (when set);
//   <folder of the executable>/../assets/default_character/wave.keys.json (build and install
//   trees); the path the build wrote it to.
// When none exists, the last candidate (so the error names where it was looked for).
std::string DefaultCharacterPath();

}  // namespace marionette::app
