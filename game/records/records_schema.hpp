#pragma once
// The records database's schema, as a list of forward migrations: migration k takes a
// database of user_version k to k + 1 (k = 0 creates it). A new file runs all of them, an
// older one the rest, so a file of any earlier version ends where a new one starts. A
// migration is never edited once released: a change is a new migration (docs/records.md).
#include <string>
#include <vector>

namespace pourlab::records {

/// PRAGMA application_id of a Pourlab records database: "PLRC" as a big-endian integer. A
/// SQLite file with another id is some other program's database and is refused.
inline constexpr int kApplicationId = 0x504C5243;

/// The SQL of each migration, in order; the schema version this build writes is their count.
const std::vector<std::string>& migrations();
int schema_version();

}  // namespace pourlab::records
