// `pourlab vessel` from outside (issue 2's command line): exactly the keys it promises, exact
// values, and bad input -> a one-line message naming the problem, exit code 2, no crash.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "../app/run_command.hpp"

using pourlab::testing::run_pourlab;

namespace {
nlohmann::json vessel_json(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"vessel"};
  all.insert(all.end(), args.begin(), args.end());
  all.push_back("--json");
  const auto r = run_pourlab(all);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}
bool one_line(const std::string& s) {
  return !s.empty() && s.find('\n') == s.size() - 1;
}
}  // namespace

TEST(VesselCommand, FullCubeHasTheIssuesKeysAndExactValues) {
  const auto j = vessel_json({"box:w=30,h=30,d=30"});
  for (const char* key : {"capacity", "depth", "volume", "level", "pour_point", "capacity_outer"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["capacity"].get<double>(), 27000, 1e-9);
  EXPECT_NEAR(j["depth"].get<double>(), 30, 1e-12);
  EXPECT_NEAR(j["level"].get<double>(), 15, 1e-12);
  EXPECT_NEAR(j["pour_point"][1].get<double>(), 15, 1e-12);
}

TEST(VesselCommand, VolumeTiltAndWallAreApplied) {
  // Half of a 2 cm cube: the surface through C. Tilted 90 degrees: holds nothing.
  auto j = vessel_json({"box:w=2,h=2,d=2", "--volume", "4"});
  EXPECT_NEAR(j["level"].get<double>(), 0, 1e-12);
  j = vessel_json({"box:w=2,h=2,d=2", "--phi", "90"});
  EXPECT_NEAR(j["capacity"].get<double>(), 0, 1e-9);
  // A mesh with a wall: the unit box pushed out by 0.1 but at the rim, 1.2 x 1.1 x 1.2.
  j = vessel_json({std::string(POURLAB_GEOMETRY_DATA) + "/open_box.obj,wall=0.1"});
  EXPECT_NEAR(j["capacity_outer"].get<double>(), 1.2 * 1.1 * 1.2, 1e-9);
  EXPECT_NEAR(j["capacity"].get<double>(), 1, 1e-12);
}

TEST(VesselCommand, BadInputSaysWhatInOneLineAndExitsTwo) {
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const Case cases[] = {
      {{"vessel", "cylinder:r=4"}, "needs h="},
      {{"vessel", "cylinder:r=4,h=x"}, "is not a number"},
      {{"vessel", "teapot:r=1"}, "unknown shape"},
      {{"vessel", "box:w=1,h=1,d=1", "--volume", "-1"}, "--volume"},
      {{"vessel", "box:w=1,h=1,d=1", "--theta", "abc"}, "theta"},
      {{"vessel", std::string(POURLAB_GEOMETRY_DATA) + "/nonconvex.obj"}, "not convex"},
      {{"vessel", std::string(POURLAB_GEOMETRY_DATA) + "/open_box.obj,wall=-2"}, "wall"},
  };
  for (const Case& c : cases) {
    const auto r = run_pourlab(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args[1];
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
}

TEST(VesselCommand, HelpExplainsTheConventions) {
  const auto r = run_pourlab({"vessel", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"theta", "phi", "psi", "cm", "cc", "level", "depth", "pour_point", "wall"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}
