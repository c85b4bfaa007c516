#include "core/strict_number.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/errors.hpp"

namespace pourlab {
namespace {

TEST(StrictNumber, WholeFiniteTokensAreRead) {
  EXPECT_EQ(parse_double("2.5", "x"), 2.5);
  EXPECT_EQ(parse_double("-1e-3", "x"), -1e-3);
  EXPECT_EQ(parse_double("+7", "x"), 7.0);
  EXPECT_EQ(parse_int("42", "n", 0, 100), 42);
  EXPECT_EQ(parse_int("-3", "n", -10, 10), -3);
  EXPECT_EQ(parse_int("+3", "n", -10, 10), 3);
}

TEST(StrictNumber, PartialEmptyAndNonFiniteTokensAreRefused) {
  for (const char* bad : {"", " 1", "1 ", "2,5", "12abc", "nan", "NaN", "inf", "-inf", "1e999", "+-1", "++1", "0x10", "."})
    EXPECT_THROW(parse_double(bad, "x"), InputError) << "'" << bad << "'";
  for (const char* bad : {"", "4.0", "1e3", "0x10", "+-1", "-", "9223372036854775808", "18446744073709551615", "1 "})
    EXPECT_THROW(parse_int(bad, "n", std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max()), InputError)
        << "'" << bad << "'";
}

TEST(StrictNumber, RangesAreEnforcedAndNamed) {
  EXPECT_THROW(parse_int("-1", "--steps", 0, 1000), InputError);
  EXPECT_THROW(parse_int("1001", "--steps", 0, 1000), InputError);
  EXPECT_THROW(parse_double_in("1e300", "--gain", 0.0, 10.0), InputError);
  try {
    parse_int("-1", "--steps", 0, 1000);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--steps: '-1' is out of range [0, 1000]");
  }
  try {
    parse_double("2,5", "mesh.obj:3");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "mesh.obj:3: '2,5' is not a finite number");
  }
}

TEST(StrictNumber, IsDoubleAgreesWithParse) {
  EXPECT_TRUE(is_double("3"));
  EXPECT_FALSE(is_double("3x"));
  EXPECT_FALSE(is_double("nan"));
}

TEST(StrictNumber, UnsignedTakesAll64BitsAndRefusesAMinus) {
  EXPECT_EQ(parse_uint("18446744073709551615", "--seed", UINT64_MAX), UINT64_MAX);
  EXPECT_EQ(parse_uint("+7", "--seed", 10), 7u);
  // strtoull would wrap "-1" to 2^64 - 1 (issue 23, finding 6).
  for (const char* bad : {"-1", "-0", "", "1.0", "18446744073709551616", "0x10", " 1"})
    EXPECT_THROW(parse_uint(bad, "--seed", UINT64_MAX), InputError) << bad;
  EXPECT_THROW(parse_uint("11", "--seed", 10), InputError);
}

}  // namespace
}  // namespace pourlab
