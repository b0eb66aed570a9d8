// Number formatting shared by every writer: doubles with 17 significant digits (round-trips).
#pragma once

#include <string>

namespace marionette {

// "%.17g" of `value`; non-finite values are a programmer mistake at the writer (asserted).
// −0 is written as "0": JSON readers take "-0" for the integer 0, so a file written, read and
// written again keeps its bytes (and a skeleton fingerprint stays the same across a save).
std::string FormatNumber(double value);

// Appends FormatNumber(value) to *out without a temporary string.
void AppendNumber(double value, std::string* out);

}  // namespace marionette
