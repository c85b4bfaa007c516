// The start card and the result screen's card (screen_cards.hpp).
#include "app/screen_cards.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "records/attempt.hpp"
#include "records/curve_target.hpp"
#include "records/records_store.hpp"
#include "view/view.hpp"

namespace pourlab::app {
namespace {

// A quantity as a trainee reads it: whole numbers whole ("3 dips", "0 cc"), volumes to 0.1 cc,
// small ratios with their digits.
std::string quantity(double v, const std::string& unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, v == std::floor(v) ? "%.0f" : std::abs(v) < 10 ? "%.2f" : "%.1f", v);
  std::string s = buf;
  if (!unit.empty()) s += " " + unit;
  return s;
}

// Points without a pointless ".0": "7", "42.5".
std::string points(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::abs(v - std::round(v)) < 0.05 ? "%.0f" : "%.1f", v);
  return buf;
}

bool lost_points(const task::BreakdownItem& it) { return it.points && it.max && *it.points < *it.max - 0.05; }

std::string how_it_ended(const task::Session& s, const PlayOutcome& out) {
  char buf[160];
  const std::string& r = s.finish_reason();
  if (r == "quit" || out.quit) {
    std::snprintf(buf, sizeof buf,
                  "You stopped at %.1f s of %.0f s: scored as it stood, and kept as an abandoned attempt.",
                  s.world().time(), s.time_limit());
  } else if (r == "time") {
    std::snprintf(buf, sizeof buf, "The time ran out (%.0f s).", s.time_limit());
  } else if (r == "task") {
    std::snprintf(buf, sizeof buf, "Finished at %.1f s of %.0f s.", s.world().time(), s.time_limit());
  } else {
    std::snprintf(buf, sizeof buf, "Stopped at %.1f s (--frames).", s.world().time());
  }
  return buf;
}

// The controls of an input as "key: what it does" bullets (the `?` overlay's lines).
std::vector<std::string> control_bullets(const std::string& kind, const std::vector<task::ControlDecl>& controls) {
  std::vector<std::string> out;
  for (const auto& line : view::controls_help(kind, controls)) {
    if (line.empty()) break;  // the shared keys follow; the footer lists those
    const auto tab = line.find('\t');
    if (tab != std::string::npos) out.push_back(line.substr(0, tab) + ": " + line.substr(tab + 1));
  }
  return out;
}

}  // namespace

std::string lost_points_hint(const task::BreakdownItem& it) {
  if (!lost_points(it)) return {};
  if (!it.hint.empty()) return it.hint;
  // No hint from the task: say what was measured and what it cost, so the trainee knows
  // where the points went even when the author wrote no advice.
  std::string what = !it.note.empty() ? it.note : it.value ? it.what + " " + quantity(*it.value, it.unit) : it.what;
  return what + ": lost " + points(*it.max - *it.points) + " of " + points(*it.max);
}

render::Card start_card(const task::Session& s, const std::string& kind) {
  render::Card c;
  c.kicker = "Exercise";
  c.headline = s.title();
  char limit[32];
  std::snprintf(limit, sizeof limit, "%.0f s", s.time_limit());
  c.headline_note = limit;
  c.paragraphs.push_back(s.brief());
  if (!s.pass_rule().empty()) c.paragraphs.push_back("To pass: " + s.pass_rule());
  c.hints_title = kind.empty() ? "Controls" : "Controls (" + kind + ")";
  c.hints = control_bullets(kind, s.controls());
  return c;
}

render::Card result_card(const task::Session& s, const PlayOutcome& out, const AttemptHistory* history) {
  render::Card c;
  const task::TaskScore& score = out.score;
  c.kicker = s.title();
  c.headline = score.passed ? "Passed" : "Not passed";
  c.tone = score.passed ? render::Tone::good : render::Tone::bad;
  c.headline_note = points(score.score) + " / 100";
  c.paragraphs.push_back(how_it_ended(s, out));
  if (!s.pass_rule().empty()) c.paragraphs.push_back("To pass: " + s.pass_rule());
  c.table_header = {"", "measured", "points"};
  for (const auto& it : score.breakdown) {
    std::string item = it.what;
    if (!it.note.empty()) item += " (" + it.note + ")";
    std::string pts = it.points ? points(*it.points) : "";
    if (it.points && it.max) pts += " / " + points(*it.max);
    c.table.push_back({item, it.value ? quantity(*it.value, it.unit) : "", pts});
    c.table_lost.push_back(lost_points(it));
    if (auto h = lost_points_hint(it); !h.empty()) c.hints.push_back(std::move(h));
  }
  c.hints_title = c.hints.empty() ? "" : "How to do better";
  if (c.hints.empty() && !score.breakdown.empty()) c.notes.push_back("Every item earned its full points.");
  if (history != nullptr) {
    c.plot = history->curve;
    char buf[160];
    if (history->previous_best) {
      std::snprintf(buf, sizeof buf, "Your best before: %s / 100 over %d attempt%s.", points(*history->previous_best).c_str(),
                    history->previous_attempts, history->previous_attempts == 1 ? "" : "s");
      c.notes.push_back(buf);
    } else {
      c.notes.push_back("Your first attempt at this exercise.");
    }
  }
  return c;
}

AttemptHistory attempt_history(const records::RecordsStore& store, const records::Attempt& attempt) {
  AttemptHistory h;
  h.trainee = attempt.trainee;
  records::AttemptFilter f;
  f.trainee = attempt.trainee;
  f.task = attempt.task;
  for (const auto& a : store.attempts(f)) {
    if (a.id == attempt.id) continue;
    ++h.previous_attempts;
    if (!h.previous_best || a.score > *h.previous_best) h.previous_best = a.score;
  }
  const records::TargetSeries target = records::target_series(attempt.curve);
  if (target.t.size() >= 2) {
    render::CardPlot p;
    p.t = target.t;
    p.value = target.volume;
    if (!target.marks.empty()) p.mark = target.marks.front().first;
    p.label = "Your pour: the " + target.vessel + " (cc) against time";
    h.curve = std::move(p);
  }
  return h;
}

std::string menu_stats(const records::RecordsStore& store, const std::string& trainee, const std::filesystem::path& task) {
  records::AttemptFilter f;
  f.trainee = trainee;
  f.task = task.filename().string();
  const auto attempts = store.attempts(f);
  if (attempts.empty()) return "not tried yet";
  double best = 0;
  for (const auto& a : attempts) best = std::max(best, a.score);
  return "best " + points(best) + " / 100 in " + std::to_string(attempts.size()) + (attempts.size() == 1 ? " attempt" : " attempts");
}

}  // namespace pourlab::app
