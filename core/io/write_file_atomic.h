// Atomic file writes: the old file stays intact unless the new one is complete (DESIGN §3).
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"

namespace marionette::io {

// Writes `contents` to a temporary file in the folder of `path`, flushes it to disk, and renames
// it over `path`. On failure the temporary file is removed, `path` is unchanged, and the error
// says why ("out.json: cannot create a file in /dir: Permission denied").
Status WriteFileAtomic(const std::string& path, std::string_view contents);

}  // namespace marionette::io
