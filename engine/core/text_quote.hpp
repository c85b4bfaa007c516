#pragma once
// Quoting what a person or a file gave us inside a one-line message: control characters
// (newline, CR, tab, ESC, DEL, ...) are escaped as \n, \r, \t or \xHH, and a value longer
// than `max_chars` bytes is cut with "..." and its full length, so a message is always one
// line of bounded size (docs/conventions.md, "Messages").
#include <cstddef>
#include <string>
#include <string_view>

namespace pourlab {

/// `text` between single quotes, escaped and cut: quote("a\nb") == "'a\\nb'".
std::string quote(std::string_view text, std::size_t max_chars = 80);

/// `text` escaped and cut as quote() does, without the quotes.
std::string escaped(std::string_view text, std::size_t max_chars = 80);

}  // namespace pourlab
