// Touch (docs/rendering.md, "Touch"): the rumble decided from streams of the held vessel's
// flows -- made-up ones with known answers, and the flows of real exercises played by their
// demos -- and the session's seam, which sends only for a gamepad and never with --no-rumble.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/session_touch.hpp"
#include "app/touch_plan.hpp"
#include "task/recorder.hpp"
#include "task/replay_file.hpp"
#include "task/replay_outcome.hpp"
#include "task/replay_session.hpp"
#include "task/session.hpp"
#include "task/session_result.hpp"

namespace pourlab::app {
namespace {

namespace fs = std::filesystem;

constexpr double kFrame = 1.0 / 60;

// Feeds `frames` frames of steady rates (cc/s) after `from`; returns every command.
std::vector<Rumble> feed(TouchPlanner& p, TouchFlow& f, int frames, double catch_cc_s, double pour_cc_s) {
  std::vector<Rumble> out;
  for (int i = 0; i < frames; ++i) {
    f.time += kFrame;
    f.caught_cc += catch_cc_s * kFrame;
    f.poured_cc += pour_cc_s * kFrame;
    if (auto r = p.frame(f)) out.push_back(*r);
  }
  return out;
}

TEST(TouchPlan, ADropIsOnePulseAsStrongAsItsVolume) {
  const TouchParams params;
  for (double cc : {0.5, 2.0, 3.0, 9.0}) {
    TouchPlanner p;
    TouchFlow f;
    p.frame(f);  // the first frame only sets where the flows start
    f.time += kFrame;
    f.caught_cc += cc;
    const auto r = p.frame(f);
    ASSERT_TRUE(r.has_value()) << cc;
    EXPECT_DOUBLE_EQ(r->high, std::clamp(cc / params.full_pulse_cc, params.min_pulse, 1.0)) << cc;
    EXPECT_EQ(r->low, 0);
    EXPECT_EQ(r->ms, params.pulse_ms);
    EXPECT_TRUE(feed(p, f, 30, 0, 0).empty()) << "nothing more after the drop";
    EXPECT_EQ(p.stats().pulses, 1);
    EXPECT_NEAR(p.stats().on_seconds, params.pulse_ms / 1000.0, 1e-12);
  }
}

TEST(TouchPlan, ASteadyStreamTicksAtTheIntervalEachTickItsVolume) {
  const TouchParams params;
  TouchPlanner p;
  TouchFlow f;
  p.frame(f);
  const auto sent = feed(p, f, 120, 12.0, 0);  // 2 s of 12 cc/s
  // One pulse every 0.15 s: every 9th frame at 60 Hz, 14 in 2 s.
  ASSERT_EQ(sent.size(), 14u);
  for (std::size_t i = 1; i < sent.size(); ++i) {
    EXPECT_NEAR(sent[i].high, 9 * kFrame * 12.0 / params.full_pulse_cc, 1e-9) << "each tick: 9 frames' catch";
    EXPECT_EQ(sent[i].low, 0);
  }
  // A heavier stream ticks harder.
  TouchPlanner q;
  TouchFlow g;
  q.frame(g);
  const auto heavier = feed(q, g, 120, 24.0, 0);
  EXPECT_GT(heavier.back().high, sent.back().high);
  EXPECT_EQ(q.stats().pulses, p.stats().pulses);
  EXPECT_LE(q.stats().peak, 1.0);
}

TEST(TouchPlan, PouringIsALowRumbleInProportionAndOneStopAfter) {
  const TouchParams params;
  TouchPlanner p;
  TouchFlow f;
  p.frame(f);
  const auto pouring = feed(p, f, 60, 0, 20.0);
  ASSERT_EQ(pouring.size(), 60u);
  for (const Rumble& r : pouring) {
    EXPECT_NEAR(r.low, params.max_pour * 20.0 / params.full_pour_cc_s, 1e-9);
    EXPECT_EQ(r.high, 0);
    EXPECT_EQ(r.ms, params.pour_ms);
  }
  const auto after = feed(p, f, 30, 0, 0);
  ASSERT_EQ(after.size(), 1u) << "one stop, then silence";
  EXPECT_EQ(after[0].low, 0);
  EXPECT_EQ(after[0].high, 0);
  // A flood stays low: the pour never drowns the pulses.
  TouchPlanner q;
  TouchFlow g;
  q.frame(g);
  EXPECT_DOUBLE_EQ(feed(q, g, 10, 0, 500.0).back().low, params.max_pour);
  EXPECT_EQ(p.stats().pulses, 0);
  EXPECT_NEAR(p.stats().on_seconds, 1.0, 1e-9);
  EXPECT_NEAR(p.stats().peak, 0.175, 1e-9);
}

TEST(TouchPlan, APausedFrameSendsNothingAndTheSameStreamTheSameCommands) {
  TouchPlanner p;
  TouchFlow f;
  p.frame(f);
  feed(p, f, 5, 0, 20.0);
  EXPECT_FALSE(p.frame(f).has_value()) << "no time passed: nothing flowed";
  auto stream = [] {
    TouchPlanner a;
    TouchFlow g;
    a.frame(g);
    std::vector<Rumble> all = feed(a, g, 50, 7.0, 0);
    for (const Rumble& r : feed(a, g, 50, 3.0, 15.0)) all.push_back(r);
    return all;
  };
  const auto one = stream(), two = stream();
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].low, two[i].low);
    EXPECT_EQ(one[i].high, two[i].high);
  }
}

// A PoseInput that is the demo under another name, as the gamepad would be.
class Named final : public task::PoseInput {
 public:
  Named(std::unique_ptr<task::PoseInput> inner, std::string name) : inner_(std::move(inner)), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  task::InputSample sample(double t, const geometry::Pose& current) override { return inner_->sample(t, current); }

 private:
  std::unique_ptr<task::PoseInput> inner_;
  std::string name_;
};

struct Played {
  std::vector<Rumble> sent;
  std::optional<nlohmann::json> stats;
  std::string state_hash;
};

// Plays an exercise's demo to its end, a frame (2 steps) at a time, through SessionTouch.
Played play(const std::string& task, const std::string& input_name, bool enabled) {
  task::SessionOptions o;
  o.task = fs::path(POURLAB_SOURCE_ROOT) / "scripts" / "tasks" / (task + ".lua");
  task::Session s(o);
  s.set_input(std::make_unique<Named>(s.demo_input(), input_name));
  Played out;
  SessionTouch touch(
      [&out](const Rumble& r) {
        out.sent.push_back(r);
        return true;
      },
      enabled);
  touch.start();
  while (!s.finished()) {
    s.run_steps(2);
    touch.frame(s);
  }
  out.stats = touch.stats_json();
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(s.world().state_hash()));
  out.state_hash = hash;
  return out;
}

TEST(TouchSession, CatchingTicksAndPouringRumblesFromARealWorld) {
  const Played c = play("catch", "gamepad", true);
  ASSERT_TRUE(c.stats.has_value());
  EXPECT_GT((*c.stats)["pulses"].get<long>(), 10) << "the demo catches three pours";
  EXPECT_GT((*c.stats)["peak"].get<double>(), 0.2);
  EXPECT_LE((*c.stats)["peak"].get<double>(), 1.0);
  const Played pour = play("pour_to_mark", "gamepad", true);
  bool rumbled_low = false;
  for (const Rumble& r : pour.sent) rumbled_low = rumbled_low || r.low > 0;
  EXPECT_TRUE(rumbled_low) << "pour_to_mark's demo pours from the held jug";
  // Rumble reads the world and changes nothing in it.
  EXPECT_EQ(play("catch", "demo", true).state_hash, c.state_hash);
}

TEST(TouchSession, OnlyAGamepadRumblesAndNeverWithNoRumble) {
  const Played demo = play("catch", "demo", true);
  EXPECT_TRUE(demo.sent.empty());
  EXPECT_FALSE(demo.stats.has_value()) << "nothing sent: no touch in the result, which reads as before";
  const Played off = play("catch", "gamepad", false);
  EXPECT_TRUE(off.sent.empty());
  EXPECT_FALSE(off.stats.has_value());
  EXPECT_FALSE(play("catch", "gyro", true).sent.empty());
}

TEST(TouchSession, TheReplaysResultKeepsWhatWasSentAndItsOutcomeIsUnmoved) {
  // What play writes for a gamepad session: the result with "touch". The outcome a replay
  // checks (score, ledger, state hash, ...) is the same with it or without it, and the
  // file keeps it for pourlab replay to report.
  task::SessionOptions o;
  o.task = fs::path(POURLAB_SOURCE_ROOT) / "scripts" / "tasks" / "catch.lua";
  task::Session s(o);
  s.set_input(s.demo_input());
  task::Recorder rec(task::replay_header(s));
  s.set_step_hook([&rec](long step, const task::InputSample& x) { rec.record(step, x); });
  while (!s.finished()) s.run_steps(120);
  const nlohmann::json plain = task::recordable_result(task::session_json(s, s.score(), 0));
  nlohmann::json with = plain;
  TouchStats stats;
  stats.pulses = 14;
  stats.commands = 20;
  stats.on_seconds = 2.345;
  stats.peak = 0.6125;
  with["touch"] = touch_json(stats);
  const task::Replay back = task::decode_replay(task::encode_replay(rec.finish(with)), "mem.replay");
  ASSERT_TRUE(back.header.result.contains("touch"));
  EXPECT_EQ(back.header.result["touch"]["pulses"], 14);
  EXPECT_DOUBLE_EQ(back.header.result["touch"]["on_s"].get<double>(), 2.345);
  EXPECT_DOUBLE_EQ(back.header.result["touch"]["peak"].get<double>(), 0.613);
  EXPECT_TRUE(task::outcome_differences(back.header.result, plain).empty());
  EXPECT_TRUE(task::outcome_differences(plain, back.header.result).empty());
}

}  // namespace
}  // namespace pourlab::app
