#pragma once
// `pourlab play TASK --watch`: tells when the task file, or a file of the scripts' lib/ folder
// it may require, was saved (Linux inotify on the two folders, so an editor that saves by
// writing a new file and renaming it over the old one is seen too). Given a folder instead
// of a task (the game's menu with --watch), any *.lua saved in it counts; changed() names it.
//
//   TaskWatch watch(task, scripts_dir);
//   while (!stop) if (watch.wait(200ms)) rerun();
#include <chrono>
#include <filesystem>
#include <string>

namespace pourlab::app {

class TaskWatch {
 public:
  /// Watches `task` (or, when it is a folder, every *.lua in it) and every *.lua of
  /// `scripts_dir`/lib. Throws InputError when the task's folder cannot be watched (a lib/
  /// folder that is not there is not watched).
  TaskWatch(const std::filesystem::path& task, const std::filesystem::path& scripts_dir);
  ~TaskWatch();
  TaskWatch(const TaskWatch&) = delete;
  TaskWatch& operator=(const TaskWatch&) = delete;

  /// Waits up to `timeout` for a save of a watched file; true when there was one. Saves that
  /// follow within `settle` (an editor's write, then its rename) count as the same one.
  bool wait(std::chrono::milliseconds timeout, std::chrono::milliseconds settle = std::chrono::milliseconds(80));
  /// The file of the last save seen.
  const std::string& changed() const { return changed_; }
  /// Whether the last save was of a lib/ file (which any task may require).
  bool changed_lib() const { return changed_lib_; }
  /// Whether the task's folder was removed or moved away (wait() then returns false at once).
  bool gone() const { return gone_; }

 private:
  bool read_events();  // true when an event named a watched file

  int fd_ = -1;
  int task_dir_watch_ = -1, lib_watch_ = -1;
  std::string task_name_, changed_;  // task_name_ empty: any *.lua of the folder
  bool changed_lib_ = false;
  bool gone_ = false;
  std::filesystem::path task_dir_, lib_dir_;
};

}  // namespace pourlab::app
