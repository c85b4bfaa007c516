#include "records/attempt_signing.hpp"

#include "task/replay_file.hpp"

namespace pourlab::records {

void sign_attempt(Attempt& attempt, const task::SigningKey& key) {
  attempt.replay += task::signature_line(task::sign(key, attempt.replay));
  attempt.signature = replay_signature(attempt.replay, key);
}

std::string replay_signature(std::string_view replay, const std::optional<task::SigningKey>& key) {
  const task::SignedText text = task::split_signature(replay);
  switch (task::verify(key, text.content, text.signature)) {
    case task::SignatureCheck::valid: return kSignatureValid;
    case task::SignatureCheck::unknown_key: return kSignatureUnknownKey;
    case task::SignatureCheck::invalid: break;
  }
  return kSignatureInvalid;
}

}  // namespace pourlab::records
