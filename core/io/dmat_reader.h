// Reads a dense matrix from an ASCII DMAT file (libigl's format, used for seed rig weights).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace marionette::io {

// The rows by cols matrix of the ASCII DMAT file at `path`: a first line "cols rows", then
// cols * rows numbers (any whitespace between them) column by column (column-major order).
// Errors name the file and the line: a missing or malformed header, negative dimensions, a
// non-numeric or non-finite value, fewer or more values than cols * rows. The binary variant
// (header "0 0") is rejected as not supported.
Result<Eigen::MatrixXd> ReadDmat(const std::string& path);

// The same for the DMAT text already in memory; errors name `file`.
Result<Eigen::MatrixXd> ParseDmat(std::string_view text, std::string_view file);

}  // namespace marionette::io
