// The start card and the result screen's card (screen_cards.hpp).
#include "app/screen_cards.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "records/attempt.hpp"
#include "records/curve_target.hpp"
#include "records/records_store.hpp"
#include "view/ui_words.hpp"
#include "view/view.hpp"

namespace pourlab::app {
namespace {

using view::tr;
using view::Word;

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

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string how_it_ended(const task::Session& s, const PlayOutcome& out) {
  const std::string& r = s.finish_reason();
  const std::string& lang = s.language();
  const std::string now = fixed(s.world().time(), 1), limit = fixed(s.time_limit(), 0);
  if (r == "quit" || out.quit) return tr(Word::stopped_at, lang, {now, limit});
  if (r == "time") return tr(Word::time_ran_out, lang, {limit});
  if (r == "task") return tr(Word::finished_at, lang, {now, limit});
  return tr(Word::stopped_frames, lang, {now});
}

// The controls of an input as "key: what it does" bullets (the `?` overlay's lines).
std::vector<std::string> control_bullets(const std::string& kind, const std::string& lang) {
  std::vector<std::string> out;
  for (const auto& line : view::controls_help(kind, lang)) {
    if (line.empty()) break;  // the shared keys follow; the footer lists those
    const auto tab = line.find('\t');
    if (tab != std::string::npos) out.push_back(line.substr(0, tab) + ": " + line.substr(tab + 1));
  }
  return out;
}

}  // namespace

std::string lost_points_hint(const task::BreakdownItem& it, const std::string& lang) {
  if (!lost_points(it)) return {};
  if (!it.hint.empty()) return it.hint;
  // No hint from the task: say what was measured and what it cost, so the trainee knows
  // where the points went even when the author wrote no advice.
  std::string what = !it.note.empty() ? it.note : it.value ? it.what + " " + quantity(*it.value, it.unit) : it.what;
  return tr(Word::lost_of, lang, {what, points(*it.max - *it.points), points(*it.max)});
}

render::Card start_card(const task::Session& s, const std::string& kind) {
  render::Card c;
  const std::string& lang = s.language();
  c.kicker = tr(Word::exercise, lang);
  c.headline = s.title();
  c.headline_note = tr(Word::seconds, lang, {fixed(s.time_limit(), 0)});
  c.paragraphs.push_back(s.brief());
  if (!s.pass_rule().empty()) c.paragraphs.push_back(tr(Word::to_pass, lang, {s.pass_rule()}));
  c.hints_title = kind.empty() ? tr(Word::controls, lang) : tr(Word::controls_of, lang, {view::input_name(kind, lang)});
  c.hints = control_bullets(kind, lang);
  return c;
}

render::Card result_card(const task::Session& s, const PlayOutcome& out, const AttemptHistory* history) {
  render::Card c;
  const task::TaskScore& score = out.score;
  const std::string& lang = s.language();
  c.kicker = s.title();
  c.headline = tr(score.passed ? Word::passed : Word::not_passed, lang);
  c.tone = score.passed ? render::Tone::good : render::Tone::bad;
  c.headline_note = tr(Word::out_of_100, lang, {points(score.score)});
  c.paragraphs.push_back(how_it_ended(s, out));
  if (!s.pass_rule().empty()) c.paragraphs.push_back(tr(Word::to_pass, lang, {s.pass_rule()}));
  c.table_header = {"", tr(Word::measured, lang), tr(Word::points, lang)};
  for (const auto& it : score.breakdown) {
    std::string item = it.what;
    if (!it.note.empty()) item += " (" + it.note + ")";
    std::string pts = it.points ? points(*it.points) : "";
    if (it.points && it.max) pts += " / " + points(*it.max);
    c.table.push_back({item, it.value ? quantity(*it.value, it.unit) : "", pts});
    c.table_lost.push_back(lost_points(it));
    if (auto h = lost_points_hint(it, lang); !h.empty()) c.hints.push_back(std::move(h));
  }
  c.hints_title = c.hints.empty() ? "" : tr(Word::how_to_do_better, lang);
  if (c.hints.empty() && !score.breakdown.empty()) c.notes.push_back(tr(Word::full_points, lang));
  if (history != nullptr) {
    c.plot = history->curve;
    if (c.plot && !history->curve_vessel.empty()) c.plot->label = tr(Word::your_pour, lang, {history->curve_vessel});
    if (history->previous_best) {
      const int n = history->previous_attempts;
      c.notes.push_back(tr(n == 1 ? Word::best_before_one : Word::best_before, lang,
                           {points(*history->previous_best), std::to_string(n)}));
    } else {
      c.notes.push_back(tr(Word::first_attempt, lang));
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
    p.label = tr(Word::your_pour, "en", {target.vessel});
    h.curve_vessel = target.vessel;
    h.curve = std::move(p);
  }
  return h;
}

std::string menu_stats(const records::RecordsStore& store, const std::string& trainee, const std::filesystem::path& task,
                       const std::string& lang) {
  records::AttemptFilter f;
  f.trainee = trainee;
  f.task = task.filename().string();
  const auto attempts = store.attempts(f);
  if (attempts.empty()) return tr(Word::not_tried, lang);
  double best = 0;
  for (const auto& a : attempts) best = std::max(best, a.score);
  return tr(attempts.size() == 1 ? Word::best_in_one : Word::best_in, lang, {points(best), std::to_string(attempts.size())});
}

}  // namespace pourlab::app
