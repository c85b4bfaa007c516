#include "records/attempt.hpp"

namespace pourlab::records {

nlohmann::json attempt_summary_json(const Attempt& a) {
  return {{"id", a.id},
          {"trainee", a.trainee},
          {"task", a.task},
          {"task_title", a.task_title},
          {"task_sha256", a.task_sha256},
          {"started", a.started},
          {"duration_s", a.duration_s},
          {"input", a.input},
          {"seed", a.seed},
          {"score", a.score},
          {"passed", a.passed},
          {"outcome", a.outcome},
          {"course", a.course},
          {"engine", a.engine},
          {"signed", signed_json(a.signature)},
          {"breakdown", a.breakdown},
          {"ledger", a.ledger}};
}

nlohmann::json signed_json(const std::string& signature) {
  if (signature == kSignatureValid) return true;
  if (signature == kSignatureUnknownKey) return "unknown key";
  return false;
}

}  // namespace pourlab::records
