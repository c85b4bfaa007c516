#include "core/file_io.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include "core/errors.hpp"

namespace pourlab {
namespace {

namespace fs = std::filesystem;

class FileIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pourlab_file_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(FileIo, ReadsARegularFileWhole) {
  const fs::path p = dir_ / "a.txt";
  std::ofstream(p) << "hello\nworld";
  EXPECT_EQ(read_file(p, 100, "task file"), "hello\nworld");
  std::ofstream(dir_ / "empty.txt").close();
  EXPECT_EQ(read_file(dir_ / "empty.txt", 100, "task file"), "");
}

TEST_F(FileIo, RefusesWhatIsNotARegularFileWithoutBlocking) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(message_of([&] { read_file(fifo, 100, "mesh"); }).find("is a FIFO, not a regular file"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
  EXPECT_NE(message_of([&] { read_file("/dev/zero", 100, "mesh"); }).find("is a character device"), std::string::npos);
  EXPECT_NE(message_of([&] { read_file(dir_, 100, "mesh"); }).find("is a directory"), std::string::npos);
  EXPECT_NE(message_of([&] { read_file(dir_ / "missing", 100, "mesh"); }).find("cannot open"), std::string::npos);
  EXPECT_NE(message_of([&] { read_file("", 100, "mesh"); }).find("empty path"), std::string::npos);
}

TEST_F(FileIo, RefusesAFileOverItsCapNamingThePath) {
  const fs::path p = dir_ / "big.obj";
  std::ofstream(p) << std::string(1000, 'x');
  const std::string m = message_of([&] { read_file(p, 999, "mesh"); });
  EXPECT_NE(m.find("big.obj"), std::string::npos);
  EXPECT_NE(m.find("over the limit of 999"), std::string::npos);
  EXPECT_EQ(read_file(p, 1000, "mesh").size(), 1000u);
}

TEST_F(FileIo, MessagesQuoteAPathWithANewlineOnOneLine) {
  const std::string m = message_of([&] { read_file(dir_ / "a\nb", 100, "replay"); });
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_NE(m.find("a\\nb"), std::string::npos) << m;
}

TEST_F(FileIo, AtomicWriteCreatesAndReplacesARegularFile) {
  const fs::path p = dir_ / "out.replay";
  write_file_atomically(p, "one", "replay");
  EXPECT_EQ(read_file(p, 100, "replay"), "one");
  write_file_atomically(p, "two", "replay");
  EXPECT_EQ(read_file(p, 100, "replay"), "two");
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().filename(), "out.replay");  // no .tmp left
}

TEST_F(FileIo, AtomicWriteRefusesToReplaceAFifoASymlinkOrADirectory) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(message_of([&] { write_file_atomically(fifo, "x", "replay"); }).find("is a FIFO; refusing"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  const fs::path target = dir_ / "target";
  std::ofstream(target) << "keep";
  const fs::path link = dir_ / "link";
  fs::create_symlink(target, link);
  EXPECT_NE(message_of([&] { write_file_atomically(link, "x", "replay"); }).find("is a symlink"), std::string::npos);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_file(target, 100, "t"), "keep");
  EXPECT_NE(message_of([&] { write_file_atomically(dir_, "x", "replay"); }).find("is a directory"), std::string::npos);
}

TEST_F(FileIo, AFullDeviceIsAWriteErrorAndNullIsWrittenInPlace) {
  EXPECT_NE(message_of([&] {
              AtomicFileWriter w("/dev/full", "trace");
              w.write(std::string(1 << 16, 'x'));
              w.commit();
            }).find("No space left on device"),
            std::string::npos);
  write_file_atomically("/dev/null", "x", "trace");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(FileIo, AFailedWriteIsAWriteErrorARefusedTargetIsNot) {
  // WriteError: the command line exits 1 (a failure); a refused target stays plain bad input (2).
  EXPECT_THROW(write_file_atomically("/dev/full", "x", "trace"), WriteError);
  const fs::path fifo = dir_ / "target.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    write_file_atomically(fifo, "x", "trace");
    ADD_FAILURE() << "a FIFO was written";
  } catch (const WriteError& e) {
    ADD_FAILURE() << "a refused FIFO is a WriteError: " << e.what();
  } catch (const InputError&) {
  }
}

TEST_F(FileIo, AWriterDroppedWithoutCommitLeavesNothing) {
  const fs::path p = dir_ / "half";
  {
    AtomicFileWriter w(p, "report page");
    w.write("partial");
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace pourlab
