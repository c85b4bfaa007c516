// The sign-in screen (screen_sign_in.hpp).
#include "app/screen_sign_in.hpp"

#include <thread>

#include "liquid/liquid.hpp"
#include "records/trainee_name.hpp"
#include "view/ui_words.hpp"

namespace pourlab::app {

std::string erase_characters(std::string text, int count) {
  for (int i = 0; i < count && !text.empty(); ++i) {
    // Drop continuation bytes (10xxxxxx) and then the lead byte: one code point.
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
    if (!text.empty()) text.pop_back();
  }
  return text;
}

std::optional<std::string> sign_in_screen(view::Display& display, const std::vector<std::string>& trainees,
                                          std::chrono::milliseconds frame, const std::string& language) {
  const liquid::World blank;
  std::string typed, problem;
  int chosen = 0;  // 0: the new name being typed; i > 0: trainees[i - 1]
  const int n = static_cast<int>(trainees.size()) + 1;
  display.begin_scene();
  while (true) {
    view::Overlay hud;
    hud.screen = "sign-in";
    hud.language = language;
    hud.title = view::tr(view::Word::who_is_training, language);
    hud.show_time = false;
    hud.menu_heading = hud.title;
    render::MenuItem fresh;
    fresh.title = view::tr(view::Word::new_trainee, language, {typed});
    fresh.brief = problem.empty() ? view::tr(view::Word::type_your_name, language) : view::tr(view::Word::that_name, language, {problem});
    fresh.broken = !problem.empty();
    fresh.chosen = chosen == 0;
    hud.menu.push_back(std::move(fresh));
    for (int i = 1; i < n; ++i) {
      render::MenuItem t;
      t.title = trainees[static_cast<std::size_t>(i - 1)];
      t.chosen = chosen == i;
      hud.menu.push_back(std::move(t));
    }
    hud.keys = view::tr(view::Word::keys_sign_in, language);
    const auto c = display.present(blank, hud);
    if (c.quit || c.back) return std::nullopt;
    if (!c.text.empty() || c.erase > 0) {
      typed = erase_characters(typed, c.erase) + c.text;
      problem.clear();
      chosen = 0;
    }
    if (c.up) chosen = (chosen + n - 1) % n;
    if (c.down) chosen = (chosen + 1) % n;
    if (c.select) {
      if (chosen > 0) return trainees[static_cast<std::size_t>(chosen - 1)];
      problem = records::trainee_name_problem(typed);
      if (problem.empty()) return typed;
    }
    std::this_thread::sleep_for(frame);
  }
}

}  // namespace pourlab::app
