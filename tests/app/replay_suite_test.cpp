// The replay suite both ways (issue 23, finding 9): every tests/replays/TASK/CASE.replay must
// reproduce its own stored result under plain `pourlab replay` (exit 0, "matches"), and give
// CASE.expected.json with --task scripts/tasks/TASK.lua --expected (what ctest's replay.*
// entries run) -- the same state hash both ways. tools/rebless keeps both true.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace pourlab {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> suite() {
  std::vector<std::string> out;
  for (const auto& task : fs::directory_iterator(fs::path(POURLAB_SOURCE_ROOT) / "tests" / "replays")) {
    if (!task.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(task.path()))
      if (f.path().extension() == ".replay") out.push_back(task.path().filename().string() + "/" + f.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class ReplaySuite : public ::testing::TestWithParam<std::string> {};

TEST_P(ReplaySuite, ReproducesItselfAndItsExpectedResult) {
  const std::string name = GetParam();
  const std::string task = name.substr(0, name.find('/'));
  const fs::path base = fs::path(POURLAB_SOURCE_ROOT) / "tests" / "replays" / name;
  const std::string replay = base.string() + ".replay";

  const auto plain = testing::run_pourlab({"replay", replay, "--json"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err << plain.out.substr(0, 2000);
  const auto p = nlohmann::json::parse(plain.out);
  EXPECT_TRUE(p["matches"].get<bool>()) << p["differences"];

  const auto vs = testing::run_pourlab({"replay", replay, "--task",
                                        std::string(POURLAB_SOURCE_ROOT) + "/scripts/tasks/" + task + ".lua", "--expected",
                                        base.string() + ".expected.json", "--json"});
  ASSERT_EQ(vs.exit_code, 0) << vs.err;
  const auto e = nlohmann::json::parse(vs.out);
  EXPECT_TRUE(e["expected"]["matches"].get<bool>()) << e["expected"]["differences"];
  EXPECT_EQ(p["state_hash"], e["state_hash"]);
}

INSTANTIATE_TEST_SUITE_P(Recorded, ReplaySuite, ::testing::ValuesIn(suite()), [](const ::testing::TestParamInfo<std::string>& param_info) {
  std::string n = param_info.param;
  std::replace(n.begin(), n.end(), '/', '_');
  return n;
});

}  // namespace
}  // namespace pourlab
