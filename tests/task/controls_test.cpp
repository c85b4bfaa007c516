// A task's controls beyond the pose (scene:control, scene:pressed), vessel:move_to and the
// hand-over of scene:hold: declared strictly, given by the demo, recorded in the replay and
// replayed bit for bit, moved smoothly, re-anchored without a jump.
#include <gtest/gtest.h>

#include <cmath>

#include "task/input_replay.hpp"
#include "task/recorder.hpp"
#include "task/replay_file.hpp"
#include "task/replay_session.hpp"
#include "task/session.hpp"
#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

// The valve sets the tap's rate; the drop button counts the steps it is down.
const char* kValve = R"(
local task = { title = "t", brief = "b", time_limit = 1, controls = { valve = "analog", drop = "button" } }
local opened, presses = 0, 0
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
  scene:add_tap { name = "tap", position = { 0, 20, 0 }, rate = 0 }
end
function task.update(scene, dt)
  local v = scene:control("valve")
  scene:tap("tap"):set_rate(40 * v)
  opened = opened + v * dt
  if scene:pressed("drop") then presses = presses + 1 end
end
function task.score(scene)
  return { score = 0, passed = true, breakdown = {
    { what = "opened", value = opened }, { what = "presses", value = presses },
    { what = "caught", value = scene:vessel("cup"):volume() } } }
end
function task.demo(scene, t)
  return { x = 0, y = 0, z = 0, controls = { valve = t < 0.5 and t or 0, drop = t > 0.25 and t <= 0.5 } }
end
return task
)";

TEST(Controls, TheDemoSetsThemAndTheTaskReadsThem) {
  auto s = testing::make_session("valve", kValve);
  ASSERT_EQ(s->controls().size(), 2u);
  EXPECT_EQ(s->controls()[0].name, "drop");  // sorted by name: the replay's column order
  EXPECT_TRUE(s->controls()[0].button);
  EXPECT_EQ(s->controls()[1].name, "valve");
  while (!s->finished()) s->run_steps(12);
  const auto score = s->score();
  // The integral of t over [0, 0.5) in steps of 1/120, and the 30 steps in (0.25, 0.5].
  EXPECT_NEAR(score.breakdown[0].value.value(), 0.125, 0.01);
  EXPECT_EQ(score.breakdown[1].value.value(), 30);
  EXPECT_GT(score.breakdown[2].value.value(), 0.5);  // the opened valve poured into the cup
}

TEST(Controls, RecordedWithThePoseTheyReplayBitForBit) {
  auto s = testing::make_session("valve_rec", kValve);
  Recorder rec(replay_header(*s));
  s->set_step_hook([&](long step, const InputSample& sample) { rec.record(step, sample); });
  while (!s->finished()) s->run_steps(12);
  const auto played = s->score();
  const std::uint64_t hash = s->world().state_hash();
  const std::string text = encode_replay(rec.finish({{"score", played.score}}));
  EXPECT_NE(text.find(R"("controls":[{"name":"drop","kind":"button"},{"name":"valve","kind":"analog"}])"),
            std::string::npos);
  const Replay back = decode_replay(text, "valve.replay");
  ASSERT_EQ(back.header.controls.size(), 2u);
  // Each sample line carries the pose then drop and valve: 8 tokens.
  const auto line = text.substr(text.find("check 0"));
  const auto first = line.substr(line.find('\n') + 1, line.find('\n', line.find('\n') + 1) - line.find('\n') - 1);
  EXPECT_EQ(std::count(first.begin(), first.end(), ' '), 7) << first;

  SessionOptions o;
  o.task = s->task_path();
  o.scripts_dir = testing::scripts_dir();
  Session again(o);
  again.set_input(std::make_unique<ReplayInput>(back.samples, "valve.replay", back.header.controls));
  while (!again.finished()) again.run_steps(12);
  const auto replayed = again.score();
  EXPECT_EQ(again.world().state_hash(), hash);
  EXPECT_EQ(replayed.breakdown[0].value.value(), played.breakdown[0].value.value());
  EXPECT_EQ(replayed.breakdown[1].value.value(), 30);
}

TEST(Controls, AReplayWithoutThemReadsThemAsZero) {
  auto s = testing::make_session("valve_old", kValve);
  std::vector<InputSample> samples(120);  // a recording made before the task had controls
  s->set_input(std::make_unique<ReplayInput>(samples, "old.replay"));
  while (!s->finished()) s->run_steps(12);
  const auto score = s->score();
  EXPECT_EQ(score.breakdown[0].value.value(), 0);
  EXPECT_EQ(score.breakdown[1].value.value(), 0);
}

std::string with_controls(const std::string& declaration, const std::string& update = "") {
  return "local task = { title = 't', brief = 'b', time_limit = 1, controls = " + declaration + R"( }
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
end
function task.update(scene, dt) )" + update + R"( end
function task.score(scene) return { score = 0, passed = true } end
return task
)";
}

TEST(Controls, TheDeclarationIsStrict) {
  auto e = testing::error_of("c1", with_controls("{ valve = 'analogue' }"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("control 'valve' must be \"analog\" (0..1) or \"button\" (did you mean 'analog'?)"), std::string::npos) << *e;
  e = testing::error_of("c2", with_controls("{ 'valve' }"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("a control's name must be a word"), std::string::npos) << *e;
  e = testing::error_of("c3", with_controls("{ a = 'analog', b = 'analog', c = 'analog' }"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("at most 2 analog controls and 3 buttons"), std::string::npos) << *e;
  e = testing::error_of("c4", with_controls("'valve'"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("'controls' in the task table must be a table"), std::string::npos) << *e;
  EXPECT_FALSE(testing::error_of("c5", with_controls("{ valve = 'analog', drop = 'button' }")));
}

TEST(Controls, ReadingOneTheTaskDidNotDeclareNamesTheDeclaredOnes) {
  auto e = testing::error_of("r1", with_controls("{ valve = 'analog' }", "scene:control('vlave')"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("scene:control: no control named 'vlave' (did you mean 'valve'?); the task's controls are: valve"),
            std::string::npos) << *e;
  e = testing::error_of("r2", with_controls("{ valve = 'analog' }", "scene:pressed('valve')"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("control 'valve' is analog: read it with scene:control"), std::string::npos) << *e;
  e = testing::error_of("r3", with_controls("{}", "scene:control('valve')"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("(none: declare them in the task table"), std::string::npos) << *e;
}

TEST(Controls, ADemoSettingAnUndeclaredOrBadControlFails) {
  const std::string base = with_controls("{ valve = 'analog', drop = 'button' }");
  auto demo = [&](const std::string& controls) {
    std::string src = base;
    src.insert(src.rfind("return task"), "function task.demo(scene, t) return { x = 0, y = 0, z = 0, controls = " +
                                             controls + " } end\n");
    return testing::error_of("d", src);
  };
  auto e = demo("{ valv = 0.5 }");
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("names 'valv', which the task does not declare (did you mean 'valve'?)"), std::string::npos) << *e;
  e = demo("{ valve = 1.5 }");
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("control 'valve' is analog: a number in 0..1"), std::string::npos) << *e;
  e = demo("{ drop = 1 }");
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("control 'drop' is a button: true or false"), std::string::npos) << *e;
  EXPECT_FALSE(demo("{ valve = 0.5, drop = true }"));
}

// --- vessel:move_to ------------------------------------------------------------------------

const char* kMover = R"(
local task = { title = "t", brief = "b", time_limit = 2 }
local ys, moving = {}, {}
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
  local jar = scene:add_vessel { name = "jar", shape = "cylinder:r=3,h=8", position = { 20, 0, 0 } }
  jar:move_to({ y = 10, theta = 30 }, 1)
end
function task.update(scene, dt)
  local jar = scene:vessel("jar")
  local _, y = jar:position()
  ys[#ys + 1] = y
  moving[#moving + 1] = jar:is_moving()
end
function task.score(scene)
  local jar = scene:vessel("jar")
  local x, y = jar:position()
  local fastest = 0
  for i = 2, #ys do fastest = math.max(fastest, (ys[i] - ys[i - 1]) * 120) end
  return { score = 0, passed = true, breakdown = {
    { what = "x", value = x }, { what = "y", value = y }, { what = "tilt", value = jar:tilt() },
    { what = "y at 0.5 s", value = ys[60] }, { what = "first step", value = ys[1] },
    { what = "fastest", value = fastest },
    { what = "moving at 0.5 s", note = tostring(moving[60]) }, { what = "moving at 1.5 s", note = tostring(moving[180]) } } }
end
return task
)";

TEST(MoveTo, MovesAVesselThatIsNotHeldSmoothlyToThePose) {
  auto s = testing::make_session("mover", kMover);
  while (!s->finished()) s->run_steps(12);
  const auto b = s->score().breakdown;
  EXPECT_DOUBLE_EQ(b[0].value.value(), 20);           // x kept
  EXPECT_DOUBLE_EQ(b[1].value.value(), 10);           // there exactly at the end
  EXPECT_NEAR(b[2].value.value(), 30, 1e-9);
  EXPECT_NEAR(b[3].value.value(), 5, 1e-9);           // eased: half way at half time
  EXPECT_LT(b[4].value.value(), 0.01);                // a gentle start, not a jump
  EXPECT_NEAR(b[5].value.value(), 15, 0.1);           // 1.5 x the mean speed at the middle
  EXPECT_EQ(b[6].note, "true");
  EXPECT_EQ(b[7].note, "false");
}

TEST(MoveTo, RefusesAHeldVesselAndBadArguments) {
  auto task_with = [](const std::string& call) {
    return "local task = { title = 't', brief = 'b', time_limit = 1 }\n"
           "function task.setup(scene)\n"
           "  scene:add_vessel { name = 'cup', shape = 'cylinder:r=4,h=10', position = { 0, 0, 0 }, held = true }\n"
           "  scene:add_vessel { name = 'jar', shape = 'cylinder:r=3,h=8', position = { 20, 0, 0 } }\n"
           "  " + call + "\nend\n"
           "function task.score(scene) return { score = 0, passed = true } end\nreturn task\n";
  };
  auto e = testing::error_of("m1", task_with("scene:vessel('cup'):move_to({ y = 5 }, 1)"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("vessel:move_to: 'cup' is held"), std::string::npos) << *e;
  e = testing::error_of("m2", task_with("scene:vessel('jar'):move_to({ y = 5 }, 0)"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("must be more than 0"), std::string::npos) << *e;
  e = testing::error_of("m3", task_with("scene:vessel('jar'):move_to({ yy = 5 }, 1)"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("unknown field 'yy'"), std::string::npos) << *e;
  e = testing::error_of("m4", task_with("scene:vessel('jar'):move_to({ y = 1e6 }, 1)"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("within 1000 cm of the origin"), std::string::npos) << *e;
  e = testing::error_of("m5", task_with("scene:vessel('jar'):move_to({ y = 5 }, 1e9)"));
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("seconds"), std::string::npos) << *e;
  EXPECT_FALSE(testing::error_of("m6", task_with("scene:vessel('jar'):move_to({ y = 5 }, 1)")));
}

// --- scene:hold hands over without a jump ------------------------------------------------------

// An input that remembers re_anchor's pose and otherwise holds the hand still at it.
class HandLike : public PoseInput {
 public:
  std::string name() const override { return "hand"; }
  InputSample sample(double, const geometry::Pose& current) override {
    if (!anchor) anchor = current;
    InputSample s;
    s.pose = *anchor;
    return s;
  }
  void re_anchor(const geometry::Pose& pose) override {
    anchor = pose;
    ++anchors;
  }
  std::optional<geometry::Pose> anchor;
  int anchors = 0;
};

TEST(Hold, TheInputReAnchorsOnTheNewlyHeldVessel) {
  const char* src = R"(
local task = { title = "t", brief = "b", time_limit = 1 }
function task.setup(scene)
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
  scene:add_vessel { name = "jar", shape = "cylinder:r=3,h=8", position = { 24, 0, 0 } }
end
function task.update(scene, dt)
  if scene:time() > 0.5 and scene:held() == scene:vessel("cup") then scene:hold(scene:vessel("jar")) end
end
function task.score(scene)
  local x = scene:vessel("jar"):position()
  return { score = 0, passed = true, breakdown = { { what = "jar x", value = x } } }
end
return task
)";
  auto s = testing::make_session("handover", src);
  auto hand = std::make_unique<HandLike>();
  HandLike& h = *hand;
  s->set_input(std::move(hand));
  while (!s->finished()) s->run_steps(12);
  EXPECT_EQ(h.anchors, 1);
  ASSERT_TRUE(h.anchor);
  EXPECT_EQ(h.anchor->position.x(), 24);
  // Without the re-anchor the hand, still at the cup, would have carried the jar to x = 0.
  EXPECT_EQ(s->score().breakdown[0].value.value(), 24);
}

}  // namespace
}  // namespace pourlab::task
