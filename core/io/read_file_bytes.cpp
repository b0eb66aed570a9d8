#include "core/io/read_file_bytes.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/error_location.h"

namespace marionette::io {

Result<std::string> ReadFileBytes(const std::string& path) {
  const std::string file = BaseName(path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return MakeError(file, "", "file not found");
  if (std::filesystem::is_directory(path, ec)) return MakeError(file, "", "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return MakeError(file, "", "cannot open file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return MakeError(file, "", "read error");
  return bytes.str();
}

}  // namespace marionette::io
