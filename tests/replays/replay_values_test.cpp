// The exact-double tokens of the replay format: every finite double round-trips bit for
// bit through each of the four forms, and anything else is refused.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "task/replay_values.hpp"

namespace rv = pourlab::task::replay_values;

namespace {

// Encodes a sequence, decodes it back through a fresh column and compares bits.
std::vector<std::string> round_trip(const std::vector<double>& values) {
  rv::Column enc, dec;
  std::vector<std::string> tokens;
  for (double v : values) {
    std::string tok;
    rv::encode(v, enc, tok);
    tokens.push_back(tok);
    const auto back = rv::decode(tok, dec);
    EXPECT_TRUE(back.has_value()) << "token '" << tok << "' of " << v;
    if (back) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(*back), std::bit_cast<std::uint64_t>(v))
          << "token '" << tok << "' of " << v;
    }
    EXPECT_EQ(enc.b1, dec.b1);
    EXPECT_EQ(enc.b0, dec.b0);
  }
  return tokens;
}

}  // namespace

TEST(ReplayValues, AwkwardValuesRoundTripExactly) {
  const double inf = std::numeric_limits<double>::infinity();
  (void)inf;
  round_trip({0.0, -0.0, 0.0, 1.0, -1.0, 0.1, 1.0 / 3.0, -2.5e-310 /* subnormal */,
              std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
              std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
              std::numeric_limits<double>::min(), 1e300, -1e-300, 12.5, 12.5, 12.5,
              std::nextafter(12.5, 13.0), std::nextafter(12.5, 12.0), 3.141592653589793});
}

TEST(ReplayValues, RandomBitPatternsRoundTripExactly) {
  std::mt19937_64 rng(7);
  std::vector<double> values;
  while (values.size() < 20000) {
    const double v = std::bit_cast<double>(rng());
    if (std::isfinite(v)) values.push_back(v);
  }
  round_trip(values);
}

TEST(ReplayValues, SmoothMotionIsShorterThanDecimal) {
  // A cup swinging at 120 Hz: positions of ~10 cm changing by ~0.1 cm a step.
  std::vector<double> values;
  for (int i = 0; i < 2000; ++i) values.push_back(10.0 + 5.0 * std::sin(0.01 * i + 0.3));
  const auto tokens = round_trip(values);
  std::size_t total = 0;
  for (const auto& t : tokens) total += t.size();
  // 17 significant digits plus a point would be 18 characters a value.
  EXPECT_LT(static_cast<double>(total) / static_cast<double>(tokens.size()), 12.0);
}

TEST(ReplayValues, UnchangedIsEqualsSign) {
  const auto t = round_trip({4.25, 4.25, 4.25});
  EXPECT_EQ(t[0], "4.25");
  EXPECT_EQ(t[1], "=");
  EXPECT_EQ(t[2], "=");
}

TEST(ReplayValues, ShortDecimalsStayReadable) {
  const auto t = round_trip({0.0, 1.5, -2, 100});
  EXPECT_EQ(t[0], "=");  // a column starts at +0.0
  EXPECT_EQ(t[1], "1.5");
  EXPECT_EQ(t[2], "-2");
  EXPECT_EQ(t[3], "100");
}

TEST(ReplayValues, NegativeZeroIsKept) {
  const auto t = round_trip({-0.0});
  EXPECT_EQ(t[0], "-0");
}

TEST(ReplayValues, DeltaFormsDecodeAsDocumented) {
  rv::Column c;
  ASSERT_EQ(*rv::decode("1", c), 1.0);
  const auto one = std::bit_cast<std::uint64_t>(1.0);
  // ~1: the next double above 1.
  EXPECT_EQ(*rv::decode("~1", c), std::bit_cast<double>(one + 1));
  // ^0 after 1, 1+ulp: the linear prediction 1 + 2 ulp.
  EXPECT_EQ(*rv::decode("^0", c), std::bit_cast<double>(one + 2));
  // ~-z (base 36: z = 35).
  EXPECT_EQ(*rv::decode("~-z", c), std::bit_cast<double>(one + 2 - 35));
}

TEST(ReplayValues, BadTokensAreRefusedAndLeaveTheColumnAlone) {
  for (const char* bad : {"", " ", "nan", "inf", "-inf", "NaN", "0x1p3", "1,5", "1.5x", "~", "^",
                          "~-", "~+1", "~A", "^Z", "~1 ", "==", "= ", "1e999", "-", "+1", ".", "e5",
                          "~zzzzzzzzzzzzzzzzzzzz"}) {
    rv::Column c;
    c.push(std::bit_cast<std::uint64_t>(2.0));
    const auto before = c.b1;
    EXPECT_FALSE(rv::decode(bad, c).has_value()) << "'" << bad << "'";
    EXPECT_EQ(c.b1, before) << "'" << bad << "'";
  }
}

TEST(ReplayValues, DeltaToANonFiniteValueIsRefused) {
  rv::Column c;
  ASSERT_TRUE(rv::decode("1.7976931348623157e308", c));  // max double
  EXPECT_FALSE(rv::decode("~1", c).has_value());          // its bits + 1 = +infinity
}
