// Writes a dense matrix as an ASCII DMAT file (libigl's format), the layout ReadDmat reads back.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/base/result.h"

namespace marionette::io {

// The ASCII DMAT text of the rows by cols `matrix`: a first line "cols rows", then the
// cols * rows values column by column (column-major order), one per line, each with 17
// significant digits (FormatNumber) so they read back exactly. Values must be finite.
std::string DmatText(const Eigen::MatrixXd& matrix);

// Writes DmatText(matrix) to `path` atomically (WriteFileAtomic); errors name the file.
Status WriteDmat(const Eigen::MatrixXd& matrix, const std::string& path);

}  // namespace marionette::io
