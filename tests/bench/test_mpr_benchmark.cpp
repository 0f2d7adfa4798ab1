// The mpr suite: every row is there, and the CPU and GPU images are vtkImageReslice's pixel for
// pixel, within float rounding, thin and as mean slabs, axial and oblique; MIP rows are the
// field's own maximum against brute force (VTK's sampled fold, and ours, fall short of it).
#include <gtest/gtest.h>

#include <set>
#include <vector>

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
  config.errorStride = 4;
  config.extremes.input = "phantom:dims=24x24x16,spacing=1.7x1.7x2.5,phases=1";
  config.extremes.size = 40;
  config.extremes.stride = 2;
  std::set<std::string> seen;
  std::vector<MprExtremeRecord> extremes;
  const MprSuiteResult result = runMprSuite(
      config, [&](const MprRecord& r) { seen.insert(r.view + r.slab + r.path); },
      [&](const MprExtremeRecord& r) { extremes.push_back(r); }, [](const MprCineRecord&) {},
      [](const std::string&) {});
  // Six cases by four paths, and the two MIP cases by the sampled fold on both paths.
  ASSERT_EQ(result.rows.size(), 2u * 3u * 4u + 2u * 2u);
  EXPECT_EQ(seen.size(), result.rows.size());
  for (const MprRecord& r : result.rows) {
    EXPECT_GT(r.ms, 0.0);
    // 10 mm at half the 4.2 mm phantom spacing: 5 gaps, 6 samples.
    EXPECT_EQ(r.samples, r.slab == "thin" ? 1 : 6);
    const bool exactMip = r.slab == "mip" && (r.path == "cpu" || r.path == "gpu");
    if (exactMip) {  // the field's own maximum, which VTK's samples miss
      EXPECT_GT(r.error.pixels, 20);
      EXPECT_LT(r.error.maxDeficit, 0.05) << r.view << " " << r.path;
      EXPECT_LT(r.error.maxExcess, 0.05) << r.view << " " << r.path;
      EXPECT_GT(r.maxDiffVsVtk, 0.05) << r.view << " " << r.path;
    } else {
      // Every other path against vtkImageReslice's general path, the optimised one included
      // (with its slab put back on the same samples): the same samples, the same image.
      EXPECT_LT(r.maxDiffVsVtk, 0.05) << r.view << " " << r.slab << " " << r.path;
    }
    if (r.slab == "mip" && !exactMip && r.path.find("sampled") != std::string::npos) {
      EXPECT_GT(r.error.belowFraction, 0.2) << r.view << " " << r.path;
    }
  }
  // The 1.7 x 1.7 x 2.5 mm section: exact on both paths, the sampled fold short.
  ASSERT_EQ(extremes.size(), 2u * 2u * 4u);
  EXPECT_EQ(result.extremes.size(), extremes.size());
  for (const MprExtremeRecord& r : extremes) {
    EXPECT_GT(r.ms, 0.0);
    EXPECT_GT(r.error.pixels, 50);
    if (r.path == "cpu" || r.path == "gpu") {
      EXPECT_LT(r.error.maxDeficit, 0.05) << r.view << " " << r.mode << " " << r.path;
      EXPECT_LT(r.error.maxExcess, 0.05) << r.view << " " << r.mode << " " << r.path;
    } else {
      EXPECT_GT(r.error.belowFraction, 0.2) << r.view << " " << r.mode << " " << r.path;
    }
  }
  EXPECT_GT(exactOverSampled(extremes, "axial", "mip", "cpu"), 0.0);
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
  EXPECT_THROW(runMprSuite(
                   config, [](const MprRecord&) {}, [](const MprExtremeRecord&) {},
                   [](const MprCineRecord&) {}, [](const std::string&) {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace cardio
