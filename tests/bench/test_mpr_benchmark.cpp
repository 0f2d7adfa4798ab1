// The mpr suite: every row is there, and the CPU and GPU images are vtkImageReslice's pixel for
// pixel, within float rounding, thin and as slabs, axial and oblique.
#include <gtest/gtest.h>

#include <set>

#include "bench/MprBenchmark.h"

namespace cardio {
namespace {

TEST(MprBenchmark, OursEqualVtkImageResliceOnTheSameLattice) {
  MprSuiteConfig config;
  config.input = "phantom:size=48,phases=1,noise=20";
  config.size = 64;
  config.spacingMm = 1.3;
  config.repeats = 1;
  config.cineInput = "phantom:size=32,phases=4";
  config.cineFrames = 2;
  std::set<std::string> seen;
  const MprSuiteResult result = runMprSuite(
      config, [&](const MprRecord& r) { seen.insert(r.view + r.slab + r.path); },
      [](const MprCineRecord&) {}, [](const std::string&) {});
  ASSERT_EQ(result.rows.size(), 2u * 3u * 4u);
  EXPECT_EQ(seen.size(), result.rows.size());
  for (const MprRecord& r : result.rows) {
    EXPECT_GT(r.ms, 0.0);
    // Every path against vtkImageReslice's general path, the optimised one included (with its
    // slab put back on the same samples).
    EXPECT_LT(r.maxDiffVsVtk, 0.05) << r.view << " " << r.slab << " " << r.path;
    // 10 mm at half the 4.2 mm phantom spacing: 5 gaps, 6 samples.
    EXPECT_EQ(r.samples, r.slab == "thin" ? 1 : 6);
  }
  EXPECT_GT(speedupOverVtk(result.rows, "oblique", "mip", "cpu"), 0.0);
  ASSERT_EQ(result.cine.size(), 2u);
  for (const MprCineRecord& c : result.cine) {
    EXPECT_GT(c.fps, 0.0);
    EXPECT_EQ(c.phases, 4);
    EXPECT_DOUBLE_EQ(c.targetFps, 4 * 75.0 / 60.0);
    // The CPU and GLSL cines agree within float rounding (the phantom spans about 3000 HU).
    EXPECT_GE(c.maxDiffVsOther, 0.0);
    EXPECT_LT(c.maxDiffVsOther, 0.05);
  }
}

TEST(MprBenchmark, RefusesABadConfiguration) {
  MprSuiteConfig config;
  config.size = 2;
  EXPECT_THROW(
      runMprSuite(
          config, [](const MprRecord&) {}, [](const MprCineRecord&) {}, [](const std::string&) {}),
      std::invalid_argument);
}

}  // namespace
}  // namespace cardio
