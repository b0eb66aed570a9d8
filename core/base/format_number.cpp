#include "core/base/format_number.h"

#include <cassert>
#include <cmath>
#include <cstdio>

namespace marionette {

void AppendNumber(double value, std::string* out) {
  assert(std::isfinite(value) && "writers only write finite numbers");
  char buffer[32];
  const double signed_zero_free = value == 0 ? 0.0 : value;
  const int n = std::snprintf(buffer, sizeof(buffer), "%.17g", signed_zero_free);
  out->append(buffer, static_cast<size_t>(n));
}

std::string FormatNumber(double value) {
  std::string out;
  AppendNumber(value, &out);
  return out;
}

}  // namespace marionette
