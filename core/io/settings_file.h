// The editor's settings file, settings.json in the state folder (state_folder.h), which the user
// may edit by hand; every member is optional:
//   {"autosave_interval_seconds": 30}
// autosave_interval_seconds: how often a document with unsaved changes is written to its
// recovery file (seconds, ≥ 0; 0 turns autosave off; default 30).
#pragma once

#include <string>

#include "core/base/result.h"

namespace marionette::io {

struct Settings {
  double autosave_interval_seconds = 30.0;
};

// The settings in the file at `path`; the defaults when there is no such file. A file that
// exists but is malformed is an error naming it and the place ("settings.json:
// autosave_interval_seconds: not a number (got a string)"): the caller warns and uses defaults.
Result<Settings> ReadSettings(const std::string& path);

}  // namespace marionette::io
