#include "app/attempt_replay_path.hpp"

#include <ctime>
#include <system_error>

#include "core/errors.hpp"
#include "core/text_quote.hpp"

namespace pourlab::app {

bool is_record_folder(const std::string& record) {
  if (record.empty()) return false;
  if (record.back() == '/') return true;
  std::error_code ec;
  return std::filesystem::is_directory(record, ec);
}

std::string compact_utc(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%dT%H%M%SZ", &utc);
  return text;
}

std::filesystem::path attempt_replay_path(const std::filesystem::path& folder, const std::filesystem::path& task,
                                          std::chrono::system_clock::time_point started) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError("--record " + quote(folder.string(), 200) + ": cannot make the folder: " + ec.message());
  const std::string stem = compact_utc(started) + "-" + task.stem().string();
  for (int n = 1;; ++n) {
    std::string name = stem;
    if (n > 1) name.append("-").append(std::to_string(n));
    const std::filesystem::path p = folder / name.append(".replay");
    if (!std::filesystem::exists(p, ec)) return p;
  }
}

}  // namespace pourlab::app
