#include "core/text_quote.hpp"

#include <gtest/gtest.h>

namespace pourlab {
namespace {

TEST(TextQuote, ControlCharactersAreEscapedSoAMessageStaysOneLine) {
  EXPECT_EQ(quote("a\nb\r\tc"), "'a\\nb\\r\\tc'");
  EXPECT_EQ(quote(std::string("x\0y", 3)), "'x\\x00y'");
  EXPECT_EQ(quote("\x1b[31mred"), "'\\x1B[31mred'");
  EXPECT_EQ(escaped("back\\slash"), "back\\\\slash");
  EXPECT_EQ(quote("plain é 日本"), "'plain é 日本'");
}

TEST(TextQuote, LongValuesAreCutWithTheirLength) {
  const std::string long_value(100000, 'a');
  const std::string q = quote(long_value);
  EXPECT_LT(q.size(), 120u);
  EXPECT_NE(q.find("(100000 bytes)"), std::string::npos);
}

TEST(TextQuote, ACutNeverSplitsAUtf8Character) {
  std::string s(79, 'a');
  s += "日本語";  // the cut at 80 bytes falls inside the first character
  const std::string e = escaped(s, 80);
  EXPECT_EQ(e.substr(0, 79), std::string(79, 'a'));
  EXPECT_EQ(e.substr(79, 4), "... ");
}

}  // namespace
}  // namespace pourlab
