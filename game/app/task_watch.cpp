#include "app/task_watch.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "core/errors.hpp"
#include "core/text_quote.hpp"

namespace pourlab::app {

namespace {
// A save: written and closed, or renamed into place (or a new file made there).
constexpr std::uint32_t kSaved = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE;
// The task's folder itself removed or moved away: nothing there can be saved any more.
constexpr std::uint32_t kFolderGone = IN_DELETE_SELF | IN_MOVE_SELF;
}  // namespace

TaskWatch::TaskWatch(const std::filesystem::path& task, const std::filesystem::path& scripts_dir) {
  const std::filesystem::path abs = std::filesystem::absolute(task).lexically_normal();
  std::error_code is_dir_error;
  const bool folder = std::filesystem::is_directory(abs, is_dir_error);
  task_dir_ = folder ? abs : abs.parent_path();
  task_name_ = folder ? std::string() : abs.filename().string();
  lib_dir_ = (std::filesystem::absolute(scripts_dir) / "lib").lexically_normal();
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) throw InputError(std::string("play --watch: cannot watch files (inotify: ") + std::strerror(errno) + ")");
  task_dir_watch_ = inotify_add_watch(fd_, task_dir_.c_str(), kSaved | kFolderGone);
  if (task_dir_watch_ < 0) {
    const std::string why = std::strerror(errno);
    close(fd_);
    throw InputError("play --watch: cannot watch " + quote(task_dir_.string()) + " (" + why + ")");
  }
  std::error_code ec;
  if (std::filesystem::is_directory(lib_dir_, ec) && lib_dir_ != task_dir_)
    lib_watch_ = inotify_add_watch(fd_, lib_dir_.c_str(), kSaved);
}

TaskWatch::~TaskWatch() {
  if (fd_ >= 0) close(fd_);
}

bool TaskWatch::read_events() {
  bool saved = false;
  alignas(inotify_event) std::array<char, 8192> buf{};
  while (true) {
    const ssize_t n = read(fd_, buf.data(), buf.size());
    if (n <= 0) break;  // EAGAIN: nothing more for now
    for (ssize_t off = 0; off < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buf.data() + off);
      const std::string name = e->len > 0 ? std::string(e->name) : std::string();
      const bool lua = name.size() > 4 && name.ends_with(".lua");
      const bool task = e->wd == task_dir_watch_ && (task_name_.empty() ? lua : name == task_name_);
      const bool lib = e->wd == lib_watch_ && lua;
      if (e->wd == task_dir_watch_ && (e->mask & (kFolderGone | IN_IGNORED)) != 0) gone_ = true;
      if (task || lib) {
        saved = true;
        changed_lib_ = lib;
        changed_ = ((lib ? lib_dir_ : task_dir_) / name).string();
      }
      off += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
    }
  }
  return saved;
}

bool TaskWatch::wait(std::chrono::milliseconds timeout, std::chrono::milliseconds settle) {
  if (gone_) return false;
  pollfd p{fd_, POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return false;  // timeout, or a signal
  if (!read_events()) return false;
  // Let the editor finish: drain what follows within `settle`.
  while (poll(&p, 1, static_cast<int>(settle.count())) > 0) read_events();
  return true;
}

}  // namespace pourlab::app
