// Number formatting shared by every writer: doubles with 17 significant digits (round-trips).
#pragma once

#include <string>

namespace marionette {

// "%.17g" of `value`; non-finite values are a programmer mistake at the writer (asserted).
std::string FormatNumber(double value);

// Appends FormatNumber(value) to *out without a temporary string.
void AppendNumber(double value, std::string* out);

}  // namespace marionette
