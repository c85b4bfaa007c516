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

// The task's folder removed (or moved away) while watched: the watch says so, and waits no
// more, so --watch can stop with a message instead of waiting for ever on nothing.
TEST(TaskWatch, AFolderThatGoesAwayIsGone) {
  for (const bool moved : {false, true}) {
    Scripts s;
    s.save("tasks/a.lua");
    TaskWatch w(s.root / "tasks" / "a.lua", s.root);
    EXPECT_FALSE(w.gone());
    if (moved) fs::rename(s.root / "tasks", s.root / "elsewhere");
    else fs::remove_all(s.root / "tasks");
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(w.wait(2000ms));
    EXPECT_TRUE(w.gone()) << (moved ? "moved" : "removed");
    EXPECT_FALSE(w.wait(2000ms));
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 1500ms) << "a gone folder is not waited on";
  }
}

}  // namespace
}  // namespace pourlab::app
