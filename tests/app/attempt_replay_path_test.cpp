// --record DIR: one replay file per attempt, named by its UTC start and the task's stem
// (app/attempt_replay_path.hpp); --record FILE stays one file.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "app/attempt_replay_path.hpp"

namespace pourlab::app {
namespace {

namespace fs = std::filesystem;

// 2026-12-18 18:04:12.750 UTC.
std::chrono::system_clock::time_point at_18_04_12() {
  return std::chrono::system_clock::time_point(std::chrono::milliseconds(1797617052750LL));
}

TEST(AttemptReplayPath, ATimeIsWrittenInUtcToTheSecond) { EXPECT_EQ(compact_utc(at_18_04_12()), "20261218T180412Z"); }

TEST(AttemptReplayPath, AFolderIsAnExistingDirectoryOrEndsInASlash) {
  const fs::path dir = fs::temp_directory_path() / "pourlab_replay_path_folder";
  fs::remove_all(dir);
  EXPECT_FALSE(is_record_folder(dir.string())) << "a path that does not exist is a file";
  EXPECT_TRUE(is_record_folder(dir.string() + "/"));
  fs::create_directories(dir);
  EXPECT_TRUE(is_record_folder(dir.string()));
  std::ofstream(dir / "one.replay") << "x";
  EXPECT_FALSE(is_record_folder((dir / "one.replay").string()));
  EXPECT_FALSE(is_record_folder(""));
  fs::remove_all(dir);
}

TEST(AttemptReplayPath, TwoAttemptsInOneSecondGetTwoFilesAndTheFolderIsMade) {
  const fs::path dir = fs::temp_directory_path() / "pourlab_replay_path_names" / "deeper";
  fs::remove_all(dir.parent_path());
  const fs::path first = attempt_replay_path(dir, "scripts/tasks/catch.lua", at_18_04_12());
  EXPECT_EQ(first, dir / "20261218T180412Z-catch.replay");
  EXPECT_TRUE(fs::is_directory(dir));
  std::ofstream(first) << "x";
  EXPECT_EQ(attempt_replay_path(dir, "catch.lua", at_18_04_12()), dir / "20261218T180412Z-catch-2.replay");
  std::ofstream(dir / "20261218T180412Z-catch-2.replay") << "x";
  EXPECT_EQ(attempt_replay_path(dir, "catch.lua", at_18_04_12()), dir / "20261218T180412Z-catch-3.replay");
  EXPECT_EQ(attempt_replay_path(dir, "skim.lua", at_18_04_12()), dir / "20261218T180412Z-skim.replay");
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace pourlab::app
