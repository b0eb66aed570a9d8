#include "app/cli/cli_args.h"

#include <charconv>
#include <cmath>

namespace marionette::cli {

bool ArgCursor::TakeValue(const std::string& name, std::string* value, std::string* error) {
  if (done()) {
    *error = name + " needs a value";
    return false;
  }
  *value = Take();
  return true;
}

std::optional<double> ParseDouble(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> ParseInt(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace marionette::cli
