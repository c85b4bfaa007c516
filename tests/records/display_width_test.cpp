// Terminal widths of what people type (records/display_width.hpp): the records' tables pad by
// columns, so a row after "Zoë" or "李小龍" lines up with the others.
#include <gtest/gtest.h>

#include "records/display_width.hpp"

namespace pourlab::records {
namespace {

TEST(DisplayWidth, CountsColumnsNotBytes) {
  EXPECT_EQ(display_width(""), 0u);
  EXPECT_EQ(display_width("Ana"), 3u);
  EXPECT_EQ(display_width("Zoë"), 3u);                 // 4 bytes
  EXPECT_EQ(display_width("Müller"), 6u);
  EXPECT_EQ(display_width("李小龍"), 6u);               // 9 bytes, wide
  EXPECT_EQ(display_width("김민지"), 6u);               // Hangul
  EXPECT_EQ(display_width("ｶﾀｶﾅ"), 4u);                 // halfwidth katakana stay narrow
  EXPECT_EQ(display_width("ＡＢ"), 4u);                 // fullwidth Latin
  EXPECT_EQ(display_width("e\xCC\x81"), 1u);            // e + a combining acute
  EXPECT_EQ(display_width("\xF0\x9F\x98\x80"), 2u);     // an emoji
  EXPECT_EQ(display_width("\xF0\xA0\x80\x80"), 2u);     // CJK extension B (4 bytes)
  EXPECT_EQ(display_width("\xFF" "a"), 2u);             // a stray byte counts one
  EXPECT_EQ(display_width("\xE6\x9D"), 2u);             // a cut sequence: its bytes one each
}

TEST(DisplayWidth, CellsAreCutAndPaddedToColumns) {
  EXPECT_EQ(terminal_cell("Zoë", 5), "Zoë  ");
  EXPECT_EQ(terminal_cell("李小龍", 8), "李小龍  ");
  EXPECT_EQ(terminal_cell("李小龍", 5), "李小\xE2\x80\xA6");      // 2 + 2 + the mark
  EXPECT_EQ(terminal_cell("李小龍", 4), "李\xE2\x80\xA6 ");       // a wide one never split
  EXPECT_EQ(terminal_cell("abcdef", 4), "abc\xE2\x80\xA6");
  EXPECT_EQ(terminal_cell("a\nb", 6), "a\\nb  ");                 // escaped before measuring
  for (const char* s : {"Zoë", "李小龍", "<script>", "e\xCC\x81t\xC3\xA9", "\xF0\x9F\x98\x80x", "abcdefghijklmnop"})
    for (std::size_t w = 1; w < 12; ++w) EXPECT_EQ(display_width(terminal_cell(s, w)), w) << s << " " << w;
}

}  // namespace
}  // namespace pourlab::records
