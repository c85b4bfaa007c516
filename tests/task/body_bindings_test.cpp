// Flowing bodies in a task script (issue 19; docs/flow.md, scripts/README.md): scene:add_body
// builds a channel with a spring, a crest and a brink, and a body's queries -- depth,
// surface, velocity, kind fractions, volume -- read what the world has; a spring switched by
// the script stops; a bad field is named at the script's line.
#include <gtest/gtest.h>

#include "task/session.hpp"
#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

const char* const kChannel = R"(
local task = { title = "channel", brief = "b", time_limit = 3 }
function task.setup(scene)
  scene:add_kind { name = "dye" }
  scene:add_body { name = "river", shape = "channel", origin = { 0, 0, 0 }, grid = { 100, 4 }, cell = 1,
                   crest = { 2, 50, 70 },
                   contents = { { region = { 0, 100, 0, 4 }, level = 2 } },
                   inflows = { { name = "spring", region = { 0, 3, 0, 4 }, rate = 400 },
                               { name = "dye", region = { 0, 3, 0, 4 }, rate = 50, kind = "dye" } },
                   outflows = { "x_max" } }
end
function task.update(scene, dt)
  if scene:time() > 1 then scene:body("river"):set_inflow("dye", 0) end
end
function task.score(scene)
  local river = scene:body("river")
  local u, w = river:velocity(30.5, 2.5)
  local f = river:fractions(30.5, 2.5)
  return { score = 50, passed = true, breakdown = {
    { what = "depth", value = river:depth(30.5, 2.5) },
    { what = "surface", value = river:surface(30.5, 2.5) },
    { what = "u", value = u },
    { what = "w", value = w },
    { what = "water", value = f.water or 0 },
    { what = "dye", value = f.dye or 0 },
    { what = "dye volume", value = river:volume("dye") },
    { what = "outside", value = river:depth(500, 2) },
    { what = "ledger in bodies", value = scene:ledger().in_bodies or -1 } } }
end
return task
)";

TEST(BodyBindings, AChannelBuiltInLuaRunsAndAnswersItsQueries) {
  auto s = testing::make_session("channel", kChannel);
  while (!s->finished()) s->run_steps(2);
  const auto b = s->score().breakdown;
  auto v = [&](int i) { return b.at(static_cast<std::size_t>(i)).value.value(); };
  EXPECT_GT(v(0), 2.0);  // deeper than the start, fed by the spring
  EXPECT_NEAR(v(1), v(0), 1e-9);  // flat bed at x = 30: the surface is the depth over y = 0
  EXPECT_GT(v(2), 1.0);  // runs along +x
  EXPECT_NEAR(v(3), 0.0, 1e-6);
  EXPECT_NEAR(v(4) + v(5), 1.0, 1e-9);
  EXPECT_GT(v(5), 0.0);  // the dye got here
  EXPECT_LT(v(6), 50.0 + 1e-6);  // switched off after 1 s: at most 1 s of 50 cc/s
  EXPECT_GT(v(6), 0.0);
  EXPECT_EQ(v(7), 0.0);
  EXPECT_GT(v(8), 400.0);  // scene:ledger() has the body's column
}

TEST(BodyBindings, BadFieldsAreNamedAtTheScriptsLine) {
  const auto source = [](const std::string& call) {
    return "local task = { title = 't', brief = 'b', time_limit = 1 }\n"
           "function task.setup(scene)\n"
           "  " + call + "\n"
           "end\n"
           "function task.score(scene) return { score = 0, passed = false } end\n"
           "return task\n";
  };
  const std::pair<const char*, const char*> cases[] = {
      {"scene:add_body { name = 'b' }", "field 'grid' is missing"},
      {"scene:add_body { name = 'b', grid = { 0, 4 } }", "field 'grid' needs two whole numbers"},
      {"scene:add_body { name = 'b', grid = { 4, 4 }, shape = 'lake' }", "field 'shape' must be one of"},
      {"scene:add_body { name = 'b', grid = { 4, 4 }, outflows = { 'up' } }", "x_min, x_max, z_min, z_max"},
      {"scene:add_body { name = 'b', grid = { 4, 4 }, contents = { { level = 1 } } }", "field 'region' is missing"},
      {"scene:add_body { name = 'b', grid = { 4, 4 }, contents = { { region = { 0, 4, 0, 4 }, level = -1 } } }", "level must be"},
      {"scene:add_body { name = 'b', grid = { 4, 4 }, gird = 1 }", "unknown field 'gird'"},
      {"scene:body('nope')", "no body named 'nope'"},
  };
  for (const auto& [call, expected] : cases) {
    const auto e = testing::error_of("bad_body", source(call), 0.05);
    ASSERT_TRUE(e.has_value()) << call;
    EXPECT_NE(e->find("bad_body.lua:3:"), std::string::npos) << *e;
    EXPECT_NE(e->find(expected), std::string::npos) << call << " -> " << *e;
  }
}

}  // namespace
}  // namespace pourlab::task
