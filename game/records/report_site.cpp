#include "records/report_site.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>

#include "core/digest.hpp"
#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/text_quote.hpp"
#include "records/html_text.hpp"
#include "records/curve_target.hpp"
#include "records/replay_files.hpp"
#include "records/svg_plot.hpp"

namespace pourlab::records {
namespace {

namespace fs = std::filesystem;

constexpr const char* kStyle =
    "body{font:15px/1.4 sans-serif;margin:24px;color:#222;background:#fff}"
    "table{border-collapse:collapse;margin:8px 0 20px}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
    "th{background:#eef}td.num{text-align:right}.passed{color:#060}.failed{color:#a00}"
    "svg{display:block;margin:8px 0 16px;background:#fcfcfc;border:1px solid #ddd}"
    "svg text{font:11px sans-serif}svg .plot-title{font-weight:bold;font-size:13px}"
    "code{background:#f3f3f3;padding:2px 5px;word-break:break-all}nav a{margin-right:12px}";

// The page's frame. The policy forbids every fetch and script: the site is self-contained.
std::string page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">"
         "<title>" + html_escaped(title) + "</title><style>" + kStyle + "</style></head><body>\n" + body +
         "\n</body></html>\n";
}

// Names become file names through a digest: any Unicode, slashes and dots included, is safe.
std::string trainee_page(const std::string& name, std::size_t page_number = 1) {
  const std::string stem = "trainee-" + sha256_hex(name).substr(0, 16);
  return page_number <= 1 ? stem + ".html" : stem + "-" + std::to_string(page_number) + ".html";
}
std::string attempt_page(const Attempt& a) { return "attempt-" + a.id + ".html"; }

std::string exercise_of(const Attempt& a) { return fs::path(a.task).stem().string(); }

// A word for a shell: single-quoted, with ' itself closed, escaped and reopened.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A page goes to a temporary file renamed into place (no reader sees half a page) but is not
// flushed on its own: ten thousand fsyncs were most of the report's time, and a report can be
// written again. write_report flushes the whole folder once at the end (syncfs).
void write_page(const fs::path& path, const std::string& html, ReportSummary& sum) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) throw WriteError(at(quote(tmp.string(), 200), std::string("cannot write: ") + std::strerror(errno)));
    const bool ok = std::fwrite(html.data(), 1, html.size(), f) == html.size();
    const int err = errno;
    if (std::fclose(f) != 0 || !ok) {
      fs::remove(tmp);
      throw WriteError(at(quote(path.string(), 200), std::string("cannot write: ") + std::strerror(ok ? errno : err)));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw WriteError(at(quote(path.string(), 200), "cannot rename into place: " + ec.message()));
  ++sum.pages;
}

// The pages written since the report began, flushed to the disk in one call.
void flush_folder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0 || ::syncfs(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    throw WriteError(at(quote(dir.string(), 200), std::string("cannot flush the report: ") + std::strerror(err)));
  }
  ::close(fd);
}

std::string verdict(const Attempt& a) {
  return a.passed ? "<span class=\"passed\">passed</span>" : "<span class=\"failed\">not passed</span>";
}

std::string attempts_table(const std::vector<const Attempt*>& list, std::size_t from, std::size_t to) {
  std::string o = "<table class=\"attempts\"><tr><th>started (UTC)</th><th>exercise</th><th>score</th><th>verdict</th>"
                  "<th>ended</th><th>spilled (cc)</th></tr>";
  for (std::size_t i = from; i < to; ++i) {
    const Attempt& a = *list[i];
    o += "<tr><td><a href=\"" + attempt_page(a) + "\">" + html_escaped(a.started) + "</a></td><td>" +
         html_escaped(a.task_title) + "</td><td class=\"num score\">" + number_text(a.score, 1) + "</td><td>" +
         verdict(a) + "</td><td>" + html_escaped(a.outcome) + "</td><td class=\"num\">" +
         number_text(a.ledger.value("spilled", 0.0), 1) + "</td></tr>";
  }
  return o + "</table>";
}

std::string index_page(const std::map<std::string, std::vector<const Attempt*>>& by_trainee) {
  std::string o = "<h1>Pourlab training records</h1><p>" + std::to_string(by_trainee.size()) + " trainees</p>";
  o += "<table class=\"trainees\"><tr><th>trainee</th><th>attempts</th><th>passed</th><th>best score</th>"
       "<th>last attempt</th></tr>";
  for (const auto& [name, list] : by_trainee) {
    const auto passed = std::count_if(list.begin(), list.end(), [](const Attempt* a) { return a->passed; });
    double best = 0;
    for (const Attempt* a : list) best = std::max(best, a->score);
    o += "<tr><td><a class=\"trainee\" href=\"" + trainee_page(name) + "\">" + html_escaped(name) +
         "</a></td><td class=\"num\">" + std::to_string(list.size()) + "</td><td class=\"num\">" +
         std::to_string(passed) + "</td><td class=\"num\">" + number_text(best, 1) + "</td><td>" +
         html_escaped(list.back()->started) + "</td></tr>";
  }
  return page("Pourlab training records", o + "</table>");
}

// Each exercise's pass marks: a course's mark for a task it holds, with the course's title.
using CourseMarks = std::map<std::string, std::vector<PlotMark>>;

CourseMarks course_marks(const std::vector<Course>& courses) {
  CourseMarks marks;
  for (const auto& c : courses)
    for (const auto& s : c.steps)
      marks[s.task_name].push_back({s.pass_mark, "pass mark " + number_text(s.pass_mark, 0) + " (" + c.title + ")"});
  return marks;
}

std::string progress_plots(const std::vector<const Attempt*>& list, const CourseMarks& marks) {
  std::map<std::string, std::vector<const Attempt*>> by_exercise;
  for (const Attempt* a : list) by_exercise[exercise_of(*a)].push_back(a);
  std::string o = "<h2>Progress</h2>";
  for (const auto& [exercise, attempts] : by_exercise) {
    Plot p;
    p.css_class = "progress";
    p.title = attempts.back()->task_title + " (" + exercise + "): score per attempt, filled = passed";
    p.x_label = "attempt";
    p.y_label = "score";
    PlotSeries s;
    s.label = "score";
    s.colour = "#1f5fbf";
    s.points = true;
    for (std::size_t i = 0; i < attempts.size(); ++i) {
      s.x.push_back(static_cast<double>(i + 1));
      s.y.push_back(attempts[i]->score);
      s.filled.push_back(attempts[i]->passed);
    }
    p.series.push_back(std::move(s));
    // A course's pass mark where the exercise is in one; otherwise there is no mark to draw
    // (the task decides each verdict from what happened, not from the score), so the plot
    // says how many attempts passed.
    if (const auto it = marks.find(exercise); it != marks.end()) {
      p.marks = it->second;
    } else {
      const auto passed = std::count_if(attempts.begin(), attempts.end(), [](const Attempt* a) { return a->passed; });
      p.title += "; passed attempts: " + std::to_string(passed) + " of " + std::to_string(attempts.size());
    }
    p.y_min = 0;
    p.integer_x = true;
    o += svg_plot(p);
  }
  return o;
}

std::string trainee_page_html(const std::string& name, const std::vector<const Attempt*>& list, std::size_t page_number,
                              std::size_t page_size, const CourseMarks& marks) {
  const std::size_t pages = std::max<std::size_t>(1, (list.size() + page_size - 1) / page_size);
  std::string o = "<nav><a href=\"index.html\">all trainees</a></nav><h1 class=\"trainee-name\">" + html_escaped(name) +
                  "</h1><p>" + std::to_string(list.size()) + " attempts</p>";
  if (page_number == 1) o += progress_plots(list, marks);
  // Newest first.
  std::vector<const Attempt*> newest(list.rbegin(), list.rend());
  const std::size_t from = (page_number - 1) * page_size, to = std::min(newest.size(), from + page_size);
  o += "<h2>Attempts " + std::to_string(from + 1) + "-" + std::to_string(to) + " (newest first)</h2>";
  o += attempts_table(newest, from, to);
  if (pages > 1) {
    o += "<nav class=\"pages\">pages: ";
    for (std::size_t k = 1; k <= pages; ++k)
      o += k == page_number ? "<b>" + std::to_string(k) + "</b> "
                            : "<a href=\"" + trainee_page(name, k) + "\">" + std::to_string(k) + "</a> ";
    o += "</nav>";
  }
  return page(name + " - Pourlab training records", o);
}

std::string attempt_page_html(const Attempt& a, const nlohmann::json& curve, const fs::path& replay) {
  std::string o = "<nav><a href=\"index.html\">all trainees</a><a href=\"" + trainee_page(a.trainee) + "\">" +
                  html_escaped(a.trainee) + "</a></nav>";
  o += "<h1>" + html_escaped(a.task_title) + ": <span class=\"score\">" + number_text(a.score, 1) + "</span> / 100, " +
       verdict(a) + "</h1>";
  o += "<table class=\"facts\"><tr><th>trainee</th><td class=\"trainee-name\">" + html_escaped(a.trainee) +
       "</td></tr><tr><th>task</th><td>" + html_escaped(a.task) + "</td></tr><tr><th>started (UTC)</th><td>" +
       html_escaped(a.started) + "</td></tr><tr><th>duration</th><td>" + number_text(a.duration_s, 1) +
       " s</td></tr><tr><th>ended</th><td>" + html_escaped(a.outcome) + "</td></tr><tr><th>input, seed</th><td>" +
       html_escaped(a.input) + ", " + std::to_string(a.seed) + "</td></tr><tr><th>spilled</th><td class=\"spilled\">" +
       number_text(a.ledger.value("spilled", 0.0), 1) + " cc</td></tr></table>";

  const TargetSeries target = target_series(curve);
  const auto& t = target.t;
  const std::string& vessel = target.vessel;
  const auto spilled = curve_numbers(curve.value("spilled_cc", nlohmann::json::array()));
  Plot pour;
  pour.css_class = "pour-curve";
  pour.title = "The " + vessel + ": volume against time (spills shaded)";
  pour.x_label = "time (s)";
  pour.y_label = "cc";
  pour.series.push_back({"volume in the " + vessel, "#1f5fbf", t, target.volume, false, {}});
  for (const auto& [cc, label] : target.marks)
    pour.marks.push_back({cc, label.empty() ? number_text(cc, 0) + " cc" : label});
  for (std::size_t i = 1; i < spilled.size() && i < t.size(); ++i)
    if (spilled[i] > spilled[i - 1] + 1e-9) {
      if (!pour.shaded.empty() && pour.shaded.back().second >= t[i - 1] - 1e-9)
        pour.shaded.back().second = t[i];
      else
        pour.shaded.push_back({t[i - 1], t[i]});
    }
  pour.shaded_label = "liquid spilled here";
  o += "<h2>Pour curve</h2>" + svg_plot(pour);
  if (!pour.shaded.empty()) {
    o += "<p class=\"spill-times\">Spilled between ";
    for (std::size_t i = 0; i < pour.shaded.size() && i < 8; ++i)
      o.append(i ? ", " : "").append(number_text(pour.shaded[i].first, 1)).append("-").append(number_text(pour.shaded[i].second, 1)).append(" s");
    o += "</p>";
  }
  Plot tilt;
  tilt.css_class = "tilt-curve";
  tilt.title = "The held vessel's tilt";
  tilt.x_label = "time (s)";
  tilt.y_label = "degrees";
  tilt.series.push_back({"tilt", "#7a3fb0", t, curve_numbers(curve.value("tilt_deg", nlohmann::json::array())), false, {}});
  o += svg_plot(tilt);

  o += "<h2>Breakdown</h2><table class=\"breakdown\"><tr><th>item</th><th>value</th><th>points</th><th>of</th>"
       "<th>note</th></tr>";
  if (a.breakdown.is_array())
    for (const auto& item : a.breakdown) {
      auto num = [&](const char* k) { return item.contains(k) && item[k].is_number() ? item[k].get<double>() : 0.0; };
      auto text = [&](const char* k) { return item.contains(k) && item[k].is_string() ? item[k].get<std::string>() : ""; };
      o += "<tr><td>" + html_escaped(text("what")) + "</td><td class=\"num\">" +
           (item.contains("value") ? number_text(num("value"), 1) + " " + html_escaped(text("unit")) : std::string()) +
           "</td><td class=\"num\">" + number_text(num("points"), 1) + "</td><td class=\"num\">" + number_text(num("max"), 1) + "</td><td>" +
           html_escaped(text("note")) +
           "</td></tr>";
    }
  o += "</table><h2>Replay</h2><p><code class=\"replay\">pourlab replay " + html_escaped(shell_quoted(replay.string())) +
       "</code></p>";
  return page(a.task_title + " - " + a.trainee, o);
}

}  // namespace

ReportSummary write_report(const RecordsStore& store, const ReportOptions& opt) {
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  if (ec) throw InputError(at("--out " + quote(opt.out.string(), 200), "cannot make the folder: " + ec.message()));
  AttemptFilter f;
  f.trainee = opt.trainee;
  const auto attempts = store.attempts(f);
  std::map<std::string, std::vector<const Attempt*>> by_trainee;
  for (const auto& a : attempts) by_trainee[a.trainee].push_back(&a);
  ReportSummary sum;
  sum.trainees = by_trainee.size();
  sum.attempts = attempts.size();
  const std::size_t size = std::max<std::size_t>(1, opt.page_size);
  const CourseMarks marks = course_marks(opt.courses);
  write_page(opt.out / "index.html", index_page(by_trainee), sum);
  for (const auto& [name, list] : by_trainee) {
    const std::size_t pages = std::max<std::size_t>(1, (list.size() + size - 1) / size);
    for (std::size_t k = 1; k <= pages; ++k)
      write_page(opt.out / trainee_page(name, k), trainee_page_html(name, list, k, size, marks), sum);
    // The trainee's attempt pages, their curves read by one statement.
    std::map<std::string, const Attempt*> by_id;
    for (const Attempt* a : list) by_id.emplace(a->id, a);
    store.each_curve(name, [&](const std::string& id, const std::string& text) {
      const auto it = by_id.find(id);
      if (it == by_id.end()) return;
      nlohmann::json curve = nlohmann::json::object();
      try {
        curve = nlohmann::json::parse(text);
      } catch (const nlohmann::json::exception&) {  // not JSON, or a number past a double's (1e999)
        throw InputError(at(quote(store.path().string(), 200), "attempt " + id + " holds a pour curve that is not JSON (corrupt)"));
      }
      const Attempt& a = *it->second;
      write_page(opt.out / attempt_page(a), attempt_page_html(a, curve, fs::absolute(replay_file(store, a.id))), sum);
    });
  }
  flush_folder(opt.out);
  return sum;
}

}  // namespace pourlab::records
