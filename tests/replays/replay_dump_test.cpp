// "Readable by a short script": tools/replay-dump (Python, standard library only) reads a
// replay written by the C++ writer and gets exactly the same doubles.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "task/replay_file.hpp"

using namespace pourlab::task;

TEST(ReplayDump, PythonReaderGetsTheSameDoubles) {
  if (std::system("python3 -c 'pass' >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const auto dir = std::filesystem::temp_directory_path() / "pourlab_replay_dump_test";
  std::filesystem::create_directories(dir);
  const std::string replay = (dir / "a.replay").string(), csv = (dir / "a.csv").string();

  Replay r;
  r.header.engine = "0.1.0";
  r.header.dt = 1.0 / 120.0;
  for (long i = 0; i < 700; ++i) {
    if (i == 300) {
      InputSample lost;
      lost.valid = false;
      lost.message = "lost, \"quoted\"";
      r.samples.push_back(lost);
    }
    const double t = static_cast<double>(i) * r.header.dt;
    InputSample s;
    s.pose.position = {7.0 * std::sin(t), 20.0 - 0.1 * static_cast<double>(i), i < 50 ? 0.0 : -3.5};
    s.pose.orientation = {-1e-300 * static_cast<double>(i), 0.4 * std::cos(3 * t), std::bit_cast<double>(0x8000000000000001ULL)};
    r.samples.push_back(s);
  }
  save_replay(r, replay);
  const std::string cmd = std::string("python3 ") + POURLAB_SOURCE_ROOT + "/tools/replay-dump " + replay + " > " + csv;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,valid,x,y,z,theta,phi,psi,message");
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(n, r.samples.size());
    const auto& s = r.samples[n++];
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    ASSERT_GE(f.size(), 2u) << line;
    ASSERT_EQ(f[1], s.valid ? "1" : "0") << line;
    if (!s.valid) continue;
    const double want[6] = {s.pose.position.x(), s.pose.position.y(), s.pose.position.z(),
                            s.pose.orientation.theta, s.pose.orientation.phi, s.pose.orientation.psi};
    for (int c = 0; c < 6; ++c) {
      double got = 0;
      const auto& cell = f[2 + c];
      std::from_chars(cell.data(), cell.data() + cell.size(), got);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want[c])) << line;
    }
  }
  EXPECT_EQ(n, r.samples.size());
  std::filesystem::remove_all(dir);
}
