// Caught and poured per liquid kind, as a task sees them: vessel:caught(kind),
// vessel:poured(kind) and scene:ledger(kind).caught / .poured add up to the totals, and a
// kind nobody poured reads zero.
#include <gtest/gtest.h>

#include "task/session.hpp"
#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

// Water from one tap and syrup from another into a small cup that overflows onto the floor.
const char* const kTwoKinds = R"(
local task = { title = "kinds", brief = "b", time_limit = 1.5 }
function task.setup(scene)
  scene:settings { floor = -5 }
  scene:add_kind { name = "syrup" }
  scene:add_kind { name = "oil" }
  scene:add_vessel { name = "cup", shape = "cylinder:r=2,h=2", position = { 0, 0, 0 } }
  scene:add_tap { name = "w", position = { -0.5, 6, 0 }, rate = 60, kind = "water" }
  scene:add_tap { name = "s", position = { 0.5, 6, 0 }, rate = 20, kind = "syrup" }
end
function task.score(scene)
  local cup, w, s = scene:vessel("cup"), scene:ledger("water"), scene:ledger("syrup")
  return { score = 50, passed = true, breakdown = {
    { what = "caught", value = cup:caught() },
    { what = "caught water", value = cup:caught("water") },
    { what = "caught syrup", value = cup:caught("syrup") },
    { what = "poured", value = cup:poured() },
    { what = "poured water", value = cup:poured("water") },
    { what = "poured syrup", value = cup:poured("syrup") },
    { what = "ledger water caught", value = w.caught },
    { what = "ledger syrup poured", value = s.poured },
    { what = "oil caught", value = cup:caught("oil") + scene:ledger("oil").poured } } }
end
return task
)";

TEST(KindFlows, PerKindFlowsAddUpToTheTotals) {
  auto s = testing::make_session("kinds", kTwoKinds);
  while (!s->finished()) s->run_steps(2);
  const auto b = s->score().breakdown;
  auto v = [&](int i) { return b.at(static_cast<std::size_t>(i)).value.value(); };
  EXPECT_GT(v(1), 10);  // water caught
  EXPECT_GT(v(2), 3);   // syrup caught
  EXPECT_NEAR(v(0), v(1) + v(2), 1e-9);
  EXPECT_GT(v(3), 1) << "the small cup must overflow for the test to mean anything";
  EXPECT_NEAR(v(3), v(4) + v(5), 1e-9);
  EXPECT_GT(v(5), 0) << "a mix pours both kinds";
  EXPECT_DOUBLE_EQ(v(6), v(1));  // one vessel: the ledger's caught is the cup's
  EXPECT_DOUBLE_EQ(v(7), v(5));
  EXPECT_EQ(v(8), 0);
}

TEST(KindFlows, BuiltInKindsHaveTheirPhysicsAndAddKindSetsIt) {
  auto s = testing::make_session("physics", R"(
local task = { title = "physics", brief = "b", time_limit = 0.1 }
function task.setup(scene)
  scene:add_kind { name = "glycerol", viscosity = 1412, density = 1.261 }
  scene:add_kind { name = "honey" }
  scene:add_vessel { name = "cup", shape = "cylinder:r=2,h=2", position = { 0, 0, 0 }, contents = { oil = 1 } }
end
function task.score(scene) return { score = 0, passed = true, breakdown = {} } end
return task
)");
  const auto& kinds = s->world().kinds();
  const auto find = [&](const std::string& name) {
    for (const auto& k : kinds)
      if (k.name == name) return k;
    ADD_FAILURE() << "no kind " << name;
    return liquid::LiquidKind{};
  };
  EXPECT_DOUBLE_EQ(find("glycerol").viscosity, 1412);
  EXPECT_DOUBLE_EQ(find("glycerol").density, 1.261);
  EXPECT_DOUBLE_EQ(find("honey").viscosity, liquid::builtin_kind("honey")->viscosity);
  EXPECT_DOUBLE_EQ(find("oil").density, liquid::builtin_kind("oil")->density);  // named in contents
  EXPECT_DOUBLE_EQ(find("water").viscosity, liquid::LiquidKind{}.viscosity);
}

TEST(KindFlows, AnUnknownKindIsAnErrorNamingIt) {
  const auto e = testing::error_of("unknown_kind", R"(
local task = { title = "k", brief = "b", time_limit = 0.1 }
function task.setup(scene) scene:add_vessel { name = "cup", shape = "cylinder:r=2,h=2", position = { 0, 0, 0 } } end
function task.score(scene)
  return { score = scene:vessel("cup"):poured("lemonade"), passed = true, breakdown = {} }
end
return task
)");
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("unknown_kind.lua:5:"), std::string::npos) << *e;
  EXPECT_NE(e->find("vessel:poured: argument 2 'kind': no liquid kind 'lemonade'"), std::string::npos) << *e;
}

}  // namespace
}  // namespace pourlab::task
