// libFuzzer harness of the DMAT reader: the input is a whole ASCII .dmat file. Any Error is a
// normal outcome; crashes, leaks and sanitizer reports are findings.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/dmat_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const marionette::Result<Eigen::MatrixXd> matrix = marionette::io::ParseDmat(text, "fuzz.dmat");
  (void)matrix.ok();
  return 0;
}
