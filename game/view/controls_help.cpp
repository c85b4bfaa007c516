// The `?` overlay's lines (view.hpp, controls_help): what each input's hand does, then the
// keys every screen shares, in the words of ui_words.inc. A tab splits a line into its key
// and what it does (the renderer draws them as two columns). The mouse and gamepad figures
// are window_input.hpp's gains.
#include <string>
#include <vector>

#include "view/ui_words.hpp"
#include "view/view.hpp"

namespace pourlab::view {

std::string input_name(const std::string& kind, const std::string& lang) {
  if (kind == "mouse") return tr(Word::input_mouse, lang);
  if (kind == "gamepad") return tr(Word::input_gamepad, lang);
  if (kind == "tracker") return tr(Word::input_tracker, lang);
  if (kind == "opentrack") return "opentrack";  // a name, the same in every language
  if (kind == "demo") return tr(Word::input_demo, lang);
  if (kind == "replay") return tr(Word::input_replay, lang);
  return kind;
}

std::vector<std::string> controls_help(const std::string& kind, const std::string& lang) {
  std::vector<Word> words;
  if (kind == "mouse") {
    words = {Word::mouse_drag, Word::mouse_wheel, Word::mouse_tilt, Word::level_again};
  } else if (kind == "gamepad") {
    words = {Word::pad_left, Word::pad_right, Word::pad_triggers, Word::pad_a, Word::pad_start};
  } else if (kind == "tracker" || kind == "opentrack") {
    words = {Word::tracker_cup, Word::tracker_c, Word::tracker_lost};
  } else if (kind == "demo") {
    words = {Word::demo_cup, Word::demo_play};
  } else if (kind == "replay") {
    words = {Word::replay_cup};
  }
  const bool known = !words.empty();
  std::vector<std::string> out = {known ? tr(Word::controls_colon, lang, {input_name(kind, lang)}) : tr(Word::controls, lang)};
  for (Word w : words) out.push_back(tr(w, lang));
  out.push_back("");
  for (Word w : {Word::key_space, Word::key_r, Word::key_esc, Word::key_help, Word::key_console, Word::key_f3}) out.push_back(tr(w, lang));
  return out;
}

}  // namespace pourlab::view
