#pragma once
// UTF-8 decoding, one code point at a time: what the renderer's text, the terminal's column
// widths and the trainee-name check all read names and briefs with.
//
//   for (std::size_t i = 0; i < text.size();) draw(next_code_point(text, i));
#include <cstddef>
#include <string_view>

namespace pourlab {

/// U+FFFD, what an invalid byte decodes to.
inline constexpr char32_t kReplacementCharacter = 0xFFFD;

/// The length (1..4) of the strict UTF-8 sequence at text[i], with its code point in `cp`;
/// 0 when the bytes there are not one (a stray continuation byte, a cut sequence, an overlong
/// form, a surrogate, a value past U+10FFFF).
std::size_t utf8_sequence(std::string_view text, std::size_t i, char32_t& cp);

/// The code point at text[i], advancing i past it; an invalid byte decodes to U+FFFD and is
/// skipped alone, so decoding always moves on and never reads past the end.
char32_t next_code_point(std::string_view text, std::size_t& i);

/// The start of the code point before text[i] (0 at the start): where a cut keeps whole characters.
std::size_t previous_code_point_start(std::string_view text, std::size_t i);

/// How many of text's bytes to keep to cut it to at most `max_bytes` without splitting a
/// character: a cut inside one left half of it, which the renderer draws as U+FFFD.
std::size_t whole_characters_within(std::string_view text, std::size_t max_bytes);

}  // namespace pourlab
