// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace hovcov::io {
namespace {

std::string errno_text(const char* action) { return std::string(action) + ": " + std::strerror(errno); }

// Writes all of `content` to `fd`, retrying short writes and EINTR. False on error (errno set).
bool write_all(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

void write_stdout(std::string_view content) {
  std::fflush(stdout);  // keep anything already buffered in order
  if (!write_all(STDOUT_FILENO, content)) throw IoError("<stdout>", errno_text("cannot write"));
}

void write_special(const std::string& destination, std::string_view content) {
  const int fd = ::open(destination.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(destination, errno_text("cannot write"));
  bool ok = write_all(fd, content);
  int saved = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    saved = errno;
  }
  if (!ok) {
    errno = saved;
    throw IoError(destination, errno_text("cannot write"));
  }
}

}  // namespace

void write_output(const std::string& destination, std::string_view content) {
  if (destination == "-") {
    write_stdout(content);
    return;
  }
  std::filesystem::path dest(destination);
  if (dest.filename().empty()) throw IoError(destination, "cannot write: not a file name");
  struct stat st{};
  if (::stat(dest.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      errno = EISDIR;
      throw IoError(destination, errno_text("cannot write"));
    }
    // A device or pipe (/dev/stdout, /dev/null, a fifo) is written in place: renaming over it
    // would replace the special file instead of writing to it.
    if (!S_ISREG(st.st_mode)) {
      write_special(destination, content);
      return;
    }
    // A symbolic link to a file: replace the file it points to, not the link.
    std::error_code ec;
    const std::filesystem::path target = std::filesystem::canonical(dest, ec);
    if (!ec) dest = target;
  }
  const std::filesystem::path dir = dest.has_parent_path() ? dest.parent_path() : ".";

  // A unique name in the destination's directory, so that rename() stays on one file system.
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name += dest.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter.fetch_add(1));
  const std::filesystem::path temporary = dir / name;
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw IoError(destination, errno_text("cannot write"));

  bool ok = write_all(fd, content) && ::fsync(fd) == 0;
  int saved = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    saved = errno;
  }
  if (ok && ::rename(temporary.c_str(), dest.c_str()) != 0) {
    ok = false;
    saved = errno;
  }
  if (!ok) {
    ::unlink(temporary.c_str());
    errno = saved;
    throw IoError(destination, errno_text("cannot write"));
  }
}

}  // namespace hovcov::io
