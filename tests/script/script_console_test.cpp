// The print console: lines pass on and are kept, newest last; past the cap one truncation
// line and nothing more, so a print loop cannot flood the terminal or memory.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "script/script_console.hpp"
#include "script/sandbox.hpp"

namespace pourlab::script {
namespace {

TEST(ScriptConsole, PassesLinesOnAndKeepsTheNewest) {
  std::vector<std::string> out;
  ConsoleLimits lim;
  lim.kept_lines = 3;
  ScriptConsole c([&](std::string_view l) { out.emplace_back(l); }, lim);
  for (int i = 1; i <= 5; ++i) c.add("line " + std::to_string(i));
  EXPECT_EQ(out.size(), 5u);
  EXPECT_EQ(c.last(10), (std::vector<std::string>{"line 3", "line 4", "line 5"}));
  EXPECT_EQ(c.last(1), (std::vector<std::string>{"line 5"}));
  EXPECT_FALSE(c.truncated());
}

TEST(ScriptConsole, StopsAfterTheLineCapWithOneTruncationLine) {
  std::vector<std::string> out;
  ConsoleLimits lim;
  lim.max_lines = 4;
  ScriptConsole c([&](std::string_view l) { out.emplace_back(l); }, lim);
  for (int i = 0; i < 100; ++i) c.add("x");
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out.back(), kPrintTruncated);
  EXPECT_TRUE(c.truncated());
  EXPECT_EQ(c.lines(), 4u);
}

TEST(ScriptConsole, StopsAfterTheByteCapAndCutsLongLines) {
  std::vector<std::string> out;
  ConsoleLimits lim;
  lim.max_bytes = 100;
  lim.max_line_bytes = 30;
  ScriptConsole c([&](std::string_view l) { out.emplace_back(l); }, lim);
  c.add(std::string(500, 'a'));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].substr(0, 30), std::string(30, 'a'));
  EXPECT_NE(out[0].find("line cut"), std::string::npos);
  for (int i = 0; i < 10; ++i) c.add(std::string(20, 'b'));
  EXPECT_LE(c.bytes(), 100u);
  EXPECT_EQ(out.back(), kPrintTruncated);
}

// A script printing in an endless loop: the time budget ends the loop, and the console has
// passed on no more than its cap.
TEST(ScriptConsole, APrintLoopInTheSandboxIsCapped) {
  std::size_t passed = 0;
  ScriptConsole c([&](std::string_view) { ++passed; });
  SandboxOptions o;
  o.limits.instructions = 2'000'000;
  o.print = [&](std::string_view l) { c.add(l); };
  Sandbox box(o);
  EXPECT_THROW(box.run_string("while true do print('again and again') end", "loop.lua", 0), ScriptError);
  EXPECT_TRUE(c.truncated());
  EXPECT_EQ(passed, ConsoleLimits{}.max_lines + 1);
  EXPECT_EQ(c.last(1).front(), kPrintTruncated);
  EXPECT_EQ(c.last(2).front(), "loop.lua:1: again and again");
}

}  // namespace
}  // namespace pourlab::script
