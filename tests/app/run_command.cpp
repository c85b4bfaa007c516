#include "run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pourlab::testing {

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::filesystem::path temp_dir() {
  static int n = 0;
  auto d = std::filesystem::temp_directory_path() / ("pourlab_app_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
  std::filesystem::create_directories(d);
  return d;
}
}  // namespace

CommandResult run_pourlab(const std::vector<std::string>& args) {
  const auto dir = temp_dir();
  const auto out = dir / "out", err = dir / "err";
  CommandResult r;
  const auto t0 = std::chrono::steady_clock::now();
  std::fflush(stdout);  // or the child would repeat what the test has buffered
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = POURLAB_BIN;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!freopen(out.c_str(), "w", stdout) || !freopen(err.c_str(), "w", stderr)) _exit(127);
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    // The tests read the game's English words; a developer's LANG=ja_JP.UTF-8 would change them.
    for (const char* v : {"LC_ALL", "LC_MESSAGES", "LANG"}) ::unsetenv(v);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string write_temp_task(const std::string& name, const std::string& source) {
  const auto p = temp_dir() / (name + ".lua");
  std::ofstream(p) << source;
  return p.string();
}

}  // namespace pourlab::testing
