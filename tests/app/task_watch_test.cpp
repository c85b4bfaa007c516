// TaskWatch (app/task_watch.hpp), the inotify behind --watch: one task file and its lib/
// folder, or (the game's menu) a whole folder of tasks, each save named, other files ignored.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/task_watch.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace pourlab::app {
namespace {

struct Scripts {
  fs::path root = fs::temp_directory_path() /
                  ("pourlab_watch_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  Scripts() {
    fs::remove_all(root);
    fs::create_directories(root / "tasks");
    fs::create_directories(root / "lib");
  }
  ~Scripts() { fs::remove_all(root); }
  void save(const fs::path& rel, const std::string& text = "return {}\n") const { std::ofstream(root / rel) << text; }
};

TEST(TaskWatch, OneTaskSeesItsSavesAndItsLibNotItsNeighbours) {
  Scripts s;
  s.save("tasks/a.lua");
  s.save("tasks/b.lua");
  TaskWatch w(s.root / "tasks" / "a.lua", s.root);
  EXPECT_FALSE(w.wait(50ms));
  s.save("tasks/b.lua", "-- another exercise\n");
  EXPECT_FALSE(w.wait(200ms)) << w.changed();
  s.save("tasks/a.lua", "-- saved\n");
  ASSERT_TRUE(w.wait(2000ms));
  EXPECT_EQ(fs::path(w.changed()).filename(), "a.lua");
  EXPECT_FALSE(w.changed_lib());
  s.save("lib/helpers.lua");
  ASSERT_TRUE(w.wait(2000ms));
  EXPECT_TRUE(w.changed_lib());
}

TEST(TaskWatch, AFolderSeesEveryTaskSavedInItAndNamesIt) {
  Scripts s;
  s.save("tasks/a.lua");
  TaskWatch w(s.root / "tasks", s.root);
  s.save("tasks/b.lua", "-- saved\n");
  ASSERT_TRUE(w.wait(2000ms));
  EXPECT_EQ(fs::path(w.changed()).filename(), "b.lua");
  EXPECT_FALSE(w.changed_lib());
  s.save("tasks/notes.txt", "not a task");
  EXPECT_FALSE(w.wait(200ms)) << w.changed();
  s.save("lib/helpers.lua");
  ASSERT_TRUE(w.wait(2000ms));
  EXPECT_TRUE(w.changed_lib());
}

}  // namespace
}  // namespace pourlab::app
