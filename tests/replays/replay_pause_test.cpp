// Pauses in the replay (docs/replay-format.md, "Pauses"): `pause SECONDS` lines between
// samples round-trip with their place and length, a file without pauses is byte for byte what
// it was, blocks count pause lines, and a bad pause line is named.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "task/recorder.hpp"
#include "task/replay_file.hpp"
#include "replay_text_edit.hpp"

using namespace pourlab::task;

namespace {

ReplayHeader header() { return test::header("mouse"); }

// `n` steps of a cup moving along x, with the pauses given (before sample at, seconds).
Replay moving(long n, std::vector<ReplayPause> pauses = {}) {
  Recorder rec(header());
  std::size_t p = 0;
  for (long i = 0; i < n; ++i) {
    for (; p < pauses.size() && pauses[p].at_sample == i; ++p) rec.record_pause(pauses[p].seconds);
    pourlab::geometry::Pose pose;
    pose.position = {0.25 * static_cast<double>(i), 10, 0};
    rec.record_step(i, pose);
  }
  for (; p < pauses.size(); ++p) rec.record_pause(pauses[p].seconds);
  return rec.finish(header().result);
}

long lines_starting(const std::string& text, const std::string& prefix) {
  long n = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const auto nl = text.find('\n', pos);
    if (text.compare(pos, prefix.size(), prefix) == 0) ++n;
    pos = nl == std::string::npos ? text.size() : nl + 1;
  }
  return n;
}

TEST(ReplayPause, PausesRoundTripWithTheirPlaceAndLength) {
  const Replay r = moving(600, {{0, 1.5}, {255, 0.25}, {256, 3}, {256, 2.125}, {600, 7.75}});
  const std::string text = encode_replay(r);
  EXPECT_EQ(lines_starting(text, "pause "), 5);
  EXPECT_NE(text.find("\npause 1.5\n"), std::string::npos);
  const Replay back = decode_replay(text, "p.replay");
  ASSERT_EQ(back.pauses.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(back.pauses[i].at_sample, r.pauses[i].at_sample) << i;
    EXPECT_EQ(back.pauses[i].seconds, r.pauses[i].seconds) << i;
  }
  ASSERT_EQ(back.samples.size(), 600u);
  EXPECT_EQ(back.samples[599].pose.position.x(), 0.25 * 599);
  EXPECT_EQ(encode_replay(back), text) << "re-encoding what was read gives the same bytes";
}

TEST(ReplayPause, WithoutPausesTheFileIsWhatItWas) {
  const Replay r = moving(300);
  const std::string text = encode_replay(r);
  EXPECT_EQ(lines_starting(text, "pause "), 0);
  // 300 samples: one check after 256 and one after the last (and the header's): 3 in all.
  EXPECT_EQ(lines_starting(text, "check "), 3);
  EXPECT_NE(text.find("\ncheck 256 "), std::string::npos);
  EXPECT_TRUE(decode_replay(text, "p.replay").pauses.empty());
}

TEST(ReplayPause, BlocksCountPauseLinesSoNoBlockIsTooLong) {
  std::vector<ReplayPause> many;
  for (long i = 0; i < 300; ++i) many.push_back({i, 0.5});
  const Replay r = moving(300, many);
  const std::string text = encode_replay(r);  // 600 lines: three blocks of at most 256
  EXPECT_EQ(lines_starting(text, "check "), 4);
  const Replay back = decode_replay(text, "p.replay");
  EXPECT_EQ(back.pauses.size(), 300u);
  EXPECT_EQ(back.steps(), 300);
}

TEST(ReplayPause, ARecorderIgnoresAPauseOfNoTime) {
  Recorder rec(header());
  rec.record_pause(0);
  rec.record_pause(-1);
  EXPECT_TRUE(rec.finish({}).pauses.empty());
}

TEST(ReplayPause, ABadPauseLineIsNamed) {
  // A pause the reader refuses, its checksum made right again so the line itself is judged.
  for (const std::string bad : {"pause -1", "pause 0", "pause x", "pause ", "pause inf", "pause 1e999"}) {
    const std::string text = encode_replay(moving(3, {{1, 1.25}}));
    const std::string m = test::decode_error(test::with_line_replaced(text, "pause 1.25", bad), "p.replay");
    EXPECT_NE(m.find("p.replay"), std::string::npos) << bad << ": " << m;
    EXPECT_NE(m.find("line 5"), std::string::npos) << m;
    EXPECT_NE(m.find("a pause must last a positive number of seconds"), std::string::npos) << m;
  }
}

TEST(ReplayPause, EncodingRefusesAPauseAfterTheLastSampleOrOfNoTime) {
  Replay r = moving(3);
  r.pauses = {{4, 1}};
  EXPECT_THROW(encode_replay(r), std::invalid_argument);
  r.pauses = {{1, 0}};
  EXPECT_THROW(encode_replay(r), std::invalid_argument);
}

}  // namespace
