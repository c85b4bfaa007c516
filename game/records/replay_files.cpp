#include "records/replay_files.hpp"

#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/text_quote.hpp"

namespace pourlab::records {

std::filesystem::path replay_folder(const RecordsStore& store) {
  return std::filesystem::path(store.path().string() + ".replays");
}

std::filesystem::path replay_file(const RecordsStore& store, const std::string& id) {
  // The id names a file: only what a UUID holds may reach the path.
  if (id.empty() || id.find_first_not_of("0123456789abcdef-") != std::string::npos)
    throw InputError(at(quote(store.path().string(), 200), "attempt id " + quote(id) + " is not a UUID"));
  const auto folder = replay_folder(store);
  const auto path = folder / (id + ".replay");
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return path;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError(at(quote(folder.string(), 200), "cannot make the folder of replays: " + ec.message()));
  write_file_atomically(path, store.replay_bytes(id), "replay");
  return path;
}

}  // namespace pourlab::records
