#include "core/utf8.hpp"

namespace pourlab {

std::size_t utf8_sequence(std::string_view text, std::size_t i, char32_t& cp) {
  if (i >= text.size()) return 0;
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char c = b(0);
  const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > text.size()) return 0;
  char32_t v = n == 1 ? c : n == 2 ? (c & 0x1Fu) : n == 3 ? (c & 0x0Fu) : (c & 0x07u);
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xC0) != 0x80) return 0;
    v = (v << 6) | (b(k) & 0x3Fu);
  }
  static constexpr char32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (v < kMin[n] || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF)) return 0;
  cp = v;
  return n;
}

char32_t next_code_point(std::string_view text, std::size_t& i) {
  char32_t cp = 0;
  const std::size_t n = utf8_sequence(text, i, cp);
  if (n == 0) {
    ++i;
    return kReplacementCharacter;
  }
  i += n;
  return cp;
}

std::size_t previous_code_point_start(std::string_view text, std::size_t i) {
  if (i == 0) return 0;
  std::size_t j = i - 1;
  // Back over at most three continuation bytes to a lead byte that starts a sequence ending at i.
  for (std::size_t k = 0; k < 3 && j > 0 && (static_cast<unsigned char>(text[j]) & 0xC0) == 0x80; ++k) --j;
  char32_t cp = 0;
  if (utf8_sequence(text, j, cp) == i - j) return j;
  return i - 1;  // not a whole sequence: step back one byte
}

std::size_t whole_characters_within(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text.size();
  std::size_t n = max_bytes;
  // text[n] is the first byte dropped: back up while it continues the character before it.
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return n;
}

}  // namespace pourlab
