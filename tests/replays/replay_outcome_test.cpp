// What a replay must reproduce, and the per-field diff tools/rebless prints.
#include <gtest/gtest.h>

#include "task/replay_outcome.hpp"

using namespace pourlab::task;
using nlohmann::json;

namespace {
json result() {
  return {{"task", "scripts/tasks/catch.lua"}, {"score", 87.5}, {"passed", true},
          {"ledger", {{"caught", 150.5}, {"spilled", 3.0}, {"by_kind", {{"water", {{"spilled", 3.0}}}}}}},
          {"state_hash", "00000000000000aa"}, {"steps", 1680}, {"finished", "time"},
          {"frames", 840}, {"sim_ms_per_step", 0.25}, {"input", "demo"}};
}
}  // namespace

TEST(ReplayOutcome, WallClockAndInputDoNotCount) {
  json other = result();
  other["frames"] = 99;
  other["sim_ms_per_step"] = 9.0;
  other["input"] = "replay:x.replay";
  other["task"] = "elsewhere/catch.lua";
  EXPECT_TRUE(outcome_differences(result(), other).empty());
}

TEST(ReplayOutcome, EveryMovedLeafIsNamedByPath) {
  json other = result();
  other["score"] = 85.25;
  other["ledger"]["by_kind"]["water"]["spilled"] = 4.5;
  other["state_hash"] = "00000000000000bb";
  other["ledger"].erase("caught");
  const auto d = outcome_differences(result(), other);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0], "ledger.by_kind.water.spilled: 3.0 -> 4.5");
  EXPECT_EQ(d[1], "ledger.caught: 150.5 -> (none)");
  EXPECT_EQ(d[2], "score: 87.5 -> 85.25");
  EXPECT_EQ(d[3], "state_hash: \"00000000000000aa\" -> \"00000000000000bb\"");
}

TEST(ReplayOutcome, NumbersCompareByValue) {
  json a = result(), b = result();
  a["score"] = 100;
  b["score"] = 100.0;
  EXPECT_TRUE(outcome_differences(a, b).empty());
}

TEST(ReplayOutcome, RecordableResultDropsTimings) {
  const json r = recordable_result(result());
  EXPECT_FALSE(r.contains("sim_ms_per_step"));
  EXPECT_TRUE(r.contains("frames"));
  EXPECT_EQ(replay_outcome(r).size(), 6u);  // score passed ledger state_hash steps finished
}
