// The screens of the 2D layer (screen_build.hpp): the result card and the start card as
// golden frames over the catch scene (the start card also in Japanese), and their layout without GL (centred above the keys,
// taller with more to say, wrapped text inside the card).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "golden_check.hpp"
#include "render/hud_build.hpp"
#include "render/painter.hpp"
#include "render/render.hpp"
#include "render/screen_build.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

Card result() {
  Card c;
  c.kicker = "Pour to the mark";
  c.headline = "Not passed";
  c.tone = Tone::bad;
  c.headline_note = "55 / 100";
  c.paragraphs = {"The time ran out (20 s).", "To pass: End within 10 cc of the 200 cc mark and spill no more than 10 cc."};
  c.table_header = {"", "measured", "points"};
  c.table = {{"distance from the mark (12 cc over the 200 cc mark)", "12.0 cc", "13 / 20"},
             {"spilled", "0.0 cc", "40 / 40"},
             {"slowing near the mark", "91.2 cc/s", "2 / 15"}};
  c.table_lost = {true, false, true};
  c.hints_title = "How to do better";
  c.hints = {"12 cc over the 200 cc mark: lost 7 of 20",
             "You were still pouring at 91 cc/s 10 cc before the mark: slow down earlier."};
  CardPlot p;
  for (int i = 0; i <= 40; ++i) {
    p.t.push_back(i * 0.5);
    p.value.push_back(std::min(212.0, 0.6 * i * i));
  }
  p.mark = 200;
  p.label = "Your pour: the beaker (cc) against time";
  c.plot = p;
  c.notes = {"Your best before: 81.5 / 100 over 2 attempts."};
  return c;
}

Card start() {
  Card c;
  c.kicker = "Exercise";
  c.headline = "Catch the stream";
  c.headline_note = "14 s";
  c.paragraphs = {"Two taps take turns. Keep the cup under the running one and catch at least 150 cc.",
                  "To pass: Catch at least 150 cc and spill no more than 20 cc."};
  c.hints_title = "Controls (mouse)";
  c.hints = {"left-drag: move the cup over the bench", "wheel, PageUp/PageDown: raise and lower it",
             "right-drag, arrow keys: tilt it to pour", "l: stand it level again"};
  return c;
}

// The start card in Japanese, with an accented trainee name: every glyph beyond ASCII drawn
// (kana and kanji from Noto Sans CJK, wrapped without spaces), none a box or '?'.
Card start_ja() {
  Card c;
  c.kicker = "練習";
  c.headline = "流れを受ける";
  c.headline_note = "14 秒";
  c.paragraphs = {"二つの蛇口が交互に出ます。出ている方の下にカップを置き、150 cc 以上受けてください。",
                  "合格: 150 cc 以上受け、こぼすのは 20 cc まで。"};
  c.hints_title = "操作（マウス）";
  c.hints = {"左ドラッグ: カップを台の上で動かす", "ホイール、PageUp/PageDown: 上げ下げする",
             "右ドラッグ、矢印キー: 傾けて注ぐ", "l: 水平に戻す"};
  c.notes = {"研修生: Zoë Müller-Núñez"};
  return c;
}

struct Screen {
  const char* name;
  Card (*card)();
  const char* footer;
};

void PrintTo(const Screen& s, std::ostream* os) { *os << s.name; }

class GoldenScreens : public ::testing::TestWithParam<Screen> {};

// The tolerance of every golden (golden_check.hpp).
TEST_P(GoldenScreens, MatchTheCommittedPicture) {
  const Screen sc = GetParam();
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  Scene scene = testing::catch_scene(shapes, 300);
  // What the view sends with a card: no panels, no bubble level (the card says it all).
  scene.hud_left.clear();
  scene.hud_right.clear();
  scene.level.shown = false;
  scene.card = sc.card();
  scene.footer = sc.footer;
  r.draw(scene, 960, 720);
  testing::expect_golden(r.read(), sc.name);
}

INSTANTIATE_TEST_SUITE_P(Cards, GoldenScreens,
                         ::testing::Values(Screen{"result_card_960x720", result, "Enter: menu   r: play again   esc: menu   F3: details"},
                                           Screen{"start_card_960x720", start, "space, Enter or click: start   esc: menu   ?: all controls"},
                                           Screen{"start_card_ja_960x720", start_ja, "スペース、Enter、クリック: 開始   esc: メニュー   ?: すべての操作"}),
                         [](const auto& test) { return std::string(test.param.name); });

class ScreenLayout : public ::testing::Test {
 protected:
  Font font{default_font_paths(), 18.0f, 40.0f};
};

TEST_F(ScreenLayout, TheCardIsCentredAboveTheKeysAndGrowsWithWhatItSays) {
  Scene s;
  s.card = start();
  s.footer = "space: start";
  std::vector<Vertex2D> out;
  const ScreenBox a = build_screens(s, 1280, 720, font, out);
  EXPECT_NEAR(a.x0 + a.x1, 1280, 2) << "centred";
  EXPECT_GT(a.y0, 0);
  const float footer_top = 720 - font.line_height(0) - 12;
  EXPECT_LE(a.y1, footer_top) << "the keys stay readable under the card";
  for (const auto& v : std::vector<Vertex2D>(out.begin(), out.end())) {
    EXPECT_GE(v.x, 0);
    EXPECT_LE(v.x, 1280);
  }
  s.card->paragraphs.push_back("One more paragraph, long enough to wrap over more than one line of the card at this width, "
                               "which it must do rather than run off its right edge into the scene beside it.");
  out.clear();
  const ScreenBox b = build_screens(s, 1280, 720, font, out);
  EXPECT_GT(b.y1 - b.y0, (a.y1 - a.y0) + 2 * font.line_height(0) - 1) << "two more lines at least";
}

TEST_F(ScreenLayout, TheConsoleSitsAtTheBottomClearOfTheVesselsAndCutsLongPrints) {
  Scene s;
  s.footer = "space: pause";
  s.console = {"scripts/tasks/x.lua:12: level 3.5", std::string(400, 'x')};
  std::vector<Vertex2D> out;
  const auto left = build_hud(s, 1280, 720, font, {}, out, {});
  ASSERT_EQ(left.size(), 1u);
  EXPECT_NEAR(left[0].x0, 10, 0.5) << "bottom left by default";
  EXPECT_GT(left[0].y0, 720 / 2);
  EXPECT_LT(left[0].y1, 720 - font.line_height(0)) << "above the keys";
  EXPECT_LE(left[0].x1 - left[0].x0, 1280 / 3 + 20) << "a long print is cut to a third of the window";
  const ScreenBox vessel{0, 360, 500, 720};  // a vessel at the bottom left: the console moves right
  out.clear();
  const auto right = build_hud(s, 1280, 720, font, {}, out, {vessel});
  ASSERT_EQ(right.size(), 1u);
  EXPECT_EQ(right[0].overlap(vessel), 0.0f);
  EXPECT_GT(right[0].x0, 640);
}

TEST_F(ScreenLayout, NoCardNoBoxAndWrappedLinesFitTheirWidth) {
  Scene s;
  std::vector<Vertex2D> out;
  const ScreenBox none = build_screens(s, 640, 360, font, out);
  EXPECT_EQ(none.x1 - none.x0, 0);
  EXPECT_TRUE(out.empty()) << "no card, keys, tag or help: nothing drawn";
  const std::string text = "a/very/long/path/that/has/no/spaces/in/it/at/all/and/must/be/cut/somewhere/sensible.lua "
                           "then some words";
  const auto lines = wrap_pixels(font, text, 0, 200);
  ASSERT_GT(lines.size(), 2u);
  std::string joined;
  for (const auto& l : lines) {
    EXPECT_LE(font.width(l, 0), 200) << l;
    joined += l;
  }
  EXPECT_EQ(joined.substr(0, 20), text.substr(0, 20)) << "nothing lost at the cut";
  EXPECT_EQ(wrap_pixels(font, "one\ntwo  three", 0, 500), (std::vector<std::string>{"one", "two three"}));
}

TEST_F(ScreenLayout, ATallCardStartsAtTheTopRatherThanOffTheScreen) {
  Scene s;
  s.card = result();
  for (int i = 0; i < 30; ++i) s.card->hints.push_back("another hint");
  std::vector<Vertex2D> out;
  const ScreenBox b = build_screens(s, 800, 480, font, out);
  EXPECT_GE(b.y0, 0);
}

TEST_F(ScreenLayout, TheChosenMenuCardIsAlwaysOnScreen) {
  // Eight exercises do not fit 480 rows: choosing the last scrolls the column to it.
  Scene s;
  s.menu_heading = "Choose an exercise";
  for (int i = 0; i < 8; ++i) s.menu.push_back({"Exercise " + std::to_string(i), "A brief that takes a line.", "not tried yet", i == 7, false, false, false, nullptr});
  std::vector<Vertex2D> top, bottom;
  build_screens(s, 640, 480, font, bottom);
  s.menu.back().chosen = false;
  s.menu.front().chosen = true;
  build_screens(s, 640, 480, font, top);
  // The chosen card's accent bar (a 5-pixel-wide quad at x 16..21) lies on screen in both.
  const auto bar_bottom = [](const std::vector<Vertex2D>& v) {
    float y = -1;
    for (std::size_t i = 0; i + 2 < v.size(); i += 3)
      if (v[i].x == 16 && v[i + 1].x == 21) y = std::max(y, std::max(v[i].y, std::max(v[i + 1].y, v[i + 2].y)));
    return y;
  };
  EXPECT_GT(bar_bottom(top), 0);
  EXPECT_GT(bar_bottom(bottom), 0) << "the last card must be drawn when it is chosen";
  EXPECT_LE(bar_bottom(bottom), 480);
}

}  // namespace
}  // namespace pourlab::render

namespace pourlab::render {
namespace {

Alert lost_tracker() {
  return {"Tracker lost", "tracker /dev/ttyUSB0: lost: no record for 0.5 s (is it plugged in and switched on?)",
          "The exercise waits and goes on by itself when the tracker is back; the cup then glides to your hand."};
}

TEST_F(ScreenLayout, ALostInputIsABannerPanelAtTheTopWhileLostAndNothingAfter) {
  Scene s;
  s.alert = lost_tracker();
  std::vector<Vertex2D> out;
  const std::vector<ScreenBox> drawn = build_hud(s, 1280, 720, font, {}, out);
  ASSERT_EQ(drawn.size(), 1u) << "the alert's panel, and nothing else here";
  const ScreenBox b = drawn[0];
  EXPECT_NEAR(b.x0 + b.x1, 1280, 2) << "centred";
  EXPECT_LE(b.y0, 12) << "at the top";
  EXPECT_GT(b.y1 - b.y0, font.line_height(1) + 2 * font.line_height(0)) << "a headline and the reason, not one line";
  for (const auto& v : out) {
    EXPECT_GE(v.x, b.x0 - 0.5f);
    EXPECT_LE(v.x, b.x1 + 0.5f);
    EXPECT_GE(v.y, b.y0 - 0.5f);
    EXPECT_LE(v.y, b.y1 + 1.5f);
  }
  // A long reason wraps inside the panel rather than widening it.
  Alert longer = *s.alert;
  longer.reason += " " + longer.reason + " " + longer.reason;
  std::vector<Vertex2D> more;
  const ScreenBox c = build_alert(longer, 1280, 720, font, more);
  EXPECT_EQ(c.x1 - c.x0, b.x1 - b.x0);
  EXPECT_GT(c.y1 - c.y0, b.y1 - b.y0);
  // Below a tag (DEMO), and below the task's panel rather than over its text.
  s.tag = "DEMO";
  s.hud_left = {"Catch the stream", "Two taps take turns: keep the cup under the running one, a long instruction line",
                "time 3.0 / 14 s"};
  std::vector<Vertex2D> busy;
  const std::vector<ScreenBox> placed = build_hud(s, 1280, 720, font, {}, busy);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_GE(placed[1].y0, 10 + font.line_height(1) + 6) << "under the tag";
  EXPECT_EQ(placed[1].overlap(placed[0]), 0) << "the task's panel stays readable";
  // The input back: no alert, nothing drawn.
  s.alert.reset();
  s.tag.clear();
  s.hud_left.clear();
  std::vector<Vertex2D> none;
  EXPECT_TRUE(build_hud(s, 1280, 720, font, {}, none).empty());
  EXPECT_TRUE(none.empty());
}

TEST_F(ScreenLayout, TheTaskPanelKeepsOffAMarksLabel) {
  Scene s;
  s.hud_left = {"Pour to the mark", "time 3.0 / 20 s"};
  std::vector<Vertex2D> out;
  const std::vector<ScreenBox> free = build_hud(s, 1280, 720, font, {}, out);
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].x0, 10) << "top left, where it always was";
  EXPECT_EQ(free[0].y0, 10);
  // A mark's label where the panel would be: the panel goes to its next place.
  const ScreenLabel label{60, 30, "200 cc"};
  out.clear();
  const std::vector<ScreenBox> moved = build_hud(s, 1280, 720, font, {label}, out);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].overlap(mark_label_box(label, font)), 0.0f);
  EXPECT_GT(moved[0].y0, 100) << "bottom left, below the label";
  // A graduation's printed number is not a mark's label: nothing moves for it.
  ScreenLabel printed = label;
  printed.printed = true;
  out.clear();
  EXPECT_EQ(build_hud(s, 1280, 720, font, {printed}, out)[0].y0, 10);
}

TEST(GoldenAlert, TheNextTapsCueOverPlay) {
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  Scene scene = testing::catch_scene(shapes, 300);
  // A second tap over the basin, the one that runs next (the stream's own tap is above the picture).
  TapDraw second;
  second.position = {18, 16, -2};
  second.radius = 0.6;
  scene.taps.push_back(second);
  scene.tap_cue = {static_cast<int>(scene.taps.size()) - 1, "next in 1.2 s", 0.4};
  r.draw(scene, 960, 720);
  testing::expect_golden(r.read(), "tap_cue_960x720");
}

TEST(GoldenAlert, TheLostTrackerBannerOverPlay) {
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  Scene scene = testing::catch_scene(shapes, 300);
  scene.alert = lost_tracker();
  r.draw(scene, 960, 720);
  testing::expect_golden(r.read(), "lost_tracker_960x720");
}

}  // namespace
}  // namespace pourlab::render

namespace pourlab::render {
namespace {

// A picture drawn at twice its size and halved, as the menu's are (Display::picture).
std::shared_ptr<const Image> picture_of(Renderer& r, Scene scene, int w, int h) {
  for (auto& m : scene.marks) m.label.clear();  // as view::picture_scene: no labels at this size
  scene.hud_left.clear();
  scene.hud_right.clear();
  scene.level.shown = false;
  r.draw(scene, 2 * w, 2 * h);
  return std::make_shared<const Image>(half_size(r.read()));
}

std::shared_ptr<const Image> solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  auto img = std::make_shared<Image>();
  img->width = w;
  img->height = h;
  for (int i = 0; i < w * h; ++i) img->rgba.insert(img->rgba.end(), {r, g, b, 255});
  return img;
}

Scene menu_over_catch(testing::Shapes& shapes) {
  Scene s = testing::catch_scene(shapes, 300);
  s.hud_left.clear();
  s.hud_right.clear();
  s.level.shown = false;
  s.menu_heading = "Choose an exercise";
  s.footer = "up/down: choose   Enter: start   esc: quit   ?: all controls";
  return s;
}

// The menu: cards with the picture of each exercise's scene at their left (one broken task
// without a picture keeps the column aligned), the chosen card lit, a passed one ticked, a
// locked one muted.
TEST(GoldenMenu, CardsWithTheirExercisesPictures) {
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  const auto catch_pic = picture_of(r, testing::catch_scene(shapes, 300), 160, 90);
  const auto lab_pic = picture_of(r, testing::set_scene(shapes, SetKind::lab, 500), 160, 90);
  const auto kitchen_pic = picture_of(r, testing::set_scene(shapes, SetKind::kitchen, 0), 160, 90);
  Scene s = menu_over_catch(shapes);
  s.menu = {{"Catch the stream", "Two taps take turns: keep the cup under the running one.", "best 82 / 100 in 3 attempts", true, false, true, false, catch_pic},
            {"Pour to the mark", "Fill the beaker to the 200 cc mark without spilling.", "not tried yet", false, false, false, false, lab_pic},
            {"broken.lua (does not load: Enter shows why)", "It does not load: Enter shows why.", "", false, true, false, false, nullptr},
            {"Carry the soup", "Carry the full bowl from the stove to the table.", "pass Pour to the mark first", false, false, false, true, kitchen_pic}};
  r.draw(s, 960, 720);
  testing::expect_golden(r.read(), "menu_960x720");
}

// A card's picture is drawn from its own texture inside its slot, and whatever the layer
// paints after it (the controls overlay) covers it.
TEST(MenuPictures, AreDrawnInTheirSlotUnderWhatIsPaintedAfterThem) {
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  Scene s = menu_over_catch(shapes);
  s.menu = {{"Magenta", "A card whose picture is all magenta.", "", true, false, false, false, solid(16, 9, 255, 0, 255)},
            {"Green", "A card whose picture is all green.", "", false, false, false, false, solid(16, 9, 0, 255, 0)}};
  const auto count = [](const Image& img, std::array<std::uint8_t, 3> c) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const auto p = img.at(x, y);
        if (p[0] == c[0] && p[1] == c[1] && p[2] == c[2]) ++n;
      }
    return n;
  };
  r.draw(s, 640, 480);
  const Image plain = r.read();
  // The slot at 640 wide: 0.3 of the 260-px card, 16:9: about 78 x 44 pixels each.
  EXPECT_GT(count(plain, {255, 0, 255}), 3000);
  EXPECT_GT(count(plain, {0, 255, 0}), 3000);
  // Both inside the card column at the left.
  for (int y = 0; y < plain.height; ++y)
    for (int x = 280; x < plain.width; ++x) ASSERT_NE(plain.at(x, y), (std::array<std::uint8_t, 4>{255, 0, 255, 255}));
  // Lines as wide as the window: the overlay spans it, over the card column.
  s.help = std::vector<std::string>(18, "a line of the controls overlay as wide as the window, over every card");
  r.draw(s, 640, 480);
  const Image covered = r.read();
  EXPECT_LT(count(covered, {255, 0, 255}) + count(covered, {0, 255, 0}),
            count(plain, {255, 0, 255}) + count(plain, {0, 255, 0}))
      << "the overlay is painted after the cards and must cover their pictures";
}

TEST(HalfSize, EachPixelIsTheMeanOfItsTwoByTwo) {
  Image in;
  in.width = 5;  // odd: the last column's block is clamped to the edge
  in.height = 2;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 5; ++x) in.rgba.insert(in.rgba.end(), {static_cast<std::uint8_t>(10 * x + 100 * y), 0, 255, 255});
  const Image out = half_size(in);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_EQ(out.at(0, 0)[0], 55);  // (0 + 10 + 100 + 110) / 4
  EXPECT_EQ(out.at(1, 0)[0], 75);  // (20 + 30 + 120 + 130) / 4
  EXPECT_EQ(out.at(1, 0)[2], 255);
  Image one;
  one.width = one.height = 1;
  one.rgba = {9, 9, 9, 9};
  EXPECT_EQ(half_size(one).width, 1);
  EXPECT_EQ(half_size(one).at(0, 0)[0], 9);
}

}  // namespace
}  // namespace pourlab::render
