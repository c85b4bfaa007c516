// The edit distance and the suggestion the strict task tables give.
#include <gtest/gtest.h>

#include <array>
#include <string_view>

#include "script/did_you_mean.hpp"

namespace pourlab::script {
namespace {

TEST(EditDistance, CountsEachKindOfTypoAsOne) {
  EXPECT_EQ(edit_distance("update", "update"), 0u);
  EXPECT_EQ(edit_distance("updat", "update"), 1u);       // missing
  EXPECT_EQ(edit_distance("updatte", "update"), 1u);     // extra
  EXPECT_EQ(edit_distance("upbate", "update"), 1u);      // wrong
  EXPECT_EQ(edit_distance("tiem_limit", "time_limit"), 1u);  // swapped
  EXPECT_EQ(edit_distance("dmeo", "demo"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);  // the restricted form: no edit of a swapped pair
}

TEST(NearestName, SuggestsOnlyWhatIsNearEnough) {
  constexpr std::array<std::string_view, 5> keys = {"title", "brief", "time_limit", "update", "demo"};
  EXPECT_EQ(nearest_name("updat", keys), "update");
  EXPECT_EQ(nearest_name("tiem_limit", keys), "time_limit");
  EXPECT_EQ(nearest_name("breif", keys), "brief");
  EXPECT_EQ(nearest_name("colour", keys), "");     // nothing like it
  EXPECT_EQ(nearest_name("x", keys), "");
  EXPECT_EQ(did_you_mean("dmeo", keys), " (did you mean 'demo'?)");
  EXPECT_EQ(did_you_mean("zzzz", keys), "");
}

}  // namespace
}  // namespace pourlab::script
