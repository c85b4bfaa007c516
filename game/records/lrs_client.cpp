#include "records/lrs_client.hpp"

#include <curl/curl.h>

#include <cstdlib>
#include <memory>

#include "core/errors.hpp"
#include "core/text_quote.hpp"

namespace pourlab::records {
namespace {

std::size_t collect(char* data, std::size_t size, std::size_t n, void* out) {
  auto* body = static_cast<std::string*>(out);
  if (body->size() < (1u << 20)) body->append(data, size * n);  // an answer is ids: cap what we keep
  return size * n;
}

}  // namespace

LrsCredentials lrs_credentials_from_environment() {
  LrsCredentials c;
  const char* key = std::getenv("POURLAB_LRS_KEY");
  const char* secret = std::getenv("POURLAB_LRS_SECRET");
  if (key == nullptr || *key == '\0')
    throw InputError("--lrs: set POURLAB_LRS_KEY (and POURLAB_LRS_SECRET) to the LRS client's key and secret");
  if (secret == nullptr) throw InputError("--lrs: set POURLAB_LRS_SECRET to the LRS client's secret");
  c.key = key;
  c.secret = secret;
  return c;
}

nlohmann::json post_statements(const std::string& lrs_url, const LrsCredentials& who, const nlohmann::json& statements) {
  const std::string where = "--lrs " + quote(lrs_url, 200);
  if (lrs_url.rfind("http://", 0) != 0 && lrs_url.rfind("https://", 0) != 0)
    throw InputError(at(where, "not an http:// or https:// URL"));
  std::string url = lrs_url;
  while (!url.empty() && url.back() == '/') url.pop_back();
  url += "/statements";
  const std::string body = statements.dump();
  std::string answer;
  std::unique_ptr<CURL, void (*)(CURL*)> curl(curl_easy_init(), curl_easy_cleanup);
  if (!curl) throw InputError(at(where, "cannot start libcurl"));
  std::unique_ptr<curl_slist, void (*)(curl_slist*)> headers(nullptr, curl_slist_free_all);
  for (const char* h : {"Content-Type: application/json", "X-Experience-API-Version: 1.0.3"})
    headers.reset(curl_slist_append(headers.release(), h));
  CURL* c = curl.get();
  curl_easy_setopt(c, CURLOPT_URL, url.c_str());
  curl_easy_setopt(c, CURLOPT_POST, 1L);
  curl_easy_setopt(c, CURLOPT_POSTFIELDS, body.c_str());
  curl_easy_setopt(c, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(c, CURLOPT_HTTPHEADER, headers.get());
  curl_easy_setopt(c, CURLOPT_HTTPAUTH, CURLAUTH_BASIC);
  curl_easy_setopt(c, CURLOPT_USERNAME, who.key.c_str());
  curl_easy_setopt(c, CURLOPT_PASSWORD, who.secret.c_str());
  curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, collect);
  curl_easy_setopt(c, CURLOPT_WRITEDATA, &answer);
  curl_easy_setopt(c, CURLOPT_CONNECTTIMEOUT, 10L);
  curl_easy_setopt(c, CURLOPT_TIMEOUT, 120L);
  curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
  const CURLcode rc = curl_easy_perform(c);
  if (rc != CURLE_OK) throw InputError(at(where, std::string("cannot send: ") + curl_easy_strerror(rc)));
  long status = 0;
  curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &status);
  if (status != 200 && status != 204)
    throw InputError(at(where, "the LRS answered HTTP " + std::to_string(status) + ": " + quote(answer, 160)));
  try {
    return answer.empty() ? nlohmann::json::array() : nlohmann::json::parse(answer);
  } catch (const nlohmann::json::exception&) {  // not JSON, or a number past a double's (1e999)
    return nlohmann::json::array();  // stored, but the answer is not the ids' list: nothing to add
  }
}

}  // namespace pourlab::records
