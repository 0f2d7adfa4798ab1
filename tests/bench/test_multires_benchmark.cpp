// `bench --suite multires` on a tiny phantom: one row per adjustment in the order none, lambda,
// exact, uniformity ordered as the optics give it, the sample-count bound, and the Fig. 12-style
// picture (four panels side by side).
#include <gtest/gtest.h>

#include "bench/MultiresBenchmark.h"
#include "io/export/ImageFile.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

TEST(MultiresBenchmark, RowsPerAdjustmentWithOrderedErrorsAndThePicture) {
  TempDir dir;
  MultiresSuiteConfig c;
  c.input = "phantom:size=48,phases=1";
  c.width = c.height = 64;
  c.fractions = {0.3};
  c.ns = {3};
  c.repeats = 1;
  c.picture = dir.file("fig12.png");
  std::vector<MultiresRecord> seen;
  const auto records = runMultiresSuite(
      c, [&](const MultiresRecord& r) { seen.push_back(r); }, [](auto&) {});
  ASSERT_EQ(records.size(), 3u);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(records[0].adjust, "none");
  EXPECT_EQ(records[1].adjust, "lambda");
  EXPECT_DOUBLE_EQ(records[1].lambda, VoiStepPolicy::kPaperLambda);
  EXPECT_EQ(records[2].adjust, "exact");
  EXPECT_LT(records[2].rmseContext, records[1].rmseContext);
  EXPECT_LT(records[1].rmseContext, records[0].rmseContext);
  for (const auto& r : records) {
    EXPECT_GT(r.speedup(), 0.0);
    EXPECT_GT(r.voiPixels, 100u);
    EXPECT_GT(r.contextPixels, 100u);
    EXPECT_NEAR(r.sampleEstimate, 1.0 / (0.3 + 0.7 / 3.0), 1e-12);
    EXPECT_GT(r.uniformRmseVoiReference, 0.0);
  }
  const RgbaImage picture = readImage(c.picture);
  EXPECT_EQ(picture.width(), 4 * 64);
  EXPECT_EQ(picture.height(), 2 * 64);
}

TEST(MultiresBenchmark, RefusesOtherMappersAndEmptySweeps) {
  MultiresSuiteConfig c;
  c.mapper = "3dtm";
  EXPECT_THROW(runMultiresSuite(
                   c, [](auto&) {}, [](auto&) {}),
               std::invalid_argument);
  c.mapper = "hwrc";
  c.ns.clear();
  EXPECT_THROW(runMultiresSuite(
                   c, [](auto&) {}, [](auto&) {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace cardio
