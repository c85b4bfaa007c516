#include "task/session_result.hpp"

#include <cstdio>

#include "task/replay_file.hpp"

namespace pourlab::task {
namespace {

nlohmann::json account_json(const liquid::LedgerAccount& a) {
  return {{"initial", liquid::to_cc(a.initial)},       {"emitted", liquid::to_cc(a.emitted)},
          {"in_vessels", liquid::to_cc(a.in_vessels)}, {"in_flight", liquid::to_cc(a.in_flight)},
          {"drained", liquid::to_cc(a.drained)},       {"spilled", liquid::to_cc(a.spilled)},
          {"error", liquid::to_cc(a.error())}};
}

}  // namespace

nlohmann::json ledger_json(const liquid::World& world) {
  const liquid::Ledger led = world.ledger();
  nlohmann::json j = account_json(led.total);
  liquid::Quanta caught = 0, poured = 0;
  for (const auto& f : led.vessels) {
    caught += f.caught;
    poured += f.poured_out;
  }
  j["caught"] = liquid::to_cc(caught);
  j["poured"] = liquid::to_cc(poured);
  // A flowing body's column (docs/flow.md) only where there is one: every other result, and
  // so every replay's expected JSON, is as before issue 19.
  if (!led.bodies.empty()) j["in_bodies"] = liquid::to_cc(led.total.in_bodies);
  nlohmann::json kinds = nlohmann::json::object();
  for (std::size_t k = 0; k < led.kinds.size(); ++k) {
    nlohmann::json one = account_json(led.kinds[k]);
    liquid::Quanta kind_caught = 0, kind_poured = 0;
    for (const auto& f : led.vessels) {
      kind_caught += f.caught_by_kind.at(k);
      kind_poured += f.poured_out_by_kind.at(k);
    }
    one["caught"] = liquid::to_cc(kind_caught);
    one["poured"] = liquid::to_cc(kind_poured);
    kinds[world.kinds()[k].name] = std::move(one);
  }
  j["by_kind"] = std::move(kinds);
  return j;
}

nlohmann::json session_json(const Session& s, const TaskScore& score, long frames) {
  const liquid::World& w = s.world();
  nlohmann::json vessels = nlohmann::json::object();
  for (std::size_t i = 0; i < w.vessel_count(); ++i) {
    const auto st = w.vessel(w.vessel_id(i));
    vessels[st.name] = {{"volume", st.volume_cc}, {"level", st.level}};
  }
  return {{"task", s.task_file()},
          {"title", s.title()},
          {"score", score.score},
          {"passed", score.passed},
          {"breakdown", breakdown_json(score.breakdown)},
          {"ledger", ledger_json(w)},
          {"vessels", std::move(vessels)},
          {"frames", frames},
          {"steps", s.steps()},
          {"time", w.time()},
          {"finished", s.finish_reason()},
          {"sim_ms_per_step", s.sim_ms_per_step()},
          {"script_ms_per_step", s.script_ms_per_step()},
          {"seed", s.seed()},
          {"input", s.input() ? s.input()->name() : std::string("none")},
          {"task_hash", hex64(s.task_hash())},
          {"state_hash", hex64(w.state_hash())}};
}

std::string session_report(const Session& s, const TaskScore& score, long frames) {
  const liquid::World& w = s.world();
  char buf[256];
  std::string out;
  const char* ended = s.finish_reason() == "time"   ? "time up"
                      : s.finish_reason() == "task" ? "finished by the task"
                      : s.finish_reason() == "quit" ? "abandoned: stopped before the end (esc, or the window closed)"
                                                    : "stopped before the end (--frames)";
  std::snprintf(buf, sizeof buf, "%s: %s -- score %.1f/100 (%.1f s of %.0f s, %s; %s input)\n", s.title().c_str(),
                score.passed ? "PASSED" : "NOT PASSED", score.score, w.time(), s.time_limit(), ended,
                s.input() ? s.input()->name().c_str() : "no");
  out += buf;
  for (const auto& line : breakdown_lines(score.breakdown)) out += line + "\n";
  const liquid::Ledger led = w.ledger();
  const auto& a = led.total;
  std::snprintf(buf, sizeof buf,
                "liquid: %.1f cc at the start + %.1f cc from taps = %.1f cc in vessels + %.1f in flight + %.1f "
                "spilled + %.1f drained\n",
                liquid::to_cc(a.initial), liquid::to_cc(a.emitted), liquid::to_cc(a.in_vessels),
                liquid::to_cc(a.in_flight), liquid::to_cc(a.spilled), liquid::to_cc(a.drained));
  out += buf;
  if (!led.bodies.empty()) {
    // The line above then leaves out the bodies' liquid: say where it is.
    std::snprintf(buf, sizeof buf, "        + %.1f cc in flowing bodies\n", liquid::to_cc(a.in_bodies));
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "%ld frames, %ld steps, %.3f ms per step\n", frames, s.steps(), s.sim_ms_per_step());
  out += buf;
  return out;
}

}  // namespace pourlab::task
