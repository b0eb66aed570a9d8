#include "core/io/write_file_atomic.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/base/error_location.h"

namespace marionette::io {
namespace {

std::string Folder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// The byte count of MARIONETTE_FAIL_WRITE_AFTER_BYTES (see the header), or SIZE_MAX when unset
// or not a whole number.
size_t FailAfterBytes() {
  const char* text = std::getenv("MARIONETTE_FAIL_WRITE_AFTER_BYTES");
  if (text == nullptr || *text < '0' || *text > '9') return SIZE_MAX;
  char* end = nullptr;
  errno = 0;
  const unsigned long long bytes = std::strtoull(text, &end, 10);
  if (errno != 0 || *end != '\0') return SIZE_MAX;
  return static_cast<size_t>(bytes);
}

// Writes all of `contents` to fd and syncs it; false with errno set on failure.
bool WriteAll(int fd, std::string_view contents) {
  const size_t fail_after = FailAfterBytes();
  size_t written = 0;
  while (written < contents.size()) {
    if (written >= fail_after) {
      errno = ENOSPC;  // the test hook: a full disk midway
      return false;
    }
    const size_t chunk = std::min(contents.size(), fail_after) - written;
    const ssize_t n = ::write(fd, contents.data() + written, chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    written += static_cast<size_t>(n);
  }
  return ::fsync(fd) == 0;
}

}  // namespace

Status WriteFileAtomic(const std::string& path, std::string_view contents) {
  const std::string folder = Folder(path);
  std::string temp = folder + "/." + BaseName(path) + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    return MakeError(BaseName(path), "",
                     "cannot create a file in " + folder + ": " + std::strerror(errno));
  }
  if (!WriteAll(fd, contents)) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(temp.c_str());
    return MakeError(BaseName(path), "", "write failed: " + why);
  }
  ::fchmod(fd, 0644);
  if (::close(fd) != 0 || std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    return MakeError(BaseName(path), "", "cannot replace the file: " + why);
  }
  return Status::Ok();
}

}  // namespace marionette::io
