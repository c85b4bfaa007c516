#pragma once
// The game's own words -- menu, HUD, start and result cards, keys, sign-in -- in English and
// Japanese, from one table (ui_words.inc), so a screen never carries a literal a trainee reads:
//   card.headline = tr(Word::passed, session.language());
//   keys = tr(Word::best_in, lang, {"82", "3"});   // "best 82 / 100 in 3 attempts"
// A language without a column (fr) gets English, as a task's table of languages does.
#include <initializer_list>
#include <string>
#include <string_view>

namespace pourlab::view {

enum class Word {
#define X(id, en, ja) id,
#include "view/ui_words.inc"
#undef X
};

/// The languages the game's words are written in, in the table's column order.
inline constexpr std::string_view kUiLanguages[] = {"en", "ja"};

/// `word` in `language` (English for a language the table has no column for), with {1}, {2},
/// ... replaced by `args` in order.
std::string tr(Word word, std::string_view language, std::initializer_list<std::string_view> args = {});

/// The language the environment asks for, as `--lang` defaults to it: the first of LC_ALL,
/// LC_MESSAGES and LANG that is set and not empty, cut to its language ("ja_JP.UTF-8" ->
/// "ja"); "en" for none, "C" or "POSIX".
std::string language_from_environment();
/// The same from the three values (tests; an absent variable is null).
std::string language_from_locale(const char* lc_all, const char* lc_messages, const char* lang);

}  // namespace pourlab::view
