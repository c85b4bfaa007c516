// pourlab records: the training records (docs/records.md). Without a subcommand, the attempts
// (a table, or --json one object {"attempts": [...]}); `records merge OTHER` brings another
// station's records in; `records rescore` re-scores stored replays under a (revised) task and
// shows what moved, changing nothing unless --apply; `records export` gives xAPI statements
// (a file, a Learning Record Store). Exit 0 ok, 2 bad usage or a bad file.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "core/file_io.hpp"
#include "records/attempt_signing.hpp"
#include "records/course_script.hpp"
#include "records/display_width.hpp"
#include "records/lrs_client.hpp"
#include "records/records_store.hpp"
#include "records/replay_files.hpp"
#include "records/rescore.hpp"
#include "records/xapi_statement.hpp"

namespace pourlab::app {
namespace {

struct RecordsArgs {
  std::string records;  // --records FILE
  std::string trainee, task, course;
  bool json = false;
  std::string other;     // merge OTHER
  std::string rescore_task;  // rescore --task FILE
  bool apply = false;    // rescore --apply
  std::string xapi_file;  // export --xapi FILE.json
  std::string lrs;        // export --lrs URL
  std::string home_page = records::kDefaultXapiHomePage;  // export --home-page URL
};

std::filesystem::path records_path(const RecordsArgs& a) {
  return a.records.empty() ? records::default_records_path() : std::filesystem::path(a.records);
}

records::AttemptFilter filter_of(const RecordsArgs& a) {
  records::AttemptFilter f;
  f.trainee = a.trainee;
  f.task = a.task;
  return f;
}

// A column of the table: what a person typed, escaped (no control characters reach the
// terminal), cut and padded to `width` columns of the terminal (not bytes: "Zoë", "李").
std::string cell(const std::string& text, std::size_t width) { return records::terminal_cell(text, width); }

// The table's word for records::Attempt::signature.
const char* signed_word(const std::string& signature) {
  return signature == records::kSignatureValid ? "yes" : signature == records::kSignatureUnknownKey ? "other" : "no";
}

// --course: where each trainee (or --trainee) stands in the course -- a table of each step's
// best score, attempts and whether it is passed (a locked step shows "locked"), and the
// next exercise; --json the same as one object (records/course.hpp, standings_json).
int show_course(const RecordsArgs& a) {
  const records::Course course = records::load_course(records::course_file(a.course));
  const auto store = records::RecordsStore::open_for_reading(records_path(a));
  const auto standings = records::course_standings(store, course, a.trainee);
  if (a.json) {
    std::cout << records::standings_json(course, standings).dump(2) << "\n";
    return 0;
  }
  std::cout << escaped(course.title, 200) << " (" << course.name << ", " << course.steps.size() << " exercises)\n";
  std::string head = cell("trainee", 24);
  for (const auto& s : course.steps)
    head += "  " + cell(s.task_name + " (" + std::to_string(static_cast<int>(s.pass_mark)) + ")", 18);
  std::cout << head << "  next\n";
  for (const auto& st : standings) {
    std::string row = cell(st.trainee, 24);
    for (std::size_t i = 0; i < st.steps.size(); ++i) {
      const records::StepStanding& s = st.steps[i];
      char buf[64];
      if (!s.unlocked && s.attempts == 0)
        std::snprintf(buf, sizeof buf, "locked");
      else if (!s.best)
        std::snprintf(buf, sizeof buf, "-  x%zu", s.attempts);
      else
        std::snprintf(buf, sizeof buf, "%.1f x%zu %s", *s.best, s.attempts, s.passed ? "passed" : "");
      row += "  " + cell(buf, 18);
    }
    std::cout << row << "  " << (st.next ? course.steps[*st.next].task_name : std::string("completed")) << "\n";
  }
  if (standings.empty())
    std::cout << "no trainees in " << quote(store.path().string(), 200) << " yet\n";
  std::cout << "(best score, attempts; passed at the mark in brackets; the next exercise unlocks once the one before "
               "is passed)\n";
  return 0;
}

int list_attempts(const RecordsArgs& a) {
  const auto store = records::RecordsStore::open_for_reading(records_path(a));
  const auto attempts = store.attempts(filter_of(a));
  if (a.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& at : attempts) {
      nlohmann::json j = records::attempt_summary_json(at);
      j["replay"] = records::replay_file(store, at.id).string();
      list.push_back(std::move(j));
    }
    std::cout << nlohmann::json{{"attempts", std::move(list)}}.dump(2) << "\n";
    return 0;
  }
  if (attempts.empty()) {
    std::cout << "no attempts in " << quote(store.path().string(), 200)
              << " (record one with: pourlab play TASK --trainee NAME)\n";
    return 0;
  }
  std::printf("%-24s  %s  %s  %6s  %-6s  %-9s  %-6s  %s\n", "started (UTC)", cell("trainee", 24).c_str(),
              cell("task", 12).c_str(), "score", "passed", "ended", "signed", "id");
  for (const auto& at : attempts) {
    std::printf("%s  %s  %s  %6.1f  %-6s  %-9s  %-6s  %s\n", cell(at.started, 24).c_str(), cell(at.trainee, 24).c_str(),
                cell(std::filesystem::path(at.task).stem().string(), 12).c_str(), at.score, at.passed ? "yes" : "no",
                at.outcome.c_str(), signed_word(at.signature), at.id.c_str());
  }
  std::printf("%zu attempts in %s\n", attempts.size(), quote(store.path().string(), 200).c_str());
  return 0;
}

int merge_records(const RecordsArgs& a) {
  const auto other = records::RecordsStore::open_for_reading(a.other);
  if (other.schema_version() == 0 && !std::filesystem::exists(a.other))
    throw InputError(at(quote(a.other, 200), "no such file"));
  auto store = records::RecordsStore::open_for_writing(records_path(a));
  if (std::filesystem::equivalent(store.path(), other.path()))
    throw InputError(at(quote(a.other, 200), "is the records file itself"));
  records::AttemptFilter everything;
  everything.with_curve = true;
  std::vector<records::Attempt> theirs = other.attempts(everything);
  // The signature is checked again here, against this station's key: the other file's column
  // is only a claim, the signature over the replay's bytes is what proves something.
  const auto key = task::load_key();
  for (auto& at : theirs) {
    at.replay = other.replay_bytes(at.id);
    at.signature = records::replay_signature(at.replay, key);
  }
  std::vector<std::string> before;
  for (const auto& at : store.attempts()) before.push_back(at.id);
  std::sort(before.begin(), before.end());
  nlohmann::json ids = nlohmann::json::array();
  for (const auto& at : theirs)
    if (!std::binary_search(before.begin(), before.end(), at.id)) ids.push_back(at.id);
  const long added = static_cast<long>(store.add_all(theirs));  // one transaction: all or nothing
  const long already = static_cast<long>(theirs.size()) - added;
  if (a.json) {
    std::cout << nlohmann::json{{"from", a.other}, {"into", store.path().string()}, {"added", added},
                                {"already_there", already}, {"ids", ids}}.dump(2)
              << "\n";
  } else {
    std::cout << "merged " << quote(a.other, 200) << " into " << quote(store.path().string(), 200) << ": " << added
              << " attempts added, " << already << " already there\n";
  }
  return 0;
}

int rescore_records(const RecordsArgs& a) {
  // --apply writes, so it opens (and migrates) for writing; a look changes nothing.
  auto store = a.apply ? records::RecordsStore::open_for_writing(records_path(a))
                       : records::RecordsStore::open_for_reading(records_path(a));
  records::AttemptFilter f = filter_of(a);
  if (!a.rescore_task.empty() && f.task.empty()) f.task = std::filesystem::path(a.rescore_task).filename().string();
  long moved = 0, total = 0;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& at : store.attempts(f)) {
    const records::Rescored r = records::rescore_attempt(at, store.replay_bytes(at.id), a.rescore_task);
    ++total;
    const bool changed = r.score != at.score || r.passed != at.passed || r.breakdown != at.breakdown;
    if (changed) ++moved;
    if (changed && a.apply) store.update_result(at.id, r.score, r.passed, r.breakdown, r.ledger);
    rows.push_back({{"id", at.id}, {"trainee", at.trainee}, {"task", at.task}, {"rescored_under", r.task},
                    {"score", at.score}, {"passed", at.passed}, {"new_score", r.score}, {"new_passed", r.passed},
                    {"moved", changed}});
    if (!a.json && changed) {
      std::printf("%s  %s  %6.1f %-10s -> %6.1f %s\n", at.id.c_str(), cell(at.trainee, 24).c_str(), at.score,
                  at.passed ? "passed" : "not passed", r.score, r.passed ? "passed" : "not passed");
    }
  }
  if (a.json) {
    std::cout << nlohmann::json{{"attempts", rows}, {"rescored", total}, {"moved", moved}, {"applied", a.apply}}.dump(2)
              << "\n";
  } else {
    std::cout << total << " attempts re-scored, " << moved << " moved"
              << (moved == 0 ? "" : a.apply ? "; the records now hold the new results"
                                            : "; nothing changed (--apply writes the new results)")
              << "\n";
  }
  return 0;
}

// The statements of the chosen attempts: written to --xapi FILE (one JSON array) and/or
// POSTed to --lrs URL (credentials from the environment, read before anything is sent).
int export_records(const RecordsArgs& a) {
  if (a.xapi_file.empty() && a.lrs.empty()) throw InputError("records export: give --xapi FILE.json and/or --lrs URL");
  if (a.home_page.rfind("http://", 0) != 0 && a.home_page.rfind("https://", 0) != 0)
    throw InputError("--home-page " + quote(a.home_page) + ": must be an http:// or https:// URL (the school's site)");
  const records::LrsCredentials who = a.lrs.empty() ? records::LrsCredentials{} : records::lrs_credentials_from_environment();
  const auto store = records::RecordsStore::open_for_reading(records_path(a));
  nlohmann::json statements = nlohmann::json::array();
  for (const auto& at : store.attempts(filter_of(a))) statements.push_back(records::xapi_statement(at, a.home_page));
  if (!a.xapi_file.empty()) write_file_atomically(a.xapi_file, statements.dump(2) + "\n", "xAPI statements");
  if (!a.lrs.empty() && !statements.empty()) records::post_statements(a.lrs, who, statements);
  if (a.json) {
    std::cout << nlohmann::json{{"statements", statements.size()}, {"file", a.xapi_file}, {"lrs", a.lrs}}.dump(2)
              << "\n";
  } else {
    std::cout << statements.size() << " xAPI statements";
    if (!a.xapi_file.empty()) std::cout << " written to " << quote(a.xapi_file, 200);
    if (!a.lrs.empty()) std::cout << (a.xapi_file.empty() ? "" : " and") << " sent to " << quote(a.lrs, 200);
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

void register_records(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<RecordsArgs>();
  auto* cmd = app.add_subcommand("records",
                                 "The training records: attempts (a table, or --json), and the subcommands merge, "
                                 "rescore and export (docs/records.md). Exit 0 ok, 2 bad usage or a bad records file.");
  cmd->add_option("--records", args->records,
                  "The records database (default $POURLAB_RECORDS, else $XDG_DATA_HOME/pourlab/records.sqlite, else "
                  "~/.local/share/pourlab/records.sqlite)");
  cmd->add_option("--trainee", args->trainee, "Only this trainee's attempts (the name exactly)");
  cmd->add_option("--task", args->task, "Only attempts at this task (file name, base name or stem: catch)");
  cmd->add_option("--course", args->course,
                  "Where each trainee (or --trainee) stands in this course: a name (scripts/courses/NAME.lua) or a "
                  "course file");
  cmd->add_flag("--json", args->json,
                "Print one JSON object {\"attempts\": [...]}: id, trainee, task, task_title, task_sha256, started, "
                "duration_s, input, seed, score, passed, outcome, signed, breakdown, ledger, replay (a replay file's "
                "path); with --course {\"course\": ..., \"trainees\": [...]}");

  auto* merge = cmd->add_subcommand("merge", "Bring another station's records in (replays included); idempotent by "
                                             "attempt id, says what it added");
  merge->add_option("other", args->other, "The other records database")->required();
  merge->fallthrough();

  auto* rescore = cmd->add_subcommand("rescore", "Re-score stored attempts from their replays under the recorded or a "
                                                 "revised task; shows what moved, changes nothing without --apply");
  rescore->add_option("--task", args->rescore_task, "The (revised) task file to score under")
      ->check(CLI::ExistingFile);
  rescore->add_flag("--apply", args->apply, "Write the new results into the records");
  rescore->fallthrough();

  auto* exp = cmd->add_subcommand("export", "xAPI 1.0.3 statements of the attempts (one per attempt): to a file "
                                            "and/or a Learning Record Store");
  exp->add_option("--xapi", args->xapi_file, "Write the statements to this JSON file (one array)");
  exp->add_option("--lrs", args->lrs,
                  "POST them to this LRS endpoint (URL/statements; key and secret from POURLAB_LRS_KEY and "
                  "POURLAB_LRS_SECRET)");
  exp->add_option("--home-page", args->home_page,
                  "The school's home page: the trainees' account homePage and the root of the activity IRIs")
      ->capture_default_str();
  exp->fallthrough();

  cmd->callback([args, &selected, merge, rescore, exp] {
    if (exp->parsed())
      selected.run = [args] { return export_records(*args); };
    else if (merge->parsed())
      selected.run = [args] { return merge_records(*args); };
    else if (rescore->parsed())
      selected.run = [args] { return rescore_records(*args); };
    else if (!args->course.empty())
      selected.run = [args] { return show_course(*args); };
    else
      selected.run = [args] { return list_attempts(*args); };
  });
}

}  // namespace pourlab::app
