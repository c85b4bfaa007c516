// Two languages (issue 16): a task's words as tables of languages, picked by the session's
// language with English as the fallback, bad tables as file:line: message; the game's own
// words from view/ui_words.inc in English and Japanese; the Japanese start card as a golden
// frame (the shipped pour_to_mark, in the game's words, drawn by the renderer).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "app/screen_cards.hpp"
#include "temp_task.hpp"
#include "app/support_play.hpp"
#include "golden_check.hpp"
#include "render/render.hpp"
#include "script/script_error.hpp"
#include "task/input_still.hpp"
#include "task/session.hpp"
#include "view/scene_builder.hpp"
#include "view/ui_words.hpp"
#include "view/view.hpp"

namespace pourlab::app {
namespace {

namespace fs = std::filesystem;

// A task file for this test.
struct TempTask : testing::TempTask {
  explicit TempTask(const std::string& text) : testing::TempTask("pourlab_lang_", text) {}
};

std::string task_with(const std::string& fields, const std::string& setup_extra = "", const std::string& hint = "nil") {
  return "local task = { " + fields + ", time_limit = 1 }\n"
         "function task.setup(scene) scene:add_vessel { name = 'cup', shape = 'cylinder:r=4,h=10', position = {0, 0, 0}, held = true }\n" +
         setup_extra + " end\n"
         "function task.score(scene) return { score = 10, passed = false, breakdown = {\n"
         "  { what = {en = 'spilled', ja = 'こぼれ'}, value = 3, unit = 'cc', points = 5, max = 20, hint = " + hint + " } } } end\n"
         "return task\n";
}

const std::string kTables =
    "title = {en = 'Fill it', ja = '満たす'}, brief = {en = 'Pour to the mark.', ja = '印まで注ぐ。', fr = 'Versez.'}, "
    "pass_rule = 'End near the mark.'";

TEST(TaskLanguages, TheSessionsLanguageIsPickedAndEnglishIsTheFallback) {
  TempTask t(task_with(kTables, "scene:message {en = 'Go!', ja = '始め！'}", "{en = 'pour less', ja = '少なめに'}"));
  task::Session ja(t.options("ja"));
  EXPECT_EQ(ja.title(), "満たす");
  EXPECT_EQ(ja.brief(), "印まで注ぐ。");
  EXPECT_EQ(ja.pass_rule(), "End near the mark.") << "a plain string is the same in every language";
  ASSERT_FALSE(ja.scene().messages.empty());
  EXPECT_EQ(ja.scene().messages.back(), "始め！");
  const task::TaskScore score = ja.score();
  ASSERT_EQ(score.breakdown.size(), 1u);
  EXPECT_EQ(score.breakdown[0].what, "こぼれ");
  EXPECT_EQ(score.breakdown[0].hint, "少なめに");
  task::Session fr(t.options("fr"));
  EXPECT_EQ(fr.title(), "Fill it") << "no fr: English";
  EXPECT_EQ(fr.brief(), "Versez.") << "a task may speak a language the game does not";
  task::Session en(t.options("en"));
  EXPECT_EQ(en.title(), "Fill it");
  EXPECT_EQ(en.scene().messages.back(), "Go!");
}

void expect_bad(const std::string& text, const std::string& lang, const std::string& says, int line) {
  TempTask t(text);
  try {
    task::Session s(t.options(lang));
    s.score();
    FAIL() << "loaded: " << text;
  } catch (const script::ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    EXPECT_NE(e.file().find("pourlab_lang_"), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

TEST(TaskLanguages, ABadTableOfLanguagesIsItsFileLineAndWhatIsWrong) {
  expect_bad(task_with("title = {ja = '満たす'}, brief = 'b'"), "ja", "'title' in the task table is a table of languages without 'en'", 0);
  expect_bad(task_with("title = {en = 'a', [1] = 'x'}, brief = 'b'"), "en", "'title' in the task table has the key number", 0);
  expect_bad(task_with("title = 't', brief = {en = 'a', JA = 'x'}"), "en", "has the key 'JA'", 0);
  expect_bad(task_with("title = 't', brief = {en = 'a', ja = 3}"), "ja", "has 'ja' = a number", 0);
  expect_bad(task_with("title = 't', brief = 'b', pass_rule = 7"), "en", "'pass_rule' in the task table must be a string or a table of languages", 0);
  // Raised where the script calls: line 3 of the file (in setup).
  expect_bad(task_with("title = 't', brief = 'b'", "scene:message {ja = 'x'}"), "ja", "scene:message: argument 2 'text' is a table of languages without 'en'", 3);
  expect_bad(task_with("title = 't', brief = 'b'", "", "{en = 1}"), "en", "breakdown item 1's 'hint' has 'en' = a number", 0);
}

TEST(UiWords, EveryWordHasBothLanguagesWithTheSamePlaceholders) {
  const std::string table = [] {
    std::ifstream in(fs::path(POURLAB_SOURCE_ROOT) / "game" / "view" / "ui_words.inc");
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }();
  const std::regex row(R"re(X\((\w+),\s*"((?:[^"\\]|\\.)*)",\s*"((?:[^"\\]|\\.)*)"\))re");
  int rows = 0;
  auto holes = [](const std::string& s) {
    std::multiset<std::string> h;
    const std::regex hole(R"(\{[1-9]\})");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), hole); it != std::sregex_iterator(); ++it) h.insert(it->str());
    return h;
  };
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row); it != std::sregex_iterator(); ++it) {
    ++rows;
    const std::string id = (*it)[1], en = (*it)[2], ja = (*it)[3];
    EXPECT_FALSE(en.empty()) << id;
    EXPECT_FALSE(ja.empty()) << id;
    EXPECT_NE(en, ja) << id << ": not translated";
    EXPECT_EQ(holes(en), holes(ja)) << id << ": the placeholders differ";
    EXPECT_EQ(en.find('\t') == std::string::npos, ja.find('\t') == std::string::npos) << id;
  }
  EXPECT_GT(rows, 60) << "the regex read the table";
}

TEST(UiWords, TrFillsPlaceholdersAndUnknownLanguagesGetEnglish) {
  using view::tr;
  using view::Word;
  EXPECT_EQ(tr(Word::best_in, "en", {"82", "3"}), "best 82 / 100 in 3 attempts");
  EXPECT_EQ(tr(Word::best_in, "ja", {"82", "3"}), "最高 82 / 100 点（3 回）");
  EXPECT_EQ(tr(Word::passed, "fr"), "Passed");
  EXPECT_EQ(tr(Word::lost_of, "en", {"x"}), "x: lost {2} of {3}") << "a missing argument is left as written";
}

TEST(UiWords, TheLanguageComesFromLcAllThenLcMessagesThenLang) {
  using view::language_from_locale;
  EXPECT_EQ(language_from_locale(nullptr, nullptr, "ja_JP.UTF-8"), "ja");
  EXPECT_EQ(language_from_locale("en_GB.UTF-8", nullptr, "ja_JP.UTF-8"), "en");
  EXPECT_EQ(language_from_locale("", "ja_JP", "en_US"), "ja") << "an empty variable is not set";
  EXPECT_EQ(language_from_locale(nullptr, nullptr, "C.UTF-8"), "en");
  EXPECT_EQ(language_from_locale(nullptr, nullptr, "POSIX"), "en");
  EXPECT_EQ(language_from_locale(nullptr, nullptr, nullptr), "en");
  EXPECT_EQ(language_from_locale(nullptr, nullptr, "1234"), "en") << "not a language code";
}

TEST(JapaneseCards, TheStartAndResultCardsSpeakJapanese) {
  task::SessionOptions o;
  o.task = fs::path(POURLAB_SOURCE_ROOT) / "scripts" / "tasks" / "pour_to_mark.lua";
  o.language = "ja";
  task::Session s(o);
  const render::Card start = start_card(s, "mouse");
  EXPECT_EQ(start.kicker, "練習");
  EXPECT_EQ(start.headline, "印まで注ぐ");
  EXPECT_EQ(start.headline_note, "20 秒");
  EXPECT_EQ(start.hints_title, "操作（マウス）");
  ASSERT_EQ(start.paragraphs.size(), 2u);
  EXPECT_EQ(start.paragraphs[1].rfind("合格の条件: ", 0), 0u) << start.paragraphs[1];
  s.set_input(std::make_unique<task::StillInput>());
  while (!s.finished()) s.run_steps(240);
  PlayOutcome out;
  out.score = s.score();
  const render::Card result = result_card(s, out, nullptr);
  EXPECT_EQ(result.headline, "不合格") << "the idle trainee does not pass";
  EXPECT_EQ(result.table_header, (std::vector<std::string>{"", "測定値", "点数"}));
  EXPECT_EQ(result.paragraphs[0], "時間切れです（20 秒）。");
}

TEST(JapaneseCards, TheStartCardMatchesItsGolden) {
  task::SessionOptions o;
  o.task = fs::path(POURLAB_SOURCE_ROOT) / "scripts" / "tasks" / "pour_to_mark.lua";
  o.language = "ja";
  task::Session s(o);
  view::Overlay hud = overlay_for(s);
  hud.screen = "start";
  hud.input_kind = "mouse";
  hud.card = start_card(s, "mouse");
  hud.keys = view::tr(view::Word::keys_start_menu, "ja");
  const render::Scene scene =
      view::build_scene(s.world(), hud, view::frame_camera(s.world()), view::frame_floor(s.world()), 0);
  auto ctx = render::make_offscreen_context();
  render::Renderer r(*ctx);
  r.draw(scene, 1280, 720);
  render::testing::expect_golden(r.read(), "start_card_ja_pour_to_mark_1280x720");
}

}  // namespace
}  // namespace pourlab::app
