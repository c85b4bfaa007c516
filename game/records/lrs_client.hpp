#pragma once
// Sending statements to a Learning Record Store (`pourlab records export --lrs URL`): one POST
// of a JSON array to URL/statements with the X-Experience-API-Version header and HTTP basic
// auth, through libcurl. The key and secret come from the environment (POURLAB_LRS_KEY,
// POURLAB_LRS_SECRET), never from the command line, where other users could read them.
#include <nlohmann/json.hpp>

#include <string>

namespace pourlab::records {

struct LrsCredentials {
  std::string key, secret;
};

/// From POURLAB_LRS_KEY / POURLAB_LRS_SECRET; InputError naming the missing one.
LrsCredentials lrs_credentials_from_environment();

/// POSTs `statements` (a JSON array). Returns the LRS's answer (the stored ids). Throws
/// InputError naming the URL for a failed connection or an answer other than 200/204.
nlohmann::json post_statements(const std::string& lrs_url, const LrsCredentials& who, const nlohmann::json& statements);

}  // namespace pourlab::records
