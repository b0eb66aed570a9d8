#include "core/io/dmat_writer.h"

#include "core/base/format_number.h"
#include "core/io/write_file_atomic.h"

namespace marionette::io {

std::string DmatText(const Eigen::MatrixXd& matrix) {
  std::string text = std::to_string(matrix.cols()) + " " + std::to_string(matrix.rows()) + "\n";
  for (Eigen::Index c = 0; c < matrix.cols(); ++c) {
    for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
      AppendNumber(matrix(r, c), &text);
      text.push_back('\n');
    }
  }
  return text;
}

Status WriteDmat(const Eigen::MatrixXd& matrix, const std::string& path) {
  return WriteFileAtomic(path, DmatText(matrix));
}

}  // namespace marionette::io
