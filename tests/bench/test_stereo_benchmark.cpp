// The stereo suite on a small phantom: every output gets a row, one upload serves both eyes,
// the eyes are within the mapper's usual error of the reference through their own cameras, and
// the ratios are stereo fps over the mono row's.
#include <gtest/gtest.h>

#include <stdexcept>

#include "bench/StereoBenchmark.h"

namespace cardio {
namespace {

TEST(StereoBenchmark, EveryOutputAgainstMonoWithEachEyesError) {
  StereoSuiteConfig c;
  c.input = "phantom:size=48,phases=2";
  c.width = 64, c.height = 48;
  c.rounds = 2, c.repeats = 1;
  const auto records = runStereoSuite(c, [](const std::string&) {});
  ASSERT_EQ(records.size(), 8u);
  EXPECT_EQ(records[0].output, "mono");
  EXPECT_DOUBLE_EQ(records[0].ratio, 1.0);
  ASSERT_EQ(records[6].output, "mono+multires");
  EXPECT_EQ(records[7].output, "pair+multires");
  EXPECT_DOUBLE_EQ(records[6].ratio, 1.0);
  for (const StereoRecord& r : records) {
    EXPECT_EQ(r.uploads, 1) << r.output;  // both eyes, every repeat: one upload
    EXPECT_GT(r.msRender, 0) << r.output;
    EXPECT_GT(r.ratio, 0) << r.output;
    // Each row against the mono frame with the same multiresolution setting.
    const StereoRecord& mono =
        r.output.find("+multires") != std::string::npos ? records[6] : records[0];
    EXPECT_NEAR(r.ratio, mono.ms() / r.ms(), 1e-9) << r.output;
    // The same eye camera as the reference: hwrc's ordinary error (that of its mono frame), not a
    // shifted image's (tens of /255).
    // (With multiresolution, that of the mono multires frame: the coarse context costs error.)
    EXPECT_LT(r.rmseLeft, 1.5 * mono.rmseLeft) << r.output;
    EXPECT_LT(r.rmseRight, 1.5 * mono.rmseLeft) << r.output;
  }
  EXPECT_EQ(records[0].msCompose, 0.0);
  EXPECT_GT(records[2].msCompose, 0.0);  // the anaglyph is composed
}

TEST(StereoBenchmark, RefusesBadSizes) {
  StereoSuiteConfig c;
  c.width = 4;
  EXPECT_THROW(runStereoSuite(c, [](const std::string&) {}), std::invalid_argument);
  c.width = 65;  // sbs-half needs an even width
  EXPECT_THROW(runStereoSuite(c, [](const std::string&) {}), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
