#pragma once
// Signing what Pourlab writes about a trainee (replays; training records later), so an
// instructor can tell a file this installation wrote from one edited since -- even an edit
// that recomputed the replay's checksums, which only catch damage. A signature is an
// HMAC-SHA256 (core/digest.hpp) of the file's bytes under a per-installation key that lives
// outside the file: $POURLAB_KEY_FILE, else $XDG_CONFIG_HOME/pourlab/signing.key (else
// ~/.config/pourlab/signing.key), made on first use from the system's random source, mode
// 0600. docs/replay-format.md, "Signature", is the reference.
//
// It proves "written by a pourlab holding this key", no more: whoever can read the key can
// sign, and a file from another installation has an "unknown key" rather than a bad one.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace pourlab::task {

struct SigningKey {
  std::string secret;  // 32 random bytes
  std::string id;      // the first 16 hex digits of SHA-256(secret): names the key in a signature
};

/// Where the key lives (see above).
std::filesystem::path signing_key_path();

/// The key at `path`, made there (and its folder, mode 0700) when there is none: 32 bytes
/// from random_bytes, stored as 64 hex digits and a newline, mode 0600, never replacing a
/// file another process made first. Throws InputError for a key file that is not one.
SigningKey load_or_create_key(const std::filesystem::path& path = signing_key_path());
/// The key at `path`, or nullopt when there is none (checking a signature makes no key).
std::optional<SigningKey> load_key(const std::filesystem::path& path = signing_key_path());

/// The signature of `content`: "hmac-sha256 KEYID HMAC" (HMAC 64 hex digits).
std::string sign(const SigningKey& key, std::string_view content);

/// What a file's signature says about it.
enum class SignatureCheck {
  valid,        // made with this key over exactly these bytes
  invalid,      // none, malformed, or made with this key over other bytes: edited
  unknown_key,  // made with another key (another installation): cannot tell
};
/// Without a key every well-formed signature is of an unknown key.
SignatureCheck verify(const std::optional<SigningKey>& key, std::string_view content, std::string_view signature);

/// The "signed" field of `pourlab replay --json`: true, false or "unknown key".
nlohmann::json signed_json(SignatureCheck check);
/// The line of the human report: "signed by this installation's key", ...
std::string signed_text(SignatureCheck check);

}  // namespace pourlab::task
