#include "core/io/npy_writer.h"

namespace marionette::io {

std::string WriteNpy(std::string_view descr, std::span<const std::int64_t> shape,
                     std::string_view data) {
  std::string header = "{'descr': '" + std::string(descr) + "', 'fortran_order': False, 'shape': (";
  for (size_t i = 0; i < shape.size(); ++i) {
    header += std::to_string(shape[i]);
    if (i + 1 < shape.size() || shape.size() == 1) header += shape.size() == 1 ? "," : ", ";
  }
  header += "), }";
  const size_t preamble = 10;  // magic 6, version 2, header length 2
  while ((preamble + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(header.size() & 0xFF));
  out.push_back(static_cast<char>((header.size() >> 8) & 0xFF));
  out += header;
  out += data;
  return out;
}

}  // namespace marionette::io
