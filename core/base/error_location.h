// Helpers that build Error messages naming the file and the place.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace marionette {

// "<file>: <place>: <what>", or "<file>: <what>" when place is empty.
Error MakeError(std::string_view file, std::string_view place, std::string_view what);

// The 1-based line and column of byte `offset` in `text`, as "line L, column C".
std::string LineColumnAt(std::string_view text, size_t offset);

// The file name part of a path ("../data/rig.json" -> "rig.json").
std::string BaseName(std::string_view path);

}  // namespace marionette
