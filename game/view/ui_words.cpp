#include "view/ui_words.hpp"

#include <array>
#include <cstdlib>

namespace pourlab::view {
namespace {

struct Row {
  std::string_view en, ja;
};
constexpr Row kRows[] = {
#define X(id, en, ja) {en, ja},
#include "view/ui_words.inc"
#undef X
};

}  // namespace

std::string tr(Word word, std::string_view language, std::initializer_list<std::string_view> args) {
  const Row& row = kRows[static_cast<std::size_t>(word)];
  const std::string_view text = language == "ja" ? row.ja : row.en;
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size(); ++i) {
    // {N} with one digit N: the N-th argument (a missing one is left as written).
    if (text[i] == '{' && i + 2 < text.size() && text[i + 1] >= '1' && text[i + 1] <= '9' && text[i + 2] == '}') {
      const auto n = static_cast<std::size_t>(text[i + 1] - '1');
      if (n < args.size()) {
        out += *(args.begin() + n);
        i += 2;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

std::string language_from_locale(const char* lc_all, const char* lc_messages, const char* lang) {
  for (const char* v : {lc_all, lc_messages, lang}) {
    if (v == nullptr || *v == '\0') continue;
    std::string code(v);
    code = code.substr(0, code.find_first_of("_.@"));
    if (code == "C" || code == "POSIX" || code.empty()) return "en";
    for (char& c : code)
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    const bool letters = code.find_first_not_of("abcdefghijklmnopqrstuvwxyz") == std::string::npos;
    return letters && code.size() >= 2 && code.size() <= 3 ? code : "en";
  }
  return "en";
}

std::string language_from_environment() {
  return language_from_locale(std::getenv("LC_ALL"), std::getenv("LC_MESSAGES"), std::getenv("LANG"));
}

}  // namespace pourlab::view
