// Atomic file writes: the old file stays intact unless the new one is complete (DESIGN §3).
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"

namespace marionette::io {

// Writes `contents` to a temporary file in the folder of `path`, flushes it to disk, and renames
// it over `path`. On failure the temporary file is removed, `path` is unchanged, and the error
// says why ("out.json: cannot create a file in /dir: Permission denied").
//
// Fault injection for tests: when the environment variable MARIONETTE_FAIL_WRITE_AFTER_BYTES is
// set to a whole number N, the write stops after N bytes of `contents` (N ≥ size: no failure) and
// fails as a full disk would (ENOSPC, "write failed: No space left on device"), so tests can
// check that a save failing midway leaves the old file intact and no temporary file behind.
Status WriteFileAtomic(const std::string& path, std::string_view contents);

}  // namespace marionette::io
