#pragma once
// The replay of a stored attempt as a file `pourlab replay` can read: written on demand beside
// the database, in FILE.replays/ID.replay (FILE being the database's path), once -- an
// attempt's replay never changes, so an existing file is reused.
#include <filesystem>
#include <string>

#include "records/records_store.hpp"

namespace pourlab::records {

/// The folder of replay files beside the database.
std::filesystem::path replay_folder(const RecordsStore& store);
/// The path of attempt `id`'s replay file, written from the database first when missing.
std::filesystem::path replay_file(const RecordsStore& store, const std::string& id);

}  // namespace pourlab::records
