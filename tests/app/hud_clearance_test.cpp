// The HUD keeps out of the way (issue 22): every exercise of scripts/tasks, drawn at its start
// (the play HUD, and its start card) and at its result (the result card), at two window
// sizes (the default window and a larger one; at 1024 px wide and less there is no room
// beside pour_to_mark's two vessels for a card, which then goes where it covers least):
// neither the task's panel, the bubble level nor the card covers the held vessel or
// the target (a vessel with a mark), by their projected screen boxes, and during play no
// panel covers a mark's label. CPU only: the frame
// geometry and the 2D layer the renderer would draw, without a GL context.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "app/screen_cards.hpp"
#include "app/support_game.hpp"
#include "render/frame_geometry.hpp"
#include "render/hud_build.hpp"
#include "view/scene_builder.hpp"

namespace pourlab::app {
namespace {

namespace fs = std::filesystem;

struct Size {
  int w, h;
};

// The boxes the 2D layer drew for `overlay` over the session's world, against what it keeps clear.
void expect_clear(const task::Session& s, const view::Overlay& overlay, Size size, const std::string& what) {
  const auto camera = view::frame_camera(s.world(), overlay.places);
  const render::Scene scene =
      view::build_scene(s.world(), overlay, camera, view::frame_floor(s.world(), overlay.places), 0);
  const render::FrameGeometry frame = render::frame_geometry(scene, size.w, size.h);
  const auto keep = render::keep_clear_boxes(scene, frame.vessel_boxes);
  ASSERT_FALSE(keep.empty()) << what << ": no held or target vessel on screen";
  static const render::Font font(render::default_font_paths(), 18.0f, 40.0f);
  std::vector<render::Vertex2D> out;
  const auto panels = render::build_hud(scene, size.w, size.h, font, frame.labels, out, keep);
  ASSERT_FALSE(panels.empty()) << what;
  for (const auto& k : keep)
    for (const auto& p : panels)
      EXPECT_EQ(p.overlap(k), 0.0f) << what << " at " << size.w << "x" << size.h << ": a panel (" << p.x0 << ", " << p.y0
                                    << ")-(" << p.x1 << ", " << p.y1 << ") covers a vessel (" << k.x0 << ", " << k.y0
                                    << ")-(" << k.x1 << ", " << k.y1 << ")";
  // The panels and the cards keep off the marks' labels too.
  int labels = 0;
  for (const auto& l : frame.labels) {
    if (l.printed || l.cue || l.text.empty()) continue;
    ++labels;
    const render::ScreenBox k = render::mark_label_box(l, font);
    for (const auto& p : panels)
      EXPECT_EQ(p.overlap(k), 0.0f) << what << " at " << size.w << "x" << size.h << ": a panel (" << p.x0 << ", " << p.y0
                                    << ")-(" << p.x1 << ", " << p.y1 << ") covers the label " << l.text;
  }
  if (!scene.marks.empty()) {
    EXPECT_GT(labels, 0) << what << ": its mark's label is on the screen";
  }
}

class HudClearance : public ::testing::TestWithParam<std::string> {};

TEST_P(HudClearance, PanelsAndCardsCoverNeitherTheHeldVesselNorTheTarget) {
  task::SessionOptions o;
  o.task = fs::path(POURLAB_SOURCE_ROOT) / "scripts" / "tasks" / (GetParam() + ".lua");
  task::Session s(o);
  for (const Size size : {Size{1280, 720}, Size{1600, 900}}) {
    view::Overlay play = overlay_for(s);
    play.keys = "space: pause   r: start again   esc: stop and see the result   ?: controls   F3: details";
    expect_clear(s, play, size, GetParam() + " at its start");
    view::Overlay card = overlay_for(s);
    card.card = start_card(s, "mouse");
    card.keys = "space, Enter or click: start   esc: menu   ?: all controls";
    expect_clear(s, card, size, GetParam() + "'s start card");
  }
  s.set_input(s.demo_input());
  while (!s.finished()) s.run_steps(120);
  PlayOutcome out;
  out.score = s.score();
  for (const Size size : {Size{1280, 720}, Size{1600, 900}}) {
    view::Overlay result = overlay_for(s);
    result.card = result_card(s, out, nullptr);
    result.keys = "Enter: menu   r: play again   esc: menu   F3: details";
    expect_clear(s, result, size, GetParam() + "'s result");
  }
}

// A label over 60 bytes is cut to 60; a cut inside a character left half of it, drawn as
// U+FFFD at the label's end. "a" and thirty e-acutes are 61 bytes: 59 are kept, whole.
TEST(Places, ALongLabelIsCutBetweenCharacters) {
  const fs::path dir = fs::temp_directory_path() / ("pourlab-long-label-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string e30;
  for (int i = 0; i < 30; ++i) e30 += "\xc3\xa9";
  std::ofstream(dir / "t.lua") << "local task = { title = 't', brief = 'b', time_limit = 1 }\n"
                                  "function task.setup(scene)\n"
                                  "  local cup = scene:add_vessel { name = 'cup', shape = 'cylinder:r=4,h=10', held = true }\n"
                                  "  cup:add_mark(100, 'a"
                               << e30 << "')\n  scene:add_place { name = 'p', position = { 0, 0, 0 }, label = 'a" << e30
                               << "' }\nend\n"
                                  "function task.score(scene) return { score = 0, passed = false } end\n"
                                  "return task\n";
  task::SessionOptions o;
  o.task = dir / "t.lua";
  task::Session s(o);
  const view::Overlay overlay = overlay_for(s);
  fs::remove_all(dir);
  const std::string kept = "a" + e30.substr(0, 58);
  ASSERT_EQ(overlay.places.size(), 1u);
  EXPECT_EQ(overlay.places[0].label, kept);
  ASSERT_EQ(overlay.marks.size(), 1u);
  EXPECT_EQ(overlay.marks[0].label, kept);
}

// carry_soup's places (scene:add_place): the table's ring is labelled, the stove's is not,
// and the camera frames both with the bowl, so the whole carry stays on the screen.
TEST(Places, TheCarryKeepsTheStoveAndTheTableOnTheScreen) {
  task::SessionOptions o;
  o.task = fs::path(POURLAB_SOURCE_ROOT) / "scripts" / "tasks" / "carry_soup.lua";
  task::Session s(o);
  const view::Overlay overlay = overlay_for(s);
  ASSERT_EQ(overlay.places.size(), 2u);
  EXPECT_EQ(overlay.places[0].label, "");
  EXPECT_EQ(overlay.places[1].label, "table: set it here");
  const render::Scene scene = view::build_scene(s.world(), overlay, view::frame_camera(s.world(), overlay.places),
                                                view::frame_floor(s.world(), overlay.places), 0);
  ASSERT_EQ(scene.places.size(), 2u);
  const render::FrameGeometry frame = render::frame_geometry(scene, 1280, 720);
  int table_labels = 0;
  for (const auto& l : frame.labels) {
    if (l.text != "table: set it here") continue;
    ++table_labels;
    EXPECT_GT(l.x, 0);
    EXPECT_LT(l.x, 1280 - 150) << "the label beside the table's ring must fit on the screen";
    EXPECT_GT(l.y, 0);
    EXPECT_LT(l.y, 720);
  }
  EXPECT_EQ(table_labels, 1);
  // Framed on the bowl alone, the table's ring (60 cm to the right) is off the screen.
  const render::Scene bowl_only = view::build_scene(s.world(), overlay, view::frame_camera(s.world()),
                                                    view::frame_floor(s.world()), 0);
  for (const auto& l : render::frame_geometry(bowl_only, 1280, 720).labels) {
    if (l.text == "table: set it here") {
      EXPECT_GT(l.x, 1280);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Exercises, HudClearance,
                         ::testing::Values("carry_soup", "catch", "dilution", "fill_line", "ladle_soup", "pour_to_mark", "share_stock",
                                           "skim"),
                         [](const auto& test) { return test.param; });

}  // namespace
}  // namespace pourlab::app
