// math.random in a task draws from the world's script stream (World::script_random_bits):
// the same seed gives the same numbers wherever setup draws them, another seed other
// numbers, and the draws never move the liquid.
#include <gtest/gtest.h>

#include <string>

#include "core/random.hpp"
#include "liquid/liquid.hpp"
#include "task/session.hpp"
#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

// `draws` is Lua run at three points: in setup before the world exists, in setup after the
// first vessel, and in every update. The score reports the last draw and a checksum.
std::string task_source(const std::string& draws) {
  return R"(
local sum, last = 0, 0
local function draw() )" + draws + R"( end
local task = { title = "random", brief = "b", time_limit = 0.5 }
function task.setup(scene)
  draw()
  scene:add_vessel { name = "cup", shape = "cylinder:r=4,h=10", position = { 0, 0, 0 }, held = true }
  scene:add_tap { name = "tap", position = { 0, 20, 0 }, rate = 40 }
  draw()
end
function task.update(scene, dt) draw() end
function task.score(scene)
  return { score = 50, passed = true, breakdown = {
    { what = "sum", value = sum }, { what = "last", value = last } } }
end
return task
)";
}

const std::string kDraws = "last = math.random(0) ; sum = (sum + (last % 1000003)) % 1000003";

struct Outcome {
  double sum = 0, last = 0;
  std::uint64_t hash = 0;
};

Outcome play(const std::string& source, std::uint64_t seed) {
  SessionOptions o;
  o.task = testing::write_task("random", source);
  o.scripts_dir = testing::scripts_dir();
  o.seed = seed;
  Session s(o);
  while (!s.finished()) s.run_steps(2);
  const auto score = s.score();
  return {score.breakdown[0].value.value(), score.breakdown[1].value.value(), s.world().state_hash()};
}

TEST(ScriptRandom, SameSeedSameNumbersOtherSeedOthers) {
  const auto a = play(task_source(kDraws), 7);
  const auto b = play(task_source(kDraws), 7);
  const auto c = play(task_source(kDraws), 8);
  EXPECT_EQ(a.sum, b.sum);
  EXPECT_EQ(a.last, b.last);
  EXPECT_NE(a.last, c.last);
}

TEST(ScriptRandom, DrawsAreTheWorldsScriptStreamAcrossTheWorldsBirth) {
  // 1 draw before the world, 1 after the first vessel, 60 updates: 62 draws in all; the
  // last must be the 62nd number of the stream the world seeds from its seed.
  const auto a = play(task_source(kDraws), 11);
  Rng stream(liquid::script_stream_seed(11));
  std::uint64_t expected = 0;
  for (int i = 0; i < 62; ++i) expected = stream.next();
  EXPECT_EQ(a.last, static_cast<double>(static_cast<std::int64_t>(expected)));
}

TEST(ScriptRandom, DrawingNumbersDoesNotMoveTheLiquid) {
  const auto drawing = play(task_source(kDraws), 3);
  const auto quiet = play(task_source("last = 0"), 3);
  EXPECT_EQ(drawing.hash, quiet.hash);
}

}  // namespace
}  // namespace pourlab::task
