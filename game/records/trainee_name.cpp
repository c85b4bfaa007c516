#include "records/trainee_name.hpp"

#include <cstdint>

#include "core/errors.hpp"
#include "core/text_quote.hpp"

namespace pourlab::records {
namespace {

// Decodes one UTF-8 sequence at s[i] (strict: no overlongs, surrogates or values past
// U+10FFFF); returns its length, 0 when invalid.
std::size_t utf8_at(std::string_view s, std::size_t i, std::uint32_t& cp) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  cp = n == 1 ? c : n == 2 ? c & 0x1F : n == 3 ? c & 0x0F : c & 0x07;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(k) & 0x3F);
  }
  static constexpr std::uint32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

}  // namespace

std::string trainee_name_problem(std::string_view name) {
  std::size_t chars = 0;
  bool blank = true;
  for (std::size_t i = 0; i < name.size();) {
    std::uint32_t cp = 0;
    const std::size_t n = utf8_at(name, i, cp);
    if (n == 0) return "is not valid UTF-8 (byte " + std::to_string(i) + ")";
    if (cp < 0x20 || (cp >= 0x7F && cp < 0xA0))
      return "holds a control character (a name is one line of text)";
    if (cp != ' ' && cp != 0xA0 && cp != 0x3000) blank = false;
    ++chars;
    i += n;
  }
  if (blank) return "is empty (type the trainee's name)";
  if (chars > kMaxTraineeNameChars)
    return "is " + std::to_string(chars) + " characters long; a name may have at most " +
           std::to_string(kMaxTraineeNameChars);
  return {};
}

void check_trainee_name(std::string_view name) {
  const std::string problem = trainee_name_problem(name);
  if (!problem.empty()) throw InputError("--trainee " + quote(name, 60) + ": " + problem);
}

}  // namespace pourlab::records
