#pragma once
// SHA-256 and HMAC-SHA256 (through Debian's libcrypto), as lowercase hex. Used for the
// identity of a task file (records, replays) and for signing replays and records with a
// per-installation key (docs/replay-format.md, "Signatures").
#include <string>
#include <string_view>

namespace pourlab {

/// SHA-256 of `bytes`, 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

/// HMAC-SHA256 of `bytes` under `key`, 64 lowercase hex digits.
std::string hmac_sha256_hex(std::string_view key, std::string_view bytes);

/// Whether two hex digests are equal, in time that does not depend on where they differ.
bool digests_equal(std::string_view a, std::string_view b);

/// `n` bytes from the operating system's random source (for keys and UUIDs; never for the
/// simulation, whose randomness is seeded and deterministic).
std::string random_bytes(std::size_t n);

}  // namespace pourlab
