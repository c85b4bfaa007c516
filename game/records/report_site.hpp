#pragma once
// `pourlab report --out DIR`: the instructor's report as a static site that opens from the
// file system with no server, no script and no network (docs/records.md, "The report"):
// index.html lists the trainees; a page per trainee has a progress plot per exercise (score
// against attempt, passed filled) and their attempts, newest first, paged; a page per attempt
// has the pour curve (the target vessel's volume against time with its marks, spills shaded),
// the held vessel's tilt, the breakdown and the command that replays it. Every page is
// written atomically (core/file_io.hpp), every text escaped (html_text.hpp).
#include <cstddef>
#include <filesystem>
#include <string>

#include "records/course.hpp"
#include "records/records_store.hpp"

namespace pourlab::records {

struct ReportOptions {
  std::filesystem::path out;     // the folder; made when missing
  std::string trainee;           // only this trainee (empty: everyone)
  std::size_t page_size = 100;   // attempts per page of a trainee's list
  /// Courses whose pass marks the progress plots draw (an exercise in none shows how many
  /// attempts passed instead: each task decides its own verdict, there is no mark to draw).
  std::vector<Course> courses;
};

struct ReportSummary {
  std::size_t trainees = 0, attempts = 0, pages = 0;
};

ReportSummary write_report(const RecordsStore& store, const ReportOptions& options);

}  // namespace pourlab::records
