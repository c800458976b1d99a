// SPDX-License-Identifier: GPL-3.0-or-later
// A run directory while its run goes on (run_directory.hpp).
#include "run_directory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "hovcov/io/error.hpp"

namespace hovcov::cli {

namespace {

std::string errno_text(const char* action) { return std::string(action) + ": " + std::strerror(errno); }

fs::path sibling(const fs::path& dir, const char* suffix) {
  const fs::path d = directory_name(dir);
  const fs::path parent = d.has_parent_path() ? d.parent_path() : fs::path(".");
  std::string name = ".";
  name += d.filename().string();
  name += suffix;
  return parent / name;
}

}  // namespace

fs::path directory_name(const fs::path& dir) {
  fs::path d = dir;
  while (d.has_parent_path() && d.filename().empty() && d != d.root_path()) d = d.parent_path();
  return d;
}

fs::path pending_sibling(const fs::path& dir) { return sibling(dir, ".hovcov-new"); }
fs::path old_sibling(const fs::path& dir) { return sibling(dir, ".hovcov-old"); }

bool run_complete(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "summary.json", ec) && !fs::exists(dir / "checkpoint.json", ec);
}

void take_name(const fs::path& pending, const fs::path& dir) {
  const fs::path old = old_sibling(dir);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    fs::remove_all(old, ec);
    if (::rename(dir.c_str(), old.c_str()) != 0) throw io::IoError(dir.string(), errno_text("cannot replace"));
  }
  if (::rename(pending.c_str(), dir.c_str()) != 0) throw io::IoError(dir.string(), errno_text("cannot rename the run into place"));
  fs::remove_all(old, ec);
}

void replace_file(const fs::path& file, std::string_view content) {
  std::string name = ".";
  name += file.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  fs::path temporary = file;
  temporary.replace_filename(name);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw io::IoError(file.string(), errno_text("cannot write"));
  const char* p = content.data();
  std::size_t left = content.size();
  bool ok = true;
  while (ok && left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    ok = n >= 0;
    if (ok) {
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  int saved = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    saved = errno;
  }
  if (ok && ::rename(temporary.c_str(), file.c_str()) != 0) {
    ok = false;
    saved = errno;
  }
  if (!ok) {
    ::unlink(temporary.c_str());
    errno = saved;
    throw io::IoError(file.string(), errno_text("cannot write"));
  }
}

std::string read_text(const fs::path& file) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw io::IoError(file.string(), errno_text("cannot read"));
  std::string content;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, in.get())) > 0) content.append(buffer, got);
  if (std::ferror(in.get())) throw io::IoError(file.string(), errno_text("cannot read"));
  return content;
}

RowLog::RowLog(fs::path partial, std::string_view header) : path_(std::move(partial)), text_(header) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw io::IoError(path_.string(), errno_text("cannot write"));
  sync();
}

RowLog::RowLog(fs::path partial, std::uint64_t bytes) : path_(std::move(partial)) {
  text_ = read_text(path_);
  if (text_.size() < bytes) {
    throw io::IoError(path_.string(), "shorter than its checkpoint says (" + std::to_string(text_.size()) +
                                          " < " + std::to_string(bytes) + " bytes): cannot resume");
  }
  text_.resize(bytes);
  synced_ = text_.size();
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(bytes)) != 0 ||
      ::lseek(fd_, 0, SEEK_END) < 0) {
    throw io::IoError(path_.string(), errno_text("cannot write"));
  }
}

RowLog::~RowLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RowLog::sync() {
  const char* p = text_.data() + synced_;
  std::size_t left = text_.size() - synced_;
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw io::IoError(path_.string(), errno_text("cannot write"));
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  synced_ = text_.size();
  ::sync_file_range(fd_, 0, 0, SYNC_FILE_RANGE_WRITE);  // start the write-back, do not wait
}

void RowLog::remove() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  fs::remove(path_, ec);
}

}  // namespace hovcov::cli
