#pragma once
// How wide text is on a terminal, for the tables of `pourlab records`: a column padded by
// bytes misaligns every row after a name such as "Zoë" (2 bytes, 1 column) or "李小龍" (9
// bytes, 6 columns). Widths follow Unicode's East Asian Width: wide and fullwidth characters
// (CJK, Hangul, kana, fullwidth forms, most emoji) take 2 columns, combining marks and
// zero-width characters 0, everything else 1. Our own table of the ranges, so the answer does
// not depend on the locale the program runs in.
#include <cstddef>
#include <string>
#include <string_view>

namespace pourlab::records {

/// Columns of one code point (0, 1 or 2).
int code_point_width(char32_t c);
/// Columns of UTF-8 text; a byte that is not part of valid UTF-8 counts as one column.
std::size_t display_width(std::string_view utf8);
/// A table cell: `text` with control characters escaped (core/text_quote.hpp), cut to at most
/// `width` columns (the cut marked with "…"), and padded with spaces to exactly `width`.
std::string terminal_cell(std::string_view text, std::size_t width);

}  // namespace pourlab::records
