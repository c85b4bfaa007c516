#pragma once
// Signing an attempt's replay (task/signing.hpp; docs/records.md, "Signing"). The replay the
// records keep carries the same signature trailer as a `--record` file, made with this
// station's key, and the attempt stores what checking it said: when it was recorded (valid by
// construction) and again whenever it is merged into another station's records, against that
// station's key -- a column copied from another file would prove nothing, the signature over
// the bytes does.
#include <optional>
#include <string>
#include <string_view>

#include "records/attempt.hpp"
#include "task/signing.hpp"

namespace pourlab::records {

/// Appends the signature trailer of `key` to the attempt's replay and records it as valid.
void sign_attempt(Attempt& attempt, const task::SigningKey& key);
/// What the signature of `replay` (an attempt's replay bytes) says under `key`: one of
/// kSignatureValid, kSignatureInvalid, kSignatureUnknownKey (no key: every well-formed
/// signature is of an unknown key).
std::string replay_signature(std::string_view replay, const std::optional<task::SigningKey>& key);

}  // namespace pourlab::records
