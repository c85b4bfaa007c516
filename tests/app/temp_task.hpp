#pragma once
// A task file written to the temp folder for one test (named by the test, removed after it)
// and the session options that load it against the repository's scripts/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "task/session.hpp"

namespace pourlab::app::testing {

struct TempTask {
  std::filesystem::path file;
  TempTask(const std::string& prefix, const std::string& text) {
    file = std::filesystem::temp_directory_path() /
           (prefix + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".lua");
    std::ofstream(file) << text;
  }
  ~TempTask() { std::filesystem::remove(file); }
  TempTask(const TempTask&) = delete;
  TempTask& operator=(const TempTask&) = delete;
  task::SessionOptions options(const std::string& language = "en") const {
    task::SessionOptions o;
    o.task = file;
    o.scripts_dir = std::filesystem::path(POURLAB_SOURCE_ROOT) / "scripts";
    o.language = language;
    return o;
  }
};

}  // namespace pourlab::app::testing
