#include "core/utf8.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace pourlab {
namespace {

std::vector<char32_t> decode(std::string_view s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) out.push_back(next_code_point(s, i));
  return out;
}

TEST(Utf8, DecodesOneToFourByteSequences) {
  EXPECT_EQ(decode("a\xC3\xA9\xE3\x81\x8B\xF0\x9F\x8D\xB5"),
            (std::vector<char32_t>{U'a', U'\u00E9', U'\u304B', U'\U0001F375'}));  // a é か 🍵
}

TEST(Utf8, InvalidBytesBecomeOneReplacementEachAndDecodingMovesOn) {
  // A stray continuation byte, a cut sequence at the end, an overlong '/', a surrogate.
  EXPECT_EQ(decode("\x80x"), (std::vector<char32_t>{kReplacementCharacter, U'x'}));
  EXPECT_EQ(decode("x\xE3\x81"), (std::vector<char32_t>{U'x', kReplacementCharacter, kReplacementCharacter}));
  EXPECT_EQ(decode("\xC0\xAF"), (std::vector<char32_t>{kReplacementCharacter, kReplacementCharacter}));
  char32_t cp = 0;
  EXPECT_EQ(utf8_sequence("\xED\xA0\x80", 0, cp), 0u);
  EXPECT_EQ(utf8_sequence("\xF4\x90\x80\x80", 0, cp), 0u);  // past U+10FFFF
  EXPECT_EQ(utf8_sequence("ab", 2, cp), 0u);                // past the end
}

TEST(Utf8, PreviousCodePointStartKeepsWholeCharacters) {
  const std::string s = "a\xE3\x81\x8B" "b";  // a か b
  EXPECT_EQ(previous_code_point_start(s, 5), 4u);
  EXPECT_EQ(previous_code_point_start(s, 4), 1u);
  EXPECT_EQ(previous_code_point_start(s, 1), 0u);
  EXPECT_EQ(previous_code_point_start(s, 0), 0u);
  EXPECT_EQ(previous_code_point_start("\x80\x80", 2), 1u);  // no lead byte: one byte back
}

TEST(Utf8, WholeCharactersWithinNeverCutsACharacter) {
  const std::string s = "a\xE3\x81\x8B" "b";  // a か b
  EXPECT_EQ(whole_characters_within(s, 9), 5u);  // short enough: all of it
  EXPECT_EQ(whole_characters_within(s, 5), 5u);
  EXPECT_EQ(whole_characters_within(s, 4), 4u);  // a か
  EXPECT_EQ(whole_characters_within(s, 3), 1u);  // inside か: a alone
  EXPECT_EQ(whole_characters_within(s, 2), 1u);
  EXPECT_EQ(whole_characters_within(s, 0), 0u);
}

}  // namespace
}  // namespace pourlab
