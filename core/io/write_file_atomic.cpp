#include "core/io/write_file_atomic.h"

#include <fcntl.h>
#include <signal.h>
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

// ".<name>.tmp-": how the temporary files of `path` begin.
std::string TemporaryPrefix(const std::string& path) { return "." + BaseName(path) + ".tmp-"; }

// The process id in a temporary file name's rest ("<pid>-XXXXXX"), or -1.
long TemporaryOwner(std::string_view rest) {
  const size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string_view::npos || dash > 10) return -1;
  long pid = 0;
  for (const char c : rest.substr(0, dash)) {
    if (c < '0' || c > '9') return -1;
    pid = 10 * pid + (c - '0');
  }
  return pid;
}

bool ProcessRunning(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

}  // namespace

int RemoveStaleTemporaries(const std::string& path) {
  const std::string prefix = TemporaryPrefix(path);
  int removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(Folder(path), error)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const long owner = TemporaryOwner(std::string_view(name).substr(prefix.size()));
    if (owner <= 0 || ProcessRunning(owner)) continue;
    std::error_code ignored;
    if (std::filesystem::remove(entry.path(), ignored)) ++removed;
  }
  return removed;
}

Status WriteFileAtomic(const std::string& path, std::string_view contents) {
  RemoveStaleTemporaries(path);
  const std::string folder = Folder(path);
  std::string temp = folder + "/" + TemporaryPrefix(path) + std::to_string(::getpid()) + "-XXXXXX";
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
