// The session loop: determinism, the one recording point per step, time limit and
// scene:finish, frames against steps, and that update sees every step.
#include <gtest/gtest.h>

#include "task/session.hpp"
#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

const char* kCounting = R"(
local task = { title = "t", brief = "b", time_limit = 1 }
local updates, finished = 0, nil
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
  scene:add_tap { name = "tap", position = { 0, 20, 0 }, rate = 20, schedule = { { 0.25, 0.5 } } }
end
function task.update(scene, dt) updates = updates + 1 end
function task.on_finished(scene, e) finished = e.reason end
function task.score(scene)
  return { score = 50, passed = true, breakdown = {
    { what = "updates", value = updates, unit = "steps" },
    { what = "finished", note = tostring(finished) },
    { what = "caught", value = scene:vessel("cup"):volume(), unit = "cc" },
    { what = "random", value = math.random(1000000), unit = "" } } }
end
function task.demo(scene, t) return { x = 0.5 * t, y = 0, z = 0, theta = 10 * t } end
return task
)";

TEST(Session, UpdateRunsEveryStepAndTheTimeLimitEnds) {
  auto s = testing::make_session("counting", kCounting);
  int frames = 0;
  while (!s->finished()) {
    s->run_steps(2);
    ++frames;
  }
  EXPECT_EQ(s->finish_reason(), "time");
  EXPECT_EQ(s->steps(), 120);
  EXPECT_EQ(frames, 60);
  const auto score = s->score();
  EXPECT_EQ(score.breakdown[0].value.value(), 120);
  EXPECT_EQ(score.breakdown[1].note, "time");
  // The schedule ran the tap for 0.25 s at 20 cc/s: about 5 cc, all caught by now or in flight.
  EXPECT_GT(score.breakdown[2].value.value(), 3.0);
  EXPECT_LE(score.breakdown[2].value.value(), 5.0 + 1e-6);
}

TEST(Session, EveryStepPassesTheHookOnceInOrder) {
  auto s = testing::make_session("hook", kCounting);
  std::vector<long> steps;
  std::vector<double> xs;
  s->set_step_hook([&](long step, const InputSample& sample) {
    steps.push_back(step);
    xs.push_back(sample.pose.position.x());
  });
  s->run_steps(10);
  ASSERT_EQ(steps.size(), 10u);
  for (long i = 0; i < 10; ++i) EXPECT_EQ(steps[static_cast<std::size_t>(i)], i);
  // The pose of step i is the demo's at the end of that step: t = (i + 1) dt.
  EXPECT_DOUBLE_EQ(xs[0], 0.5 / 120.0);
  EXPECT_DOUBLE_EQ(s->world().vessel(s->world().vessel_id(0)).pose.position.x(), 0.5 * 10 / 120.0);
}

TEST(Session, SameSeedSameResultOtherSeedOtherRandom) {
  auto run = [](std::uint64_t seed) {
    SessionOptions o;
    o.task = testing::write_task("seeded", kCounting);
    o.scripts_dir = testing::scripts_dir();
    o.seed = seed;
    Session s(o);
    s.set_input(s.demo_input());
    while (!s.finished()) s.run_steps(2);
    const auto score = s.score();
    return std::pair{s.world().state_hash(), score.breakdown[3].value.value()};
  };
  const auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.second, c.second);
}

TEST(Session, FrameRateDoesNotChangeTheResult) {
  auto run = [](int per_frame) {
    auto s = testing::make_session("frames", kCounting);
    while (!s->finished()) s->run_steps(per_frame);
    return s->world().state_hash();
  };
  EXPECT_EQ(run(1), run(2));
  EXPECT_EQ(run(2), run(7));
}

TEST(Session, WallClockCatchUpIsCapped) {
  auto s = testing::make_session("hitch", kCounting);
  const int cap = s->world().def().max_catch_up_steps;
  EXPECT_EQ(s->run_for(0.5), cap);  // a half-second hitch is dropped, not owed
  EXPECT_EQ(s->run_for(1.0 / 120.0 + 1e-9), 1);
}

TEST(Session, SceneFinishEndsTheSession) {
  auto s = testing::make_session("finish", R"(
local task = { title = "t", brief = "b", time_limit = 10 }
function task.setup(scene) end
function task.update(scene, dt) if scene:time() >= 0.1 then scene:finish() end end
function task.score(scene) return { score = 100, passed = true } end
return task)");
  while (!s->finished()) s->run_steps(2);
  EXPECT_EQ(s->finish_reason(), "task");
  EXPECT_NEAR(s->time(), 0.1, 0.01);
}

TEST(Session, InvalidSamplesPauseTheWorld) {
  struct Lost : PoseInput {
    int calls = 0;
    std::string name() const override { return "lost"; }
    InputSample sample(double, const geometry::Pose& p) override {
      InputSample s;
      s.pose = p;
      s.valid = (++calls % 2) == 0;
      s.message = "tracker lost";
      return s;
    }
  };
  auto s = testing::make_session("lost", kCounting);
  s->set_input(std::make_unique<Lost>());
  EXPECT_EQ(s->run_steps(10), 5);
  EXPECT_EQ(s->steps(), 5);
}

TEST(Session, EventsReachTheirHandlers) {
  auto s = testing::make_session("events", std::string(R"(
local task = { title = "t", brief = "b", time_limit = 2 }
local seen = {}
function task.setup(scene))") + testing::kBusySetup + R"(
end
for _, name in ipairs { "caught", "poured", "spilled", "overflowed", "dipped" } do
  task["on_" .. name] = function(scene, e)
    assert(e.type == name)
    seen[name] = (seen[name] or 0) + e.volume
  end
end
function task.score(scene)
  local items = {}
  for _, name in ipairs { "caught", "poured", "spilled", "overflowed", "dipped" } do
    items[#items + 1] = { what = name, value = seen[name] and 1 or 0 }
  end
  return { score = 0, passed = false, breakdown = items }
end
return task)");
  while (!s->finished()) s->run_steps(2);
  for (const auto& item : s->score().breakdown) EXPECT_EQ(item.value.value(), 1) << item.what << " never fired";
}

}  // namespace
}  // namespace pourlab::task
