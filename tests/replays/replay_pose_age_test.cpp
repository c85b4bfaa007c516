// Pose ages in the replay (docs/replay-format.md, "Pose ages"): `age MS` lines after a
// frame's samples round-trip with their place and value beside pauses, a file without them
// is byte for byte what it was, a bad age line is named, and the summary's figures are the
// nearest-rank ones.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "task/recorder.hpp"
#include "task/replay_file.hpp"
#include "replay_text_edit.hpp"

using namespace pourlab::task;

namespace {

ReplayHeader header() { return test::header("opentrack:4242"); }

// `n` steps of a cup moving along x, two a frame, each frame's age 5 + frame / 4 ms; a
// pause of 1.5 s after frame 3.
Recorder session(long n, bool ages) {
  Recorder rec(header());
  for (long i = 0; i < n; ++i) {
    pourlab::geometry::Pose pose;
    pose.position = {0.25 * static_cast<double>(i), 10, 0};
    rec.record_step(i, pose);
    if (i % 2 == 1) {
      if (ages) rec.record_pose_age(5 + static_cast<double>(i / 2) / 4);
      if (i / 2 == 3) rec.record_pause(1.5);
    }
  }
  return rec;
}

TEST(ReplayPoseAge, AgesRoundTripWithTheirPlaceBesideAPause) {
  const Replay r = session(600, true).finish(header().result);
  ASSERT_EQ(r.pose_ages.size(), 300u);
  const std::string text = encode_replay(r);
  // The frame's age after its two samples, before the pause that starts after it.
  EXPECT_NE(text.find("age 5.75\npause 1.5\n"), std::string::npos);
  const Replay back = decode_replay(text, "a.replay");
  ASSERT_EQ(back.pose_ages.size(), r.pose_ages.size());
  for (std::size_t i = 0; i < r.pose_ages.size(); ++i) {
    EXPECT_EQ(back.pose_ages[i].at_sample, static_cast<long>(2 * i + 2)) << i;
    EXPECT_EQ(back.pose_ages[i].ms, r.pose_ages[i].ms) << i;
  }
  ASSERT_EQ(back.pauses.size(), 1u);
  EXPECT_EQ(back.pauses[0].at_sample, 8);
  EXPECT_EQ(back.samples.size(), 600u);
  EXPECT_EQ(encode_replay(back), text);  // read and written again, the same bytes
}

TEST(ReplayPoseAge, WithoutAgesTheFileIsWhatItWas) {
  const std::string with = encode_replay(session(40, true).finish(header().result));
  const std::string without = encode_replay(session(40, false).finish(header().result));
  EXPECT_EQ(without.find("\nage "), std::string::npos);
  EXPECT_TRUE(decode_replay(without, "b.replay").pose_ages.empty());
  Replay r = decode_replay(with, "a.replay");
  r.pose_ages.clear();
  EXPECT_EQ(encode_replay(r), without);
}

TEST(ReplayPoseAge, ARecorderIgnoresAnAgeThatIsNoTime) {
  Recorder rec(header());
  rec.record_pose_age(-1);
  rec.record_pose_age(std::numeric_limits<double>::quiet_NaN());
  rec.record_pose_age(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(rec.finish({}).pose_ages.empty());
  Replay r = session(4, false).finish(header().result);
  r.pose_ages = {{2, -3}};
  EXPECT_THROW(encode_replay(r), std::invalid_argument);
  r.pose_ages = {{9, 3}};  // after the last sample
  EXPECT_THROW(encode_replay(r), std::invalid_argument);
}

TEST(ReplayPoseAge, ABadAgeLineIsNamed) {
  const std::string good = encode_replay(session(6, true).finish(header().result));
  for (const std::string bad : {"age -1", "age x", "age ", "age inf", "age 1e999", "age nan", "age 5 ms"}) {
    const std::string m = test::decode_error(test::with_line_replaced(good, "age 5.25", bad), "a.replay");
    EXPECT_NE(m.find("a.replay"), std::string::npos) << bad << ": " << m;
    EXPECT_NE(m.find("line 9"), std::string::npos) << m;
    EXPECT_NE(m.find("a pose age must be a number of milliseconds"), std::string::npos) << m;
  }
}

TEST(ReplayPoseAge, TheSummaryIsTheNearestRank) {
  EXPECT_EQ(summarize_pose_ages({}).frames, 0u);
  std::vector<ReplayPoseAge> ages;
  for (int i = 100; i >= 1; --i) ages.push_back({0, static_cast<double>(i)});  // 1 .. 100 ms, any order
  const PoseAgeSummary s = summarize_pose_ages(ages);
  EXPECT_EQ(s.frames, 100u);
  EXPECT_EQ(s.median, 50);
  EXPECT_EQ(s.p95, 95);
  EXPECT_EQ(s.max, 100);
  const PoseAgeSummary one = summarize_pose_ages({{3, 7.5}});
  EXPECT_EQ(one.median, 7.5);
  EXPECT_EQ(one.p95, 7.5);
  EXPECT_EQ(one.max, 7.5);
}

}  // namespace
