// The worst-case bound of a pattern call (pattern_cost.hpp): what counts as backtracking,
// and that everyday patterns stay far below the cap while the exponential ones do not.
#include <gtest/gtest.h>

#include "script/pattern_cost.hpp"

namespace pourlab::script {
namespace {

TEST(PatternCost, PlainTextCostsSubjectTimesNeedle) {
  EXPECT_DOUBLE_EQ(pattern_cost("abc", 99, true, false).steps, 100.0 * 4);  // no specials
  EXPECT_DOUBLE_EQ(pattern_cost("a*b", 99, true, true).steps, 100.0 * 4);   // find's plain
}

TEST(PatternCost, CountsQuantifiersThatAreFollowedByMorePattern) {
  EXPECT_EQ(pattern_cost("a*b", 10, true, false).backtracking_items, 1);
  EXPECT_EQ(pattern_cost("(%w+)=(%w+)", 10, true, false).backtracking_items, 1);
  EXPECT_EQ(pattern_cost("^%s*(.-)%s*$", 10, true, false).backtracking_items, 3);
  EXPECT_EQ(pattern_cost("%b()x%1", 10, true, false).backtracking_items, 2);
  EXPECT_EQ(pattern_cost("[%a_][%w_]*", 10, true, false).backtracking_items, 0);
  EXPECT_EQ(pattern_cost("[]*]*x", 10, true, false).backtracking_items, 1);  // ']' first in a set
  EXPECT_EQ(pattern_cost("%f[%w]%w+", 10, true, false).backtracking_items, 0);
  EXPECT_EQ(pattern_cost("a?a?b", 10, true, false).optional_items, 2);
}

TEST(PatternCost, AnchorsAndTheEndMatter) {
  // Unanchored: n + 1 starts, each (q + 1) * C(n + q, q).
  EXPECT_DOUBLE_EQ(pattern_cost("a*b", 10, true, false).steps, 11 * (2 * 11.0) + 10);
  EXPECT_DOUBLE_EQ(pattern_cost("^a*b", 10, true, false).steps, 1 * (2 * 11.0) + 10);
  // gmatch: '^' does not anchor.
  EXPECT_TRUE(pattern_cost("^a*b", 10, false, false).steps > 200);
  // x*$ is not trailing: '$' makes it backtrack.
  EXPECT_EQ(pattern_cost("a*$", 10, true, false).backtracking_items, 1);
  EXPECT_EQ(pattern_cost("(a*)", 10, true, false).backtracking_items, 0);
}

TEST(PatternCost, EverydayPatternsAreCheapAndBombsAreNot) {
  const double cap = 1e7;
  EXPECT_LT(pattern_cost("%s+", 10000, true, false).steps, cap);   // gsub of blanks
  EXPECT_LT(pattern_cost("^(%a+):(.*)$", 200, true, false).steps, cap);  // "hemisphere:r=5"
  EXPECT_LT(pattern_cost("([^,]+)", 1000, true, false).steps, cap);       // split on commas
  EXPECT_LT(pattern_cost("^%s*(.-)%s*$", 100, true, false).steps, cap);   // trim
  EXPECT_GT(pattern_cost("a*a*a*a*a*a*a*a*a*a*a*a*b", 40, true, false).steps, cap);
  EXPECT_GT(pattern_cost("(.-)(.-)(.-)(.-)(.-)x", 200, true, false).steps, cap);
  EXPECT_GT(pattern_cost(std::string(40, 'a') + "?", 40, true, false).steps, 0);
  EXPECT_GT(pattern_cost("a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?a?aaaaaaaaaaaaaaaaaaaaaaaa", 24,
                         true, false).steps,
            cap);
}

// The three examples docs/sandbox.md quotes.
TEST(PatternCost, DocumentedExamples) {
  EXPECT_DOUBLE_EQ(pattern_cost("%s+", 10000, true, false).steps, 20001);
  // anchored, q = 2: 3 * C(202, 2) + 200
  EXPECT_DOUBLE_EQ(pattern_cost("^(%a+):(.*)$", 200, true, false).steps, 3 * 20301 + 200);
  // anchored, q = 3: 4 * C(103, 3) + 100
  EXPECT_DOUBLE_EQ(pattern_cost("^%s*(.-)%s*$", 100, true, false).steps, 4 * 176851 + 100);
}

TEST(PatternCost, MalformedPatternsDoNotCrashTheEstimate) {
  for (const char* p : {"[", "[^", "%", "%b", "%f", "(", "[%", "%bx"})
    EXPECT_GE(pattern_cost(p, 10, true, false).steps, 0) << p;
}

}  // namespace
}  // namespace pourlab::script
