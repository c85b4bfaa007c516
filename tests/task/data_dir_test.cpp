// Where the data is (task/data_dir.hpp): POURLAB_DATA first, then the folder beside the
// binary; a folder without scripts/ is an InputError naming where it looked; a bare task
// name is a shipped exercise. And the build tree mirrors the installed layout, so this test
// binary (BUILD/bin) finds the source scripts without being told the source path.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "core/errors.hpp"
#include "task/data_dir.hpp"

namespace pourlab::task {
namespace {

namespace fs = std::filesystem;

// A scratch PREFIX with bin/ and, when asked, share/pourlab/scripts/.
class Prefix {
 public:
  explicit Prefix(bool with_data) {
    root_ = fs::temp_directory_path() / ("pourlab_data_dir_" + std::to_string(::getpid()) + "_" +
                                         std::to_string(counter_++));
    fs::create_directories(root_ / "bin");
    if (with_data) fs::create_directories(root_ / "share" / "pourlab" / "scripts");
  }
  ~Prefix() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  Prefix(const Prefix&) = delete;
  Prefix& operator=(const Prefix&) = delete;
  fs::path exe() const { return root_ / "bin" / "pourlab"; }
  fs::path data() const { return root_ / "share" / "pourlab"; }
  const fs::path& root() const { return root_; }

 private:
  static inline int counter_ = 0;
  fs::path root_;
};

std::string message_of(const char* env, const fs::path& exe) {
  try {
    find_data_dir(env, exe);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DataDir, BesideTheBinary) {
  const Prefix p(true);
  EXPECT_EQ(find_data_dir(nullptr, p.exe()), p.data());
  EXPECT_EQ(find_data_dir("", p.exe()), p.data()) << "an empty POURLAB_DATA counts as unset";
}

TEST(DataDir, PourlabDataComesFirst) {
  const Prefix installed(true);
  const Prefix other(true);
  EXPECT_EQ(find_data_dir(other.data().c_str(), installed.exe()), other.data());
}

TEST(DataDir, MissingFolderNamesWhereItLookedAndPourlabData) {
  const Prefix p(false);
  const std::string m = message_of(nullptr, p.exe());
  ASSERT_FALSE(m.empty()) << "a prefix without share/pourlab/scripts must be refused";
  EXPECT_NE(m.find(p.data().string()), std::string::npos) << m;
  EXPECT_NE(m.find("POURLAB_DATA"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
}

TEST(DataDir, PourlabDataWithoutScriptsIsRefusedNotSkipped) {
  const Prefix installed(true);
  const Prefix empty(false);
  const std::string m = message_of(empty.root().c_str(), installed.exe());
  ASSERT_FALSE(m.empty()) << "a wrong POURLAB_DATA must not fall back to the installed data";
  EXPECT_NE(m.find("POURLAB_DATA"), std::string::npos) << m;
  EXPECT_NE(m.find(empty.root().string()), std::string::npos) << m;
}

TEST(DataDir, TheBuildTreeMirrorsTheInstalledLayout) {
  if (std::getenv("POURLAB_DATA") != nullptr) GTEST_SKIP() << "POURLAB_DATA is set";
  EXPECT_TRUE(fs::equivalent(data_dir() / "scripts", fs::path(POURLAB_SOURCE_ROOT) / "scripts"));
  EXPECT_TRUE(fs::equivalent(data_dir() / "assets", fs::path(POURLAB_SOURCE_ROOT) / "assets"));
}

TEST(DataDir, ABareNameIsAShippedExercise) {
  if (std::getenv("POURLAB_DATA") != nullptr) GTEST_SKIP() << "POURLAB_DATA is set";
  EXPECT_TRUE(fs::equivalent(resolve_task("catch"), fs::path(POURLAB_SOURCE_ROOT) / "scripts" / "tasks" / "catch.lua"));
  // Not a shipped name, a path, or a file name: as given, so its error reads as before.
  EXPECT_EQ(resolve_task("no_such_exercise"), fs::path("no_such_exercise"));
  EXPECT_EQ(resolve_task("elsewhere/catch"), fs::path("elsewhere/catch"));
  EXPECT_EQ(resolve_task("catch.lua"), fs::path("catch.lua"));
}

}  // namespace
}  // namespace pourlab::task
