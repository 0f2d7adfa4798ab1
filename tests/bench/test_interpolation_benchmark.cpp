// The interpolation suite: every time of the truth gets a row, the phase times show the phase
// exactly, the blend beats phase k against the true heart and moves in smaller steps, and the
// picture is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "io/export/ImageFile.h"
#include "bench/InterpolationBenchmark.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

InterpolationSuiteConfig tiny() {
  InterpolationSuiteConfig c;
  c.phantom = "size=40,noise=0";
  c.phases = 5;
  c.subdivisions = 2;
  c.width = c.height = 48;
  return c;
}

TEST(InterpolationBenchmark, BlendIsNearerTheTrueHeartAndMovesInSmallerSteps) {
  TempDir dir;
  InterpolationSuiteConfig c = tiny();
  c.picture = (dir.path() / "interpolation.png").string();
  InterpolationSummary s;
  int seen = 0;
  const auto records = runInterpolationSuite(
      c, [&](const InterpolationRecord&) { ++seen; }, [](const std::string&) {}, s);
  ASSERT_EQ(records.size(), 10u);
  EXPECT_EQ(seen, 10);
  for (std::size_t j = 0; j < records.size(); j += 2) {
    // At phase k's own time the phantom is phase k: nothing to interpolate.
    EXPECT_EQ(records[j].huBlend, 0.0) << j;
    EXPECT_EQ(records[j].imageBlend, 0.0) << j;
    EXPECT_EQ(records[j].weight, 0.0) << j;
  }
  EXPECT_DOUBLE_EQ(records[3].time, 0.3);
  EXPECT_EQ(records[3].first, 1);
  EXPECT_DOUBLE_EQ(records[3].weight, 0.5);
  EXPECT_GT(s.huPhase, 1.0);
  EXPECT_LT(s.huBlend, s.huPhase);
  EXPECT_LT(s.imageBlend, s.imagePhase);
  EXPECT_GT(s.maxStepPhase, 0.0);
  EXPECT_LT(s.maxStepBlend, s.maxStepPhase);
  EXPECT_GE(s.pictureTime, 0.0);
  const RgbaImage picture = readImage(c.picture);
  EXPECT_EQ(picture.width(), 3 * 48);
  EXPECT_EQ(picture.height(), 2 * 48);
}

TEST(InterpolationBenchmark, RefusesBadSettings) {
  InterpolationSummary s;
  const auto none = [](const InterpolationRecord&) {};
  const auto quiet = [](const std::string&) {};
  auto c = tiny();
  c.phases = 1;
  EXPECT_THROW(runInterpolationSuite(c, none, quiet, s), std::invalid_argument);
  c = tiny();
  c.subdivisions = 1;
  EXPECT_THROW(runInterpolationSuite(c, none, quiet, s), std::invalid_argument);
  c = tiny();
  c.width = 0;
  EXPECT_THROW(runInterpolationSuite(c, none, quiet, s), std::invalid_argument);
  c = tiny();
  c.phantom = "size=40,bogus=1";
  EXPECT_THROW(runInterpolationSuite(c, none, quiet, s), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
