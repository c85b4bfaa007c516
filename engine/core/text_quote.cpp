#include "core/text_quote.hpp"

#include <cstdio>

namespace pourlab {

std::string escaped(std::string_view text, std::size_t max_chars) {
  std::string out;
  const bool cut = text.size() > max_chars;
  std::size_t n = cut ? max_chars : text.size();
  // Do not cut inside a UTF-8 sequence: back up to the start of the character.
  if (cut)
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  out.reserve(n + 16);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\\': out += "\\\\"; break;
      default:
        if (c < 0x20 || c == 0x7F) {
          char buf[5];
          std::snprintf(buf, sizeof buf, "\\x%02X", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  if (cut) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string quote(std::string_view text, std::size_t max_chars) {
  std::string out = "'";  // built by appending: GCC 12 warns falsely (-Wrestrict) on "'" + std::string&&
  out += escaped(text, max_chars);
  out += '\'';
  return out;
}

}  // namespace pourlab
