#pragma once
// A frame against its committed golden picture (tests/render/golden/NAME.png) with the
// tolerance of every golden test: mean channel difference under 1 (of 255) and at most 0.2 %
// of pixels off by more than 24 -- tighter than the thinnest thing that matters (the stream
// covers about 0.5 % of a 640x360 frame; GoldenCompare.ToleranceCatchesAMissingStream keeps
// this honest). POURLAB_UPDATE_GOLDEN=1 rewrites the golden instead (look at it first).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "image_compare.hpp"
#include "render/render.hpp"

namespace pourlab::render::testing {

constexpr double kGoldenMeanLimit = 1.0;
constexpr double kGoldenFractionLimit = 0.002;

inline void expect_golden(const Image& got, const std::string& name) {
  const std::string golden = std::string(POURLAB_GOLDEN_DIR) + "/" + name + ".png";
  if (const char* u = std::getenv("POURLAB_UPDATE_GOLDEN"); u != nullptr && std::string(u) == "1") {
    write_png(golden, got);
    GTEST_SKIP() << "rewrote " << golden;
  }
  const auto d = compare(got, read_png(golden));
  const std::string actual = ::testing::TempDir() + "/" + name + ".actual.png";
  if (d.mean_abs >= kGoldenMeanLimit || d.fraction_over >= kGoldenFractionLimit) write_png(actual, got);
  EXPECT_LT(d.mean_abs, kGoldenMeanLimit) << "see " << actual;
  EXPECT_LT(d.fraction_over, kGoldenFractionLimit) << "see " << actual;
}

}  // namespace pourlab::render::testing
