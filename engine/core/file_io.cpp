#include "core/file_io.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/errors.hpp"
#include "core/text_quote.hpp"

namespace pourlab {
namespace {

std::string name(const std::string& what, const std::filesystem::path& path) {
  return what + " " + quote(path.string(), 200);
}

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symlink";
  return "not a regular file";
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError(at(where, what));
}

[[noreturn]] void fail_write(const std::string& where, const std::string& what) {
  throw WriteError(at(where, what));
}

std::string errno_text() { return std::strerror(errno); }

// Writes all of `bytes` to `fd`, retrying short writes and EINTR.
void write_all(int fd, std::string_view bytes, const std::string& where) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_write(where, "write failed: " + errno_text());
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string not_regular_reason(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return S_ISREG(st.st_mode) ? std::string{} : kind_of(st.st_mode);
}

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what) {
  const std::string where = name(what, path);
  if (path.empty()) fail(what, "no file named (empty path)");
  if (path.native().find('\0') != std::string::npos) fail(where, "the path holds a NUL byte");
  // O_NONBLOCK: open() of a FIFO with no writer would otherwise block forever. fstat on the
  // opened descriptor (not stat on the name) so nothing can swap the file in between.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail(where, "cannot open: " + errno_text());
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail(where, "cannot stat: " + errno_text());
  if (!S_ISREG(st.st_mode)) fail(where, "is " + kind_of(st.st_mode) + ", not a regular file");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    fail(where, "is " + std::to_string(st.st_size) + " bytes, over the limit of " + std::to_string(max_bytes));
  // Back to blocking reads for a regular file.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string out;
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  while (true) {
    if (got == out.size()) {
      // The file may have grown since fstat; read on up to the cap.
      if (out.size() >= max_bytes + 1) break;
      out.resize(std::min(max_bytes + 1, out.size() * 2 + 4096));
    }
    const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(where, "read failed: " + errno_text());
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > max_bytes) fail(where, "is over the limit of " + std::to_string(max_bytes) + " bytes");
  out.resize(got);
  return out;
}

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  const std::string where = name(what_, path_);
  if (path_.empty()) fail(what_, "no file named (empty path)");
  if (path_.native().find('\0') != std::string::npos) fail(where, "the path holds a NUL byte");
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode)) {
      // /dev/null, /dev/stdout's terminal, /dev/full: written in place, never replaced.
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
      if (fd_ < 0) fail(where, "cannot open: " + errno_text());
      return;
    }
    if (!S_ISREG(st.st_mode)) fail(where, "is " + kind_of(st.st_mode) + "; refusing to replace it");
  } else if (errno != ENOENT) {
    fail(where, "cannot stat: " + errno_text());
  }
  std::string tmpl = path_.string() + ".tmp-XXXXXX";
  fd_ = ::mkstemp(tmpl.data());
  if (fd_ < 0) fail(where, "cannot create a temporary file beside it: " + errno_text());
  ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
  tmp_ = tmpl;
  // mkstemp makes 0600; a record or a report should be as readable as any new file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd_, 0666 & ~mask);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFileWriter::write(std::string_view bytes) {
  if (fd_ < 0) fail(name(what_, path_), "written after commit");
  write_all(fd_, bytes, name(what_, path_));
}

void AtomicFileWriter::commit() {
  const std::string where = name(what_, path_);
  if (fd_ < 0) return;
  const int fd = std::exchange(fd_, -1);
  if (!tmp_.empty() && ::fsync(fd) != 0) {
    ::close(fd);
    fail_write(where, "cannot flush: " + errno_text());
  }
  if (::close(fd) != 0) fail_write(where, "close failed: " + errno_text());
  if (tmp_.empty()) return;  // a character device, written in place
  // The target may have changed since the constructor looked: look again just before.
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    fail(where, "is " + kind_of(st.st_mode) + "; refusing to replace it");
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) fail_write(where, "cannot rename into place: " + errno_text());
  tmp_.clear();
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents, const std::string& what) {
  AtomicFileWriter w(path, what);
  w.write(contents);
  w.commit();
}

}  // namespace pourlab
