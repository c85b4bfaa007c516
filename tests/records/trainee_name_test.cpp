// Trainee names (game/records/trainee_name.hpp): any Unicode up to the documented limit is
// taken as given; what a name cannot be is refused with a reason.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "records/trainee_name.hpp"

namespace pourlab::records {
namespace {

TEST(TraineeName, TakesAnyUnicodeQuotesAndMarkup) {
  for (const char* name : {"Ana", "Zoë O'Brien", "\"quoted\"", "<script>alert(1)</script>", "日本語の名前",
                           "emoji 🍵🧪", "a  b", "Ünïcödé-ñame"})
    EXPECT_EQ(trainee_name_problem(name), "") << name;
}

TEST(TraineeName, CountsCharactersNotBytes) {
  std::string two_hundred;
  for (int i = 0; i < 200; ++i) two_hundred += "é";  // 400 bytes, 200 characters
  EXPECT_EQ(trainee_name_problem(two_hundred), "");
  EXPECT_NE(trainee_name_problem(two_hundred + "x").find("at most 200"), std::string::npos);
  EXPECT_NE(trainee_name_problem(std::string(10000, 'x')).find("10000 characters"), std::string::npos);
}

TEST(TraineeName, RefusesEmptyControlAndInvalidUtf8) {
  EXPECT_NE(trainee_name_problem("").find("empty"), std::string::npos);
  EXPECT_NE(trainee_name_problem("   ").find("empty"), std::string::npos);
  EXPECT_NE(trainee_name_problem("a\nb").find("control"), std::string::npos);
  EXPECT_NE(trainee_name_problem("a\x1b[31mred").find("control"), std::string::npos);
  EXPECT_NE(trainee_name_problem("bad \xff byte").find("UTF-8"), std::string::npos);
  EXPECT_NE(trainee_name_problem("\xc0\xaf").find("UTF-8"), std::string::npos) << "an overlong '/'";
  EXPECT_NE(trainee_name_problem("\xed\xa0\x80").find("UTF-8"), std::string::npos) << "a surrogate";
  try {
    check_trainee_name("a\nb");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "the message stays one line";
  }
}

}  // namespace
}  // namespace pourlab::records
