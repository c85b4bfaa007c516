// The station's signing key (game/task/signing.hpp): made once, whole, even when several
// first runs make it at once.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "task/signing.hpp"

namespace pourlab::task {
namespace {

namespace fs = std::filesystem;

// Six processes wait on one pipe and, released together, each load or create the key at a
// path that does not exist yet: every one must get the same, complete key (with the key
// created and then written, a loser read it empty and failed).
TEST(SigningKey, FirstRunsAtOnceAllGetTheOneKey) {
  for (int round = 0; round < 5; ++round) {
    const fs::path dir = fs::temp_directory_path() / ("pourlab-key-race-" + std::to_string(::getpid()) + "-" +
                                                      std::to_string(round));
    fs::remove_all(dir);
    const fs::path key = dir / "pourlab" / "signing.key";
    int gate[2];
    ASSERT_EQ(::pipe(gate), 0);
    std::vector<pid_t> kids;
    for (int k = 0; k < 6; ++k) {
      const pid_t p = ::fork();
      ASSERT_GE(p, 0);
      if (p == 0) {
        ::close(gate[1]);
        char c;
        (void)::read(gate[0], &c, 1);  // returns when the parent closes its end
        int code = 0;
        try {
          const SigningKey made = load_or_create_key(key);
          std::ofstream(dir / ("id" + std::to_string(k))) << made.id;
        } catch (...) {
          code = 3;
        }
        ::_exit(code);
      }
      kids.push_back(p);
    }
    ::close(gate[0]);
    ::close(gate[1]);
    for (pid_t p : kids) {
      int status = 0;
      ::waitpid(p, &status, 0);
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "round " << round;
    }
    const auto loaded = load_key(key);
    ASSERT_TRUE(loaded.has_value());
    for (int k = 0; k < 6; ++k) {
      std::ifstream in(dir / ("id" + std::to_string(k)));
      std::string id;
      in >> id;
      EXPECT_EQ(id, loaded->id) << "process " << k << ", round " << round;
    }
    for (const auto& e : fs::directory_iterator(dir / "pourlab"))
      EXPECT_EQ(e.path().filename(), "signing.key") << "left behind: " << e.path();
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace pourlab::task
