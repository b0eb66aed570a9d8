// Atomic file writes: the old file stays intact unless the new one is complete (DESIGN §3).
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"

namespace marionette::io {

// Writes `contents` to a temporary file in the folder of `path` (.<name>.tmp-<pid>-XXXXXX),
// flushes it to disk, and renames it over `path`. On failure the temporary file is removed, `path`
// is unchanged, and the error says why ("out.json: cannot create a file in /dir: Permission
// denied"). A process killed midway (SIGKILL, a power cut) leaves `path` as it was, old or new,
// never in between; the temporary file it leaves is removed by the next write of `path` or by
// RemoveStaleTemporaries.
//
// Fault injection for tests: when the environment variable MARIONETTE_FAIL_WRITE_AFTER_BYTES is
// set to a whole number N, the write stops after N bytes of `contents` (N ≥ size: no failure) and
// fails as a full disk would (ENOSPC, "write failed: No space left on device"), so tests can
// check that a save failing midway leaves the old file intact and no temporary file behind.
Status WriteFileAtomic(const std::string& path, std::string_view contents);

// Removes the temporary files that writes of `path` left behind in its folder when their process
// died: those whose process id is no longer running (a write in progress elsewhere is kept).
// Returns how many were removed.
int RemoveStaleTemporaries(const std::string& path);

}  // namespace marionette::io
