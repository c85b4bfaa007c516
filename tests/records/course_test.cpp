// Courses (game/records/course*.hpp): the shipped course loads; every kind of broken course
// file is refused with the file and the line that says the wrong thing; standings from a
// generated database follow the rules of course.hpp (best, attempts, passed at the course's
// mark, unlocked in order, abandoned attempts counted but never passing).
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>

#include "core/errors.hpp"
#include "records/course.hpp"
#include "records/course_script.hpp"
#include "records_test_support.hpp"

namespace pourlab::testing {
namespace {

namespace fs = std::filesystem;
using records::Course;

const fs::path kScripts = fs::path(POURLAB_SOURCE_ROOT) / "scripts";

fs::path write_course(const std::string& text) {
  const fs::path file = fresh_dir("course") / "x.lua";
  std::ofstream(file) << text;
  return file;
}

// The message of loading `text` as a course (empty when it loads).
std::string error_of(const std::string& text) {
  try {
    records::load_course(write_course(text), kScripts);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(Course, TheShippedCourseHasTheFiveExercisesInOrder) {
  const Course c = records::load_course(records::course_file("basics"));
  EXPECT_EQ(c.name, "basics");
  EXPECT_EQ(c.title, "Pouring basics");
  EXPECT_FALSE(c.brief.empty());
  ASSERT_EQ(c.steps.size(), 5u);
  const char* order[] = {"catch", "pour_to_mark", "skim", "share_stock", "dilution"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(c.steps[i].task_name, order[i]);
    EXPECT_TRUE(fs::is_regular_file(c.steps[i].task_path)) << c.steps[i].task_path;
    EXPECT_GT(c.steps[i].pass_mark, 0);
    EXPECT_LE(c.steps[i].pass_mark, 100);
    EXPECT_GT(c.steps[i].line, 0);
  }
}

TEST(Course, ATaskIsNamedByStemOrFileUnderTasks) {
  const Course c = records::load_course(write_course(
                                            "return course { title = 't', brief = 'b',\n"
                                            "  exercise { task = 'catch.lua', pass_mark = 0 },\n"
                                            "  exercise { task = 'skim', pass_mark = 100 } }\n"),
                                        kScripts);
  ASSERT_EQ(c.steps.size(), 2u);
  EXPECT_EQ(c.steps[0].task_name, "catch");
  EXPECT_EQ(c.steps[0].line, 2);
  EXPECT_EQ(c.steps[1].task_name, "skim");
  EXPECT_EQ(c.steps[1].pass_mark, 100);
  EXPECT_EQ(fs::canonical(c.steps[1].task_path), fs::canonical(kScripts / "tasks" / "skim.lua"));
}

struct Bad {
  const char* what;
  const char* text;
  const char* line;     // "x.lua:N:" expected in the message
  const char* message;  // a part of it
};

class BadCourse : public ::testing::TestWithParam<Bad> {};

TEST_P(BadCourse, IsRefusedAtItsLine) {
  const Bad& b = GetParam();
  const std::string e = error_of(b.text);
  ASSERT_FALSE(e.empty()) << b.what << ": loaded";
  EXPECT_NE(e.find(b.line), std::string::npos) << b.what << ": " << e;
  EXPECT_NE(e.find(b.message), std::string::npos) << b.what << ": " << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << b.what << ": one line: " << e;
}

INSTANTIATE_TEST_SUITE_P(
    Course, BadCourse,
    ::testing::Values(
        Bad{"unknown course key", "return course {\n title = 't', brief = 'b', tittle = 'x',\n exercise { task = 'catch', pass_mark = 50 } }",
            "x.lua:1:", "unknown key 'tittle'"},
        Bad{"unknown exercise key", "return course { title = 't', brief = 'b',\n\n exercise { task = 'catch', pass_mak = 50 } }",
            "x.lua:3:", "unknown key 'pass_mak'"},
        Bad{"missing task file", "return course { title = 't', brief = 'b',\n exercise { task = 'catch', pass_mark = 50 },\n exercise { task = 'nosuch', pass_mark = 50 } }",
            "x.lua:3:", "no task file 'nosuch.lua'"},
        Bad{"a task outside tasks/", "return course { title = 't', brief = 'b',\n exercise { task = '../courses/basics', pass_mark = 50 } }",
            "x.lua:2:", "holds '..'"},
        Bad{"mark over 100", "return course { title = 't', brief = 'b',\n exercise { task = 'catch', pass_mark = 120 } }",
            "x.lua:2:", "'pass_mark' is 120; it must be a score from 0 to 100"},
        Bad{"mark under 0", "return course { title = 't', brief = 'b',\n exercise { task = 'catch', pass_mark = -1 } }",
            "x.lua:2:", "'pass_mark' is -1"},
        Bad{"mark NaN", "return course { title = 't', brief = 'b',\n exercise { task = 'catch', pass_mark = 0/0 } }",
            "x.lua:2:", "'pass_mark' is"},
        Bad{"mark a string", "return course { title = 't', brief = 'b',\n exercise { task = 'catch', pass_mark = '50' } }",
            "x.lua:2:", "'pass_mark' must be a score from 0 to 100, got string"},
        Bad{"no mark", "return course { title = 't', brief = 'b',\n exercise { task = 'catch' } }",
            "x.lua:2:", "got nil"},
        Bad{"no title", "return course { brief = 'b',\n exercise { task = 'catch', pass_mark = 50 } }",
            "x.lua:1:", "'title' must be a string"},
        Bad{"blank brief", "return course { title = 't', brief = '  ',\n exercise { task = 'catch', pass_mark = 50 } }",
            "x.lua:1:", "'brief' is empty"},
        Bad{"no exercises", "\nreturn course { title = 't', brief = 'b' }", "x.lua:2:", "no exercise"},
        Bad{"a task twice", "return course { title = 't', brief = 'b',\n exercise { task = 'catch', pass_mark = 50 },\n exercise { task = 'catch.lua', pass_mark = 60 } }",
            "x.lua:1:", "'catch' is in the course twice (again at line 3)"},
        Bad{"an entry not an exercise", "return course { title = 't', brief = 'b',\n { task = 'catch', pass_mark = 50 } }",
            "x.lua:1:", "entry 1 must be an exercise{...}, got table"},
        Bad{"a plain table returned", "return { title = 't', brief = 'b' }", "x.lua", "must end with `return course"},
        Bad{"nothing returned", "local c = course { title = 't', brief = 'b', exercise { task = 'catch', pass_mark = 5 } }",
            "x.lua", "must end with `return course"},
        Bad{"two courses", "course { title = 't', brief = 'b', exercise { task = 'catch', pass_mark = 5 } }\n"
                           "return course { title = 't', brief = 'b', exercise { task = 'catch', pass_mark = 5 } }",
            "x.lua:2:", "one course"},
        Bad{"a typo in a name", "return course { title = 't', brief = 'b',\n exercize { task = 'catch', pass_mark = 50 } }",
            "x.lua:2:", "exercize"},
        Bad{"a syntax error", "return course { title = 't' brief = 'b' }", "x.lua:1:", "expected"},
        Bad{"the sandbox", "local f = io.open('/etc/passwd')\nreturn f", "x.lua:1:", "sandbox"},
        Bad{"an endless loop", "while true do end", "x.lua:1:", "time budget"}),
    [](const ::testing::TestParamInfo<Bad>& p) {
      std::string name;
      for (const char c : std::string(p.param.what)) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(Course, ACourseNameOrFileIsFoundOrRefused) {
  EXPECT_EQ(fs::canonical(records::course_file("basics")), fs::canonical(kScripts / "courses" / "basics.lua"));
  const fs::path file = write_course("return 1");
  EXPECT_EQ(records::course_file(file.string()), file);
  try {
    records::course_file("nosuch");
    FAIL() << "found";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no course of that name"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("basics"), std::string::npos) << e.what();
  }
  EXPECT_THROW(records::course_file("/no/such/course.lua"), InputError);
}

// A course of three steps (marks 50, 70, 90) and a database made here.
Course three_steps() {
  return records::load_course(write_course("return course { title = 't', brief = 'b',\n"
                                           " exercise { task = 'catch', pass_mark = 50 },\n"
                                           " exercise { task = 'pour_to_mark', pass_mark = 70 },\n"
                                           " exercise { task = 'skim', pass_mark = 90 } }\n"),
                              kScripts);
}

records::Attempt at(const std::string& who, const std::string& task, double score, const char* outcome = records::kTimedOut) {
  records::Attempt a = sample_attempt(who, "scripts/tasks/" + task + ".lua", score);
  a.outcome = outcome;
  return a;
}

TEST(Course, StandingsFollowTheMarksInOrder) {
  const Course c = three_steps();
  const auto file = fresh_dir("standings") / "records.sqlite";
  {
    auto store = records::RecordsStore::open_for_writing(file);
    store.add_all({
        // Ana: catch passed at its mark on the second go, pour_to_mark not yet (65 < 70).
        at("Ana", "catch", 40), at("Ana", "catch", 55), at("Ana", "pour_to_mark", 65),
        // Ben: an abandoned 99 at catch counts as an attempt but neither best nor passed;
        // skim at 95 without the steps before it stays locked.
        at("Ben", "catch", 99, records::kAbandoned), at("Ben", "skim", 95),
        // Cleo: everything at its mark, one exercise outside the course ignored.
        at("Cleo", "catch", 50), at("Cleo", "pour_to_mark", 70), at("Cleo", "skim", 90, records::kFinished),
        at("Cleo", "dilution", 10),
    });
  }
  const auto store = records::RecordsStore::open_for_reading(file);
  const auto all = records::course_standings(store, c);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].trainee, "Ana");
  EXPECT_EQ(all[1].trainee, "Ben");
  EXPECT_EQ(all[2].trainee, "Cleo");

  const auto& ana = all[0];
  EXPECT_EQ(ana.steps[0].attempts, 2u);
  EXPECT_EQ(*ana.steps[0].best, 55);
  EXPECT_TRUE(ana.steps[0].passed);
  EXPECT_TRUE(ana.steps[1].unlocked);
  EXPECT_FALSE(ana.steps[1].passed);
  EXPECT_FALSE(ana.steps[2].unlocked);
  EXPECT_FALSE(ana.steps[2].best.has_value());
  EXPECT_EQ(ana.next, 1u);

  const auto& ben = all[1];
  EXPECT_EQ(ben.steps[0].attempts, 1u);
  EXPECT_FALSE(ben.steps[0].best.has_value());
  EXPECT_FALSE(ben.steps[0].passed);
  EXPECT_TRUE(ben.steps[2].passed);  // scored at its mark...
  EXPECT_FALSE(ben.steps[2].unlocked);  // ...but not reached in the course's order
  EXPECT_EQ(ben.next, 0u);

  EXPECT_TRUE(all[2].completed());
  EXPECT_FALSE(all[2].next.has_value());

  // One trainee, and one the records have never seen: the first step open, nothing else.
  const auto cleo = records::course_standing(store, c, "Cleo");
  EXPECT_TRUE(cleo.completed());
  const auto nobody = records::course_standings(store, c, "Dee");
  ASSERT_EQ(nobody.size(), 1u);
  EXPECT_EQ(nobody[0].next, 0u);
  EXPECT_TRUE(nobody[0].steps[0].unlocked);
  EXPECT_FALSE(nobody[0].steps[1].unlocked);

  const auto j = records::standings_json(c, all);
  EXPECT_EQ(j["course"]["steps"].size(), 3u);
  EXPECT_EQ(j["trainees"][0]["next"], "pour_to_mark");
  EXPECT_TRUE(j["trainees"][1]["steps"][0]["best"].is_null());
  EXPECT_EQ(j["trainees"][2]["completed"], true);
}

}  // namespace
}  // namespace pourlab::testing
