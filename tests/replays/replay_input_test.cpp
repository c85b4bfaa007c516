// The replay:FILE input and the recorder: what is recorded is handed back in order, with
// lost samples in place, and the end of a replay holds the last pose.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "core/errors.hpp"
#include "task/input_replay.hpp"
#include "task/recorder.hpp"

using namespace pourlab::task;
using pourlab::geometry::Pose;

namespace {

Pose pose_at(double x) {
  Pose p;
  p.position = {x, 2 * x, -x};
  p.orientation = {0.01 * x, 0.02 * x, 0.0};
  return p;
}

ReplayHeader header() {
  ReplayHeader h;
  h.engine = "test";
  h.task_file = "t.lua";
  h.input = "demo";
  h.dt = 0.01;
  return h;
}

}  // namespace

TEST(Recorder, RecordsStepsAndGapsInOrder) {
  Recorder rec(header());
  rec.record_step(0, pose_at(1));
  rec.record_lost("tracker lost");
  rec.record_step(1, pose_at(2));
  const Replay r = rec.finish({{"score", 5}});
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_TRUE(r.samples[0].valid);
  EXPECT_FALSE(r.samples[1].valid);
  EXPECT_EQ(r.samples[1].message, "tracker lost");
  EXPECT_EQ(r.samples[2].pose.position.x(), 2.0);
  EXPECT_EQ(r.steps(), 2);
  EXPECT_EQ(r.header.result["score"], 5);
}

TEST(Recorder, RefusesASkippedOrRepeatedStep) {
  Recorder rec(header());
  rec.record_step(0, pose_at(1));
  EXPECT_THROW(rec.record_step(0, pose_at(1)), std::logic_error);
  EXPECT_THROW(rec.record_step(2, pose_at(1)), std::logic_error);
  EXPECT_EQ(rec.steps(), 1);
}

TEST(ReplayInput, HandsBackWhatWasRecorded) {
  const auto dir = std::filesystem::temp_directory_path() / "pourlab_replay_input_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "r.replay").string();
  Recorder rec(header());
  for (long i = 0; i < 300; ++i) {
    if (i == 100) rec.record_lost("gone");
    rec.record_step(i, pose_at(0.1 * static_cast<double>(i)));
  }
  rec.save(path, {{"score", 1}});

  auto input = ReplayInput::open(path);
  EXPECT_EQ(input->name(), "replay:" + path);
  EXPECT_EQ(input->size(), 301);
  const Pose current = pose_at(-7);
  for (long i = 0; i < 300; ++i) {
    if (i == 100) {
      const auto lost = input->sample(0, current);
      EXPECT_FALSE(lost.valid);
      EXPECT_EQ(lost.message, "gone");
    }
    const auto s = input->sample(static_cast<double>(i) * 0.01, current);
    ASSERT_TRUE(s.valid);
    ASSERT_EQ(s.pose.position.x(), pose_at(0.1 * static_cast<double>(i)).position.x()) << i;
    ASSERT_EQ(s.pose.orientation.phi, pose_at(0.1 * static_cast<double>(i)).orientation.phi) << i;
  }
  EXPECT_TRUE(input->finished());
  // Past the end: hold the last pose, say so, never go invalid (which would pause forever).
  const auto after = input->sample(99, current);
  EXPECT_TRUE(after.valid);
  EXPECT_EQ(after.pose.position.x(), pose_at(0.1 * 299).position.x());
  EXPECT_EQ(after.message, "the replay has ended");
  std::filesystem::remove_all(dir);
}

TEST(ReplayInput, EmptyReplayHoldsTheCurrentPose) {
  ReplayInput input({}, "empty.replay");
  const auto s = input.sample(0, pose_at(3));
  EXPECT_TRUE(s.valid);
  EXPECT_EQ(s.pose.position.x(), 3.0);
}

TEST(ReplayInput, BadFileIsAnInputError) {
  EXPECT_THROW(ReplayInput::open("/nonexistent.replay"), pourlab::InputError);
}
