#include "core/base/error_location.h"

#include <algorithm>

namespace marionette {

Error MakeError(std::string_view file, std::string_view place, std::string_view what) {
  std::string message(file);
  message += ": ";
  if (!place.empty()) {
    message += place;
    message += ": ";
  }
  message += what;
  return Error{std::move(message)};
}

std::string LineColumnAt(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  size_t line = 1;
  size_t column = 1;
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string BaseName(std::string_view path) {
  const size_t slash = path.find_last_of('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

}  // namespace marionette
