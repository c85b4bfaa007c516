// A bad task file is a ScriptError naming the file and the line: a task that returns
// nothing or the wrong thing, missing fields, unknown handlers, a runtime error in each
// callback, and bad results from score and demo.
#include <gtest/gtest.h>

#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

using testing::error_of;

std::string head(const char* time_limit = "2") {
  return std::string("local task = { title = 't', brief = 'b', time_limit = ") + time_limit + " }\n";
}
const char* kTail = "\nreturn task\n";

void expect_error(const std::string& name, const std::string& source, const std::string& where,
                  const std::string& what, double seconds = 0.5) {
  const auto e = error_of(name, source, seconds);
  ASSERT_TRUE(e.has_value()) << name << ": no error";
  EXPECT_NE(e->find(name + ".lua" + where), std::string::npos) << *e;
  EXPECT_NE(e->find(what), std::string::npos) << *e;
}

TEST(TaskApi, ReturningNothingOrNotATable) {
  expect_error("nothing", "local task = {}\n", ": ", "returned nothing");
  expect_error("number", "return 42\n", ": ", "returned a number");
}

TEST(TaskApi, SyntaxErrorNamesTheLine) {
  expect_error("syntax", "local task = {\n  title = 't',\n  brief = = 'b' }\nreturn task\n", ":3:", "");
}

TEST(TaskApi, MissingOrMistypedFields) {
  expect_error("no_title", "return { brief = 'b', time_limit = 1, setup = function() end, score = function() end }",
               ": ", "'title'");
  expect_error("bad_limit",
               "return { title = 't', brief = 'b', time_limit = -1, setup = function() end, score = function() end }",
               ": ", "time_limit");
  expect_error("no_setup", head() + "function task.score() end" + kTail, ": ", "'setup'");
  expect_error("no_score", head() + "function task.setup() end" + kTail, ": ", "'score'");
  expect_error("update_string", head() + "function task.setup() end function task.score() end task.update = 'x'" + kTail,
               ": ", "'update'");
  expect_error("typo_handler",
               head() + "function task.setup() end function task.score() end function task.on_caugth() end" + kTail,
               ":2:", "unknown event handler 'on_caugth'");
}

const char* kOkScore = "function task.score(scene) return { score = 1, passed = false } end\n";

// Strict task tables (issue 16): a misspelled key is an error with the nearest name, at the
// line of the function when it is one.
TEST(TaskApi, UnknownKeysSuggestTheNearest) {
  expect_error("typo_update", head() + "function task.setup() end\n" + kOkScore + "function task.updat(scene, dt) end" + kTail,
               ":4:", "unknown key 'updat' in the task table (did you mean 'update'?)");
  expect_error("typo_demo", head() + "function task.setup() end\n" + kOkScore + "task.dmeo = function() end" + kTail,
               ":4:", "(did you mean 'demo'?)");
  expect_error("typo_limit", "return { title = 't', brief = 'b', tiem_limit = 3, setup = function() end, "
                             "score = function() end }", ": ", "unknown key 'tiem_limit' in the task table (did you "
                                                               "mean 'time_limit'?)");
  expect_error("own_value", head() + "function task.setup() end\n" + kOkScore + "task.target = 200" + kTail, ": ",
               "unknown key 'target' in the task table; the keys are");
  expect_error("typo_handler2", head() + "function task.setup() end\n" + kOkScore + "function task.on_caugth() end" + kTail,
               ":4:", "(did you mean 'on_caught'?)");
}

// The scene set (docs/rendering.md, "Scene sets"): one of the names, or nothing at all.
TEST(TaskApi, SetIsOneOfTheSets) {
  const std::string body = "function task.setup() end\n" + std::string(kOkScore);
  expect_error("set_typo", head() + "task.set = 'labb'\n" + body + kTail, ": ",
               "unknown set 'labb' in the task table (did you mean 'lab'?); the sets are \"lab\" and \"kitchen\"");
  expect_error("set_number", head() + "task.set = 3\n" + body + kTail, ": ",
               "'set' in the task table must be a string, \"lab\" or \"kitchen\" (it is a number)");
  expect_error("set_none", head() + "task.set = 'none'\n" + body + kTail, ": ", "unknown set 'none'");
  EXPECT_EQ(testing::make_session("set_kitchen", head() + "task.set = 'kitchen'\n" + body + kTail)->set(), "kitchen");
  EXPECT_EQ(testing::make_session("set_lab", head() + "task.set = 'lab'\n" + body + kTail)->set(), "lab");
  EXPECT_EQ(testing::make_session("set_unset", head() + body + kTail)->set(), "");
}

// The bubble level (docs/rendering.md): shown only where the task asks, with true or false.
TEST(TaskApi, BubbleLevelIsTrueOrFalseAndOffByDefault) {
  const std::string body = "function task.setup() end\n" + std::string(kOkScore);
  expect_error("level_string", head() + "task.bubble_level = 'yes'\n" + body + kTail, ": ",
               "'bubble_level' in the task table must be true or false (it is a string)");
  expect_error("level_number", head() + "task.bubble_level = 1\n" + body + kTail, ": ",
               "'bubble_level' in the task table must be true or false (it is a number)");
  expect_error("level_typo", head() + "task.bubble_levle = true\n" + body + kTail, ": ",
               "unknown key 'bubble_levle' in the task table (did you mean 'bubble_level'?)");
  EXPECT_TRUE(testing::make_session("level_on", head() + "task.bubble_level = true\n" + body + kTail)->bubble_level());
  EXPECT_FALSE(testing::make_session("level_off", head() + "task.bubble_level = false\n" + body + kTail)->bubble_level());
  EXPECT_FALSE(testing::make_session("level_unset", head() + body + kTail)->bubble_level());
}

// A vessel's printed graduations (scripts/README.md): a step in cc, from capacity / 40 to the
// capacity (a 10 x 10 x 10 box holds 1000 cc upright).
TEST(TaskApi, GraduationsAreAStepInCc) {
  auto with = [](const std::string& value) {
    return head() + "function task.setup(scene)\n  scene:add_vessel { name = 'a', shape = 'box:w=10,h=10,d=10', "
                    "graduations = " + value + " }\nend\n" + kOkScore + kTail;
  };
  expect_error("grad_fine", with("10"), ":3:",
               "field 'graduations' must be between 25 and 1000 cc (at most 40 marks on 'a'), got 10");
  expect_error("grad_nan", with("0/0"), ":3:", "field 'graduations' must be between 25 and 1000 cc");
  expect_error("grad_string", with("'50'"), ":3:", "field 'graduations' must be a step in cc, got string");
  auto s = testing::make_session("grad_ok", with("100"));
  ASSERT_EQ(s->scene().graduations.size(), 1u);
  EXPECT_EQ(s->scene().graduations[0].vessel, 0);
  EXPECT_DOUBLE_EQ(s->scene().graduations[0].step_cc, 100.0);
}

TEST(TaskApi, UnknownDefinitionFieldsAndMethodsSuggestTheNearest) {
  expect_error("typo_field", head() + "function task.setup(scene)\n  scene:add_vessel { name = 'a', shape = 'box:w=3,h=3,d=3', "
                                      "postion = {0, 0, 0} }\nend\n" + kOkScore + kTail,
               ":3:", "unknown field 'postion' in argument 2 (did you mean 'position'?)");
  expect_error("typo_tap", head() + "function task.setup(scene)\n  scene:add_tap { name = 't', rtae = 3 }\nend\n" + kOkScore + kTail,
               ":3:", "(did you mean 'rate'?)");
  expect_error("typo_settings", head() + "function task.setup(scene)\n  scene:settings { gravty = 900 }\nend\n" + kOkScore + kTail,
               ":3:", "(did you mean 'gravity'?)");
  expect_error("typo_method", head() + "function task.setup(scene)\n  local v = scene:add_vessel { name = 'a', shape = "
                                       "'box:w=3,h=3,d=3' }\n  v:volumee()\nend\n" + kOkScore + kTail,
               ":4:", "a vessel has no method or field 'volumee' (did you mean 'volume'?); its methods are add_mark,");
  expect_error("typo_scene", head() + "function task.setup(scene)\n  scene:add_vesel {}\nend\n" + kOkScore + kTail, ":3:",
               "a scene has no method or field 'add_vesel' (did you mean 'add_vessel'?); its methods are add_body, add_kind, add_place, add_tap,");
  expect_error("typo_tap_method", head() + "function task.setup(scene)\n  scene:add_tap { name = 't' }:turn_of()\nend\n" +
                                      kOkScore + kTail,
               ":3:", "a tap has no method or field 'turn_of' (did you mean 'turn_off'?)");
}

TEST(TaskApi, RuntimeErrorInEachCallbackNamesItsLine) {
  expect_error("in_setup", head() + "function task.setup(scene)\n  error('boom')\nend\n" + kOkScore + kTail, ":3:",
               "boom");
  expect_error("in_update", head() + "function task.setup() end\nfunction task.update(scene, dt)\n  local x = nil + 1\nend\n" +
                                kOkScore + kTail,
               ":4:", "update()");
  expect_error("in_score", head() + "function task.setup() end\nfunction task.score(scene)\n  error('bad score')\nend" +
                               kTail,
               ":4:", "bad score");
  expect_error("in_demo", head() + "function task.setup(scene)\n" + testing::kBusySetup +
                              "end\nfunction task.demo(scene, t)\n  return nil .. 'x'\nend\n" + kOkScore + kTail,
               ":13:", "demo()");
  expect_error("in_finished", head("0.1") + "function task.setup() end\nfunction task.on_finished(scene, e)\n  error('end')\nend\n" +
                                  kOkScore + kTail,
               ":4:", "end");
  // Each event handler, in a scene where its event fires.
  int line = 0;
  for (const char* h : {"caught", "poured", "spilled", "overflowed", "dipped"}) {
    const std::string src = head() + "function task.setup(scene)\n" + testing::kBusySetup + "end\nfunction task.on_" + h +
                            "(scene, e)\n  error('handler " + h + "')\nend\n" + kOkScore + kTail;
    line = 12;  // head (1) + setup line (2) + 8 lines of kBusySetup + end (11) + function (12)
    // The error's line as ":13:" (built by appending: GCC 12 warns, wrongly, about
    // overlapping memory in "..." + std::string&& here, -Wrestrict).
    std::string at_line = ":";
    at_line += std::to_string(line + 1);
    at_line += ':';
    expect_error(std::string("in_") + h, src, at_line, std::string("handler ") + h, 2.0);
  }
}

TEST(TaskApi, ScoreOutsideRangeOrMalformed) {
  auto with_score = [](const std::string& body) {
    return head() + "function task.setup() end\nfunction task.score(scene)\n  " + body + "\nend" + kTail;
  };
  expect_error("score_high", with_score("return { score = 120, passed = true }"), ":3:", "between 0 and 100");
  expect_error("score_negative", with_score("return { score = -1, passed = true }"), ":3:", "between 0 and 100");
  expect_error("score_nan", with_score("return { score = 0/0, passed = true }"), ":3:", "between 0 and 100");
  expect_error("score_nil", with_score("return nil"), ":3:", "must return a table");
  expect_error("score_no_passed", with_score("return { score = 10 }"), ":3:", "'passed'");
  expect_error("score_bad_item", with_score("return { score = 10, passed = true, breakdown = { 5 } }"), ":3:",
               "breakdown item 1");
  expect_error("score_item_value", with_score("return { score = 10, passed = true, breakdown = {{what='a', value='x'}} }"),
               ":3:", "'value'");
}

TEST(TaskApi, BadDemoPoses) {
  auto with_demo = [](const std::string& body) {
    return head() + "function task.setup(scene)\n" + testing::kBusySetup + "end\nfunction task.demo(scene, t)\n  " + body +
           "\nend\n" + kOkScore + kTail;
  };
  expect_error("demo_nil", with_demo("return nil"), ":12:", "must return a pose");
  expect_error("demo_no_x", with_demo("return { y = 1, z = 0 }"), ":12:", "'x'");
  expect_error("demo_nan", with_demo("return { x = 0/0, y = 0, z = 0 }"), ":12:", "not finite");
  expect_error("demo_string", with_demo("return { x = 0, y = 0, z = 0, theta = 'up' }"), ":12:", "'theta'");
}

}  // namespace
}  // namespace pourlab::task
