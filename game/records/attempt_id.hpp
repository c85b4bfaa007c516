#pragma once
// What identifies and dates an attempt: a random UUID (RFC 4122 version 4, from the system's
// random source, so two stations never make the same id and a merge can go by id), and the
// UTC time in ISO 8601.
#include <chrono>
#include <string>

namespace pourlab::records {

/// "xxxxxxxx-xxxx-4xxx-yxxx-xxxxxxxxxxxx", lowercase hex.
std::string new_attempt_id();
/// "2026-12-18T11:30:05.250Z" (milliseconds, UTC).
std::string iso8601_utc(std::chrono::system_clock::time_point t);

}  // namespace pourlab::records
