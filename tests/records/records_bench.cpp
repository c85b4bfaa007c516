// The records at a class's scale (issue 15: tens of thousands of attempts a year): a database
// of N generated attempts (40 trainees, the five exercises, a 20 s pour curve of two vessels
// at 10 Hz and a 4 kB replay each), then what `pourlab records --json` does (every attempt's
// summary and its replay file beside the database) and what `pourlab report` does (the whole
// site). Counters: the largest report page (bytes) and the pages written.
// Run: build/bin/records_bench --benchmark_filter=/10000 (docs/records.md, "Scale").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "records/records_store.hpp"
#include "records/replay_files.hpp"
#include "records/report_site.hpp"
#include "records_test_support.hpp"

namespace pourlab::records {
namespace {

namespace fs = std::filesystem;

const char* const kTasks[] = {"catch", "dilution", "pour_to_mark", "share_stock", "skim"};

// One database per size, made once per process.
fs::path database_of(std::size_t n) {
  static std::map<std::size_t, fs::path> made;
  if (auto it = made.find(n); it != made.end()) return it->second;
  const fs::path file = testing::fresh_dir("bench-" + std::to_string(n)) / "records.sqlite";
  auto store = RecordsStore::open_for_writing(file);
  std::vector<Attempt> batch;
  const std::string replay(4096, 'r');
  for (std::size_t i = 0; i < n; ++i) {
    Attempt a = testing::sample_attempt("trainee " + std::to_string(i % 40),
                                        std::string("scripts/tasks/") + kTasks[i % 5] + ".lua",
                                        static_cast<double>((i * 37) % 101));
    a.started = "2026-" + std::to_string(10 + (i / 4000) % 3) + "-01T10:00:00." + std::to_string(100 + i % 900) + "Z";
    std::vector<double> t, v, tilt, spill;
    for (int k = 0; k <= 200; ++k) {
      t.push_back(k * 0.1);
      v.push_back(k * 1.25);
      tilt.push_back(k < 100 ? k * 0.8 : 0.0);
      spill.push_back(k > 150 ? (k - 150) * 0.05 : 0.0);
    }
    a.curve = {{"hz", 10}, {"t", t}, {"tilt_deg", tilt}, {"spilled_cc", spill}, {"held", "cup"},
               {"kinds", {"water"}}, {"vessels", {{"cup", {{"water", v}}}, {"beaker", {{"water", v}}}}},
               {"marks", {{{"vessel", "beaker"}, {"volume_cc", 200}, {"label", "200 cc"}}}}};
    a.replay = replay;
    batch.push_back(std::move(a));
    if (batch.size() == 1000 || i + 1 == n) {
      store.add_all(batch);
      batch.clear();
    }
  }
  made[n] = file;
  return file;
}

void records_json(benchmark::State& state) {
  const fs::path file = database_of(static_cast<std::size_t>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto store = RecordsStore::open_for_reading(file);
    nlohmann::json list = nlohmann::json::array();
    for (const auto& a : store.attempts()) {
      nlohmann::json j = attempt_summary_json(a);
      j["replay"] = replay_file(store, a.id).string();
      list.push_back(std::move(j));
    }
    bytes = nlohmann::json{{"attempts", std::move(list)}}.dump(2).size();
  }
  state.counters["json_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(records_json)->Arg(100)->Arg(10000)->Iterations(2)->Unit(benchmark::kMillisecond);

void report(benchmark::State& state) {
  const fs::path file = database_of(static_cast<std::size_t>(state.range(0)));
  const fs::path out = file.parent_path() / "site";
  ReportSummary sum;
  for (auto _ : state) sum = write_report(RecordsStore::open_for_reading(file), {out, "", 100, {}});
  std::uintmax_t largest = 0;
  for (const auto& e : fs::directory_iterator(out)) largest = std::max(largest, e.file_size());
  state.counters["pages"] = static_cast<double>(sum.pages);
  state.counters["largest_page_bytes"] = static_cast<double>(largest);
}
BENCHMARK(report)->Arg(100)->Arg(10000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pourlab::records

BENCHMARK_MAIN();
