#pragma once
// The cards of the game's screens (docs/rendering.md, "Screens"): what the start card and
// the result screen say, built from the session and its score as plain render::Card data,
// and the generic hint for a breakdown item that lost points when the task gave none.
#include <filesystem>
#include <optional>
#include <string>

#include "app/support_play.hpp"
#include "render/render.hpp"

namespace pourlab::records {
struct Attempt;
class RecordsStore;
}  // namespace pourlab::records

namespace pourlab::app {

/// With training records on: this attempt's pour curve and the trainee's history on the
/// exercise before it, for the result screen.
struct AttemptHistory {
  std::string trainee;
  std::optional<render::CardPlot> curve;  // the target vessel against time, with its mark
  std::string curve_vessel;               // its name, for the plot's label in the card's language
  std::optional<double> previous_best;    // best score of the attempts before this one
  int previous_attempts = 0;
};

/// Before the exercise runs: its title, brief, pass rule and the controls of `input_kind`.
/// The cards' own words are in the session's language (view/ui_words.hpp).
render::Card start_card(const task::Session& session, const std::string& input_kind);

/// After it: passed or not, the breakdown as a table, the pass rule, a hint per item that
/// lost points, how it ended, and (with records) the pour curve and the previous best.
render::Card result_card(const task::Session& session, const PlayOutcome& outcome, const AttemptHistory* history);

/// How to earn back what an item lost: its `hint`, else one made from the item ("12 cc over
/// the 200 cc mark: lost 7 of 20"); empty when it lost nothing (or has no points to lose).
std::string lost_points_hint(const task::BreakdownItem& item, const std::string& language = "en");

/// The history of `attempt`'s trainee on its task before it (the store already holds it).
AttemptHistory attempt_history(const records::RecordsStore& store, const records::Attempt& attempt);

/// The menu card's line for `trainee` on `task`: "best 82 / 100 in 3 attempts", or "not
/// tried yet".
std::string menu_stats(const records::RecordsStore& store, const std::string& trainee, const std::filesystem::path& task,
                       const std::string& language = "en");

}  // namespace pourlab::app
