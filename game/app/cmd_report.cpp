// pourlab report --out DIR [--trainee NAME]: the instructor's report of the training records,
// a static site (game/records/report_site.hpp; docs/records.md, "The report"). Exit 0
// written, 2 bad usage or a bad records file.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <vector>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "core/text_quote.hpp"
#include "task/data_dir.hpp"
#include "records/course_script.hpp"
#include "records/records_store.hpp"
#include "records/report_site.hpp"

namespace pourlab::app {
namespace {

struct ReportArgs {
  std::string records, out, trainee;
  std::vector<std::string> courses;  // --course NAME|FILE ...; none: every course of scripts/courses/
  std::size_t page_size = 100;
  bool json = false;
};

int run_report(const ReportArgs& a) {
  const auto store = records::RecordsStore::open_for_reading(a.records.empty() ? records::default_records_path()
                                                                                : std::filesystem::path(a.records));
  records::ReportOptions o;
  o.out = a.out;
  o.trainee = a.trainee;
  o.page_size = a.page_size;
  // The courses whose pass marks the progress plots draw; a broken course file is an error
  // (exit 2, its file and line) rather than a plot without its mark.
  std::vector<std::filesystem::path> files;
  for (const auto& c : a.courses) files.push_back(records::course_file(c));
  if (a.courses.empty()) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(task::data_dir() / "scripts" / "courses", ec))
      if (e.path().extension() == ".lua") files.push_back(e.path());
    std::sort(files.begin(), files.end());
  }
  for (const auto& f : files) o.courses.push_back(records::load_course(f));
  const auto sum = records::write_report(store, o);
  const std::string index = (std::filesystem::absolute(a.out) / "index.html").string();
  if (a.json)
    std::cout << nlohmann::json{{"index", index}, {"trainees", sum.trainees}, {"attempts", sum.attempts},
                                {"pages", sum.pages}}.dump(2)
              << "\n";
  else
    std::cout << "report of " << sum.attempts << " attempts by " << sum.trainees << " trainees: " << sum.pages
              << " pages; open " << quote(index, 300) << "\n";
  return 0;
}

}  // namespace

void register_report(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Write the instructor's report of the training records: a static site "
                                           "(index of trainees, progress plots, each attempt's pour curve) that opens "
                                           "from the file system");
  cmd->add_option("--out", args->out, "The folder to write the site into")->required();
  cmd->add_option("--trainee", args->trainee, "Only this trainee");
  cmd->add_option("--records", args->records,
                  "The records database (default $POURLAB_RECORDS, else $XDG_DATA_HOME/pourlab/records.sqlite, else "
                  "~/.local/share/pourlab/records.sqlite)");
  cmd->add_option("--page-size", args->page_size, "Attempts per page of a trainee's list")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--course", args->courses,
                  "A course whose pass marks the progress plots draw (a name or a file; repeatable; default: every "
                  "course in scripts/courses/)");
  cmd->add_flag("--json", args->json, "Print one JSON object: index, trainees, attempts, pages");
  cmd->callback([args, &selected] { selected.run = [args] { return run_report(*args); }; });
}

}  // namespace pourlab::app
