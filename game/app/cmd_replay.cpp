// pourlab replay FILE: plays a recorded session again and says whether it reproduced the
// recording -- the same score, ledger and state hash, bit for bit, on the same binary. With
// --task it scores the same motion under another (revised) task file instead; with
// --expected it compares with an expected result (the replay suite), and --bless rewrites
// that file (tools/rebless). Exit 0 reproduced (or, with --task, passed; with --expected,
// as expected), 1 not, 2 bad usage or input (a bad replay, a missing or changed task).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.hpp"
#include "app/session_sound.hpp"
#include "app/support_play.hpp"
#include "audio/audio.hpp"
#include "app/support_stereo.hpp"
#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/progress.hpp"
#include "core/text_quote.hpp"
#include "liquid/liquid.hpp"
#include "task/data_dir.hpp"
#include "task/replay_outcome.hpp"
#include "task/replay_session.hpp"
#include "task/session_result.hpp"
#include "task/signing.hpp"

namespace pourlab::app {
namespace {

struct ReplayArgs {
  std::string file;
  std::string task;      // --task: rescore under this file
  std::string expected;  // --expected: compare with this result file
  bool bless = false;    // --bless: rewrite --expected with this result
  bool json = false;
  view::DisplayOptions display;
  std::string audio_out;  // --audio-out FILE.wav: the replayed session's sound (docs/audio.md)
  bool mute = false;
  StereoArgs stereo;
};

// The expected result of a suite entry, or an InputError naming the file. Read under a cap
// and only from a regular file: --expected /dev/zero or a FIFO is refused at once.
nlohmann::json read_expected(const std::string& path) {
  const std::string where = escaped(path, 200);
  if (!std::filesystem::exists(path))
    throw InputError(at(where, "cannot read the expected result (run tools/rebless to make it)"));
  const std::string text = read_file(path, kMaxSmallFileBytes, "expected result");
  try {
    auto j = nlohmann::json::parse(text);
    if (!j.is_object()) throw InputError(at(where, "the expected result is not a JSON object"));
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(at(where, "byte " + std::to_string(e.byte) + ": the expected result is not valid JSON"));
  } catch (const nlohmann::json::out_of_range&) {  // 1e999: valid JSON, but no double
    throw InputError(at(where, "the expected result holds a number too large for a double (over 1.8e308)"));
  }
}

// Through a temporary file renamed over a regular file only (core/file_io.hpp).
void write_expected(const std::string& path, const nlohmann::json& outcome) {
  write_file_atomically(path, outcome.dump(2) + "\n", "expected result");
}

// --bless rewrites the replay file too (below), which is only right under the task file it
// records: checked before anything is played or written.
void check_bless_task(const ReplayArgs& a, const task::ReplayHeader& head, const std::filesystem::path& task) {
  const std::filesystem::path recorded = task::locate_recorded_task(head, a.file);
  std::error_code ec;
  if (!std::filesystem::equivalent(recorded, task, ec)) {
    throw InputError("--bless: the replay records the task " + quote(recorded.string(), 200) + " but --task names " +
                     quote(task.string(), 200) + "; a replay is blessed under its own task file only");
  }
}

// --bless (tools/rebless): the recording itself is brought up to date with the current
// engine and task -- the task hash it was replayed under and the result this replay gave --
// so a plain `pourlab replay FILE` reproduces it (issue 23: the suite's stored results had
// predated the engine, and only --expected runs passed). Samples, seed, dt, input and the
// result's other fields stay as recorded. The file is written unsigned: a tool rewrote it,
// no session of this installation produced it.
void rebless_recording(const std::string& path, task::Replay recording, std::uint64_t task_hash,
                       const nlohmann::json& replayed) {
  recording.header.task_hash = task_hash;
  // Only what a replay must reproduce moves; the rest (input, frames, title) is the session's.
  const nlohmann::json outcome = task::replay_outcome(replayed);  // kept: items() does not own it
  for (const auto& [key, value] : outcome.items()) recording.header.result[key] = value;
  if (recording.header.result.contains("task_hash")) recording.header.result["task_hash"] = task::hex64(task_hash);
  task::save_replay(recording, path);
}

// The recorded pauses for --json: [{"at_s": session time, "seconds": how long}].
nlohmann::json pauses_json(const std::vector<task::ReplayPause>& pauses, double dt) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : pauses) out.push_back({{"at_s", static_cast<double>(p.at_sample) * dt}, {"seconds", p.seconds}});
  return out;
}

// "paused 2 times, 5.5 s in all: at 3.2 s for 2.0 s, at 9.0 s for 3.5 s" (the first five).
std::string pauses_text(const std::vector<task::ReplayPause>& pauses, double dt) {
  double total = 0;
  for (const auto& p : pauses) total += p.seconds;
  char buf[96];
  std::snprintf(buf, sizeof buf, "paused %zu %s, %.1f s in all:", pauses.size(), pauses.size() == 1 ? "time" : "times", total);
  std::string out = buf;
  for (std::size_t i = 0; i < pauses.size() && i < 5; ++i) {
    std::snprintf(buf, sizeof buf, "%s at %.1f s for %.1f s", i ? "," : "", static_cast<double>(pauses[i].at_sample) * dt,
                  pauses[i].seconds);
    out += buf;
  }
  if (pauses.size() > 5) out += ", ...";
  return out;
}

// The recorded result's "touch" (what the gamepad's motors were sent), or null without one.
const nlohmann::json* touch_of(const nlohmann::json& recorded) {
  if (!recorded.is_object() || !recorded.contains("touch") || !recorded["touch"].is_object()) return nullptr;
  return &recorded["touch"];
}

// "touch: 14 pulses, 2.35 s of rumble, peak 0.62 (sent to the gamepad while it was played)".
std::string touch_text(const nlohmann::json& t) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "touch: %ld pulses, %.2f s of rumble, peak %.2f (sent to the gamepad while it was played)",
                t.value("pulses", 0L), t.value("on_s", 0.0), t.value("peak", 0.0));
  return buf;
}

// The pose ages (docs/replay-format.md, "Pose ages") for --json and in words.
nlohmann::json pose_ages_json(const std::vector<task::ReplayPoseAge>& ages) {
  const auto s = task::summarize_pose_ages(ages);
  return {{"frames", s.frames}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}};
}
std::string pose_ages_text(const std::vector<task::ReplayPoseAge>& ages) {
  const auto s = task::summarize_pose_ages(ages);
  char buf[160];
  std::snprintf(buf, sizeof buf, "pose age at the swap: median %.1f ms, 95th percentile %.1f ms, at most %.1f ms (%zu frames)",
                s.median, s.p95, s.max, s.frames);
  return buf;
}

// Plays the replay's samples: headless as fast as the machine goes (with progress on a
// terminal); with pictures two slots a frame (1/60 s of simulation, as play does offscreen);
// in a window paced by the wall clock, where the trainee's pauses are held for as long as
// they lasted ("paused here by the trainee" on screen). The result does not depend on which:
// the replay hands out one sample per slot, in order, whatever the frame rate. Returns the
// frames (paused ones not counted, as play counts them).
// With `on_frame` (the sound), headless too goes a frame (two slots) at a time, calling it
// after each, as play does headless: the replay's WAV is the recorded play's, byte for byte.
long play_replay(task::Session& session, const task::ReplayInput& input, view::Display* display,
                 const std::string& end_reason, const std::vector<task::ReplayPause>& pauses,
                 const std::function<void(const task::Session&)>& on_frame) {
  if (display == nullptr || !display->wants_frame()) {
    Progress progress("replay", input.size());
    while (!session.finished() && !input.finished()) {
      task::run_replay_slots(session, input, on_frame ? 2 : 600, end_reason);
      if (on_frame) on_frame(session);
      progress.update(input.position());
    }
    task::run_replay_slots(session, input, 0, end_reason);  // ends a session the samples outlast
    return (input.position() + 1) / 2;
  }
  const bool paced = display->describe() == "window";
  const double dt = session.world().def().dt;
  const int cap = session.world().def().max_catch_up_steps;
  using Clock = std::chrono::steady_clock;
  auto last = Clock::now();
  double owed = 0;
  bool paused = false;
  long frames = 0;
  std::size_t next_pause = 0;
  std::optional<Clock::time_point> held_until;  // a recorded pause being shown
  std::string held_note;
  while (!session.finished()) {
    long slots = 2;
    if (paced) {
      const auto now = Clock::now();
      if (held_until && now >= *held_until) held_until.reset();
      if (!held_until && next_pause < pauses.size() && pauses[next_pause].at_sample <= input.position()) {
        const double seconds = pauses[next_pause++].seconds;
        held_until = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
        char note[96];
        std::snprintf(note, sizeof note, "paused here by the trainee for %.1f s", seconds);
        held_note = note;
      }
      owed += paused || held_until ? 0.0 : std::chrono::duration<double>(now - last).count();
      last = now;
      slots = std::min<long>(static_cast<long>(std::floor(owed / dt)), cap);
      owed = slots == cap ? 0.0 : owed - static_cast<double>(slots) * dt;
      // Never past the next pause: it is shown at the very sample it came before.
      if (next_pause < pauses.size()) slots = std::min(slots, std::max(0L, pauses[next_pause].at_sample - input.position()));
      if (slots == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const bool still = paused || held_until.has_value();
    if (!still) task::run_replay_slots(session, input, slots, end_reason);
    auto overlay = overlay_for(session);
    overlay.paused = still;
    if (held_until) overlay.messages.push_back(held_note);
    overlay.times.drawing = display->last_drawing_ms();
    const auto c = display->present(session.world(), overlay);
    if (on_frame && !still) on_frame(session);
    if (!still) ++frames;
    if (c.pause_toggled) paused = !paused;
    if (c.quit || c.back) {
      session.end("quit");
      break;
    }
  }
  return frames;
}

int run_replay(const ReplayArgs& a) {
  // Everything that can be wrong with the input is found before anything is written.
  const std::string text = task::read_replay_text(a.file);
  const task::Replay recording = task::decode_replay(text, escaped(a.file, 200));
  const auto& head = recording.header;
  // Whether this installation wrote the file as it is (task/signing.hpp).
  const task::SignatureCheck signature =
      task::verify(task::load_key(), task::split_signature(text).content, recording.signature);
  const bool rescore = !a.task.empty();
  if (a.bless && a.expected.empty()) throw InputError("--bless: needs --expected FILE (the result to rewrite)");
  const nlohmann::json expected =
      a.expected.empty() || a.bless ? nlohmann::json() : read_expected(a.expected);

  task::SessionOptions opts;
  opts.task = rescore ? std::filesystem::path(a.task) : task::locate_recorded_task(head, a.file);
  if (a.bless) check_bless_task(a, head, opts.task);
  opts.seed = head.seed;
  task::Session session(opts);
  if (!rescore && session.task_hash() != head.task_hash) {
    throw InputError(at(escaped(a.file, 200), "the task " + quote(head.task_file, 200) +
                                                  " has changed since the recording (its hash is " +
                                    task::hex64(session.task_hash()) + ", the recording's " +
                                    task::hex64(head.task_hash) +
                                    "): score the motion under the new file with --task " +
                                    opts.task.generic_string()));
  }
  if (session.world().def().dt != head.dt) {
    throw InputError(at(escaped(a.file, 200), "recorded at dt = " + std::to_string(head.dt) + " s but the task steps at " +
                                    std::to_string(session.world().def().dt) +
                                    " s: the samples would not line up with the steps"));
  }
  auto input = std::make_unique<task::ReplayInput>(recording.samples, a.file, recording.header.controls);
  const task::ReplayInput& in = *input;
  std::unique_ptr<view::Display> display;
  if (a.display.mode == view::DisplayMode::window || a.display.wants_pictures())
    display = view::Display::open(a.display);
  session.set_input(std::move(input));
  // The sound: a WAV with --audio-out (the recorded seed, so the recorded play's bytes); in a
  // window the device too, unless --mute.
  const auto sound = session_sound_for(a.audio_out, display && display->describe() == "window", a.mute, head.seed);
  std::function<void(const task::Session&)> on_frame;
  if (sound) on_frame = [&sound](const task::Session& s) { sound->frame(s.world()); };

  // A recording stopped before the task's end (--frames, the window closed) stops there.
  const std::string recorded_end = head.result.value("finished", std::string());
  const std::string end_reason = recorded_end == "quit" ? "quit" : "frames";
  const long frames = play_replay(session, in, display.get(), end_reason, recording.pauses, on_frame);
  if (sound) sound->finish();
  const task::TaskScore score = session.score();
  if (display) {
    auto overlay = overlay_for(session);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f / 100 %s", score.score, score.passed ? "passed" : "not passed");
    overlay.score = buf;
    display->close(session.world(), overlay);
  }

  nlohmann::json result = task::session_json(session, score, frames);
  const nlohmann::json replayed = result;  // before the fields below are added
  const auto differences = task::outcome_differences(head.result, result);
  result["recorded"] = head.result;
  result["matches"] = differences.empty();
  result["differences"] = differences;
  result["signed"] = task::signed_json(signature);
  if (!recording.pauses.empty()) result["pauses"] = pauses_json(recording.pauses, head.dt);
  if (!recording.pose_ages.empty()) result["pose_age_ms"] = pose_ages_json(recording.pose_ages);
  if (rescore) {
    result["rescored"] = {{"task", session.task_file()},
                          {"task_hash", task::hex64(session.task_hash())},
                          {"recorded_task", head.task_file},
                          {"recorded_task_hash", task::hex64(head.task_hash)}};
  }
  std::vector<std::string> vs_expected;
  if (!a.expected.empty()) {
    const nlohmann::json old = a.bless ? (std::filesystem::exists(a.expected) ? read_expected(a.expected)
                                                                               : nlohmann::json::object())
                                       : expected;
    vs_expected = task::outcome_differences(old, result);
    result["expected"] = {{"file", a.expected}, {"matches", vs_expected.empty()}, {"differences", vs_expected}};
    if (a.bless) write_expected(a.expected, task::replay_outcome(result));
  }
  const bool recording_moved = !differences.empty() || session.task_hash() != head.task_hash;
  if (a.bless && recording_moved) rebless_recording(a.file, recording, session.task_hash(), replayed);

  // What the gamepad's motors were sent while it was played (docs/replay-format.md, "Touch"):
  // the recording's own, since a replay has no gamepad to send to.
  if (const auto* t = touch_of(head.result)) result["touch"] = *t;
  if (a.json) {
    std::cout << result.dump(2) << "\n";
  } else {
    std::cout << "replay of " << a.file << ": " << recording.samples.size() << " samples, seed " << head.seed
              << ", " << escaped(head.input) << " input, recorded by pourlab " << escaped(head.engine) << "\n"
              << task::signed_text(signature) << "\n";
    if (!recording.pauses.empty()) std::cout << pauses_text(recording.pauses, head.dt) << "\n";
    if (!recording.pose_ages.empty()) std::cout << pose_ages_text(recording.pose_ages) << "\n";
    if (const auto* t = touch_of(head.result)) std::cout << touch_text(*t) << "\n";
    if (rescore) {
      std::cout << "rescored under " << session.task_file() << " (hash " << task::hex64(session.task_hash())
                << "); the recording was of " << head.task_file << " (hash " << task::hex64(head.task_hash)
                << ")\n";
    }
    std::cout << task::session_report(session, score, frames);
    if (differences.empty()) {
      std::cout << "matches the recording: same score, ledger and state hash " << result["state_hash"].get<std::string>()
                << "\n";
    } else {
      std::cout << "differs from the recording:\n";
      for (const auto& d : differences) std::cout << "  " << d << "\n";
    }
    if (a.bless) {
      std::cout << "rewrote " << a.file << ": "
                << (recording_moved ? "its recorded result and task hash are this replay's" : "unchanged") << "\n";
    }
    if (!a.expected.empty()) {
      std::cout << (a.bless ? "blessed " : "expected ") << a.expected << ": "
                << (vs_expected.empty() ? "unchanged" : (a.bless ? "moved:" : "differs:")) << "\n";
      for (const auto& d : vs_expected) std::cout << "  " << d << "\n";
    }
  }
  if (!a.expected.empty()) return a.bless || vs_expected.empty() ? 0 : 1;
  if (rescore) return score.passed ? 0 : 1;
  return differences.empty() ? 0 : 1;
}

}  // namespace

void register_replay(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Play a recorded session (pourlab play --record FILE) again and check it reproduces the\n"
      "recorded score, ledger and state hash. Exit 0 reproduced, 1 not, 2 bad input; with --task,\n"
      "0 passed / 1 not passed; with --expected, 0 as expected / 1 not.");
  cmd->add_option("file", args->file, "The replay file (docs/replay-format.md)")->required();
  cmd->add_option("--task", args->task,
                  "Score the recorded motion under this task file instead of the recorded one "
                  "(e.g. a revised version of it)");
  cmd->add_option("--expected", args->expected,
                  "Compare with this expected result (JSON: score, passed, breakdown, ledger, state_hash, "
                  "...) instead of exiting on the recording's");
  cmd->add_flag("--bless", args->bless,
                "Rewrite --expected with this replay's result, and the replay's own recorded result and task "
                "hash, so plain `pourlab replay FILE` reproduces it (tools/rebless)");
  cmd->add_flag("--json", args->json,
                "Print one JSON object: what pourlab play --json prints, plus recorded (the recording's "
                "result) and matches");
  view::add_display_options(*cmd, args->display);
  add_sound_options(*cmd, args->audio_out, args->mute);
  add_stereo_options(*cmd, args->stereo);
  cmd->callback([args, &selected] {
    selected.run = [args] {
      if (!args->audio_out.empty()) audio::check_wav_path(args->audio_out, "--audio-out");
      if (args->stereo.head_station != 0)
        throw InputError("replay: --head-station needs a live tracker (pourlab play --input tracker:PORT); a replay "
                         "keeps no head");
      args->display.stereo = resolve_stereo(args->stereo, task::data_dir().string());
      return run_replay(*args);
    };
    selected.json = &args->json;
  });
}

}  // namespace pourlab::app
