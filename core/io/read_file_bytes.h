// Reads a whole file into memory, for the readers that parse from a buffer.
#pragma once

#include <string>

#include "core/base/result.h"

namespace marionette::io {

// The bytes of the file at `path` (binary, unmodified). Errors name BaseName(path): the file does
// not exist, is a directory, or cannot be read.
Result<std::string> ReadFileBytes(const std::string& path);

}  // namespace marionette::io
