// The study's HU histogram: every voxel of every phase counted once, in the bin its HU falls
// in, values outside the range in the end bins; the log display scale.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/HuHistogram.h"

namespace cardio {
namespace {

PhaseSeries twoPhases() {
  VolumeGeometry g;
  g.dimensions = {10, 10, 10};
  PhaseSeries series(800);
  for (int p = 0; p < 2; ++p) {
    Volume v(g, -1000);
    // Phase 0: 100 voxels at 400 HU; phase 1: 10 at 400 HU, one at 3000 HU (above the range)
    // and one at -2000 HU (below it).
    const int bright = p == 0 ? 100 : 10;
    for (int i = 0; i < bright; ++i) v.data()[i] = 400;
    if (p == 1) {
      v.data()[500] = 3000;
      v.data()[501] = -2000;
    }
    series.add(std::move(v), 50.0 * p);
  }
  return series;
}

TEST(HuHistogram, CountsEveryVoxelOfEveryPhaseInItsBin) {
  const HuHistogram h(twoPhases(), 16, -1024, 1024);  // 128 HU per bin
  EXPECT_DOUBLE_EQ(h.binWidth(), 128);
  EXPECT_EQ(h.total(), 2000u);
  std::uint64_t sum = 0;
  for (auto c : h.counts()) sum += c;
  EXPECT_EQ(sum, 2000u);
  // -1000 HU: bin 0 (plus the -2000 voxel clamped there); 400 HU: bin (400 + 1024) / 128 = 11;
  // 3000 HU: the last bin.
  EXPECT_EQ(h.counts()[0], 2000u - 110 - 2 + 1);
  EXPECT_EQ(h.counts()[11], 110u);
  EXPECT_EQ(h.counts()[15], 1u);
  for (int b : {1, 5, 10, 12, 14}) EXPECT_EQ(h.counts()[b], 0u) << b;
}

TEST(HuHistogram, LogScaleIsOneAtThePeakAndLogarithmicBelow) {
  const HuHistogram h(twoPhases(), 16, -1024, 1024);
  const std::vector<float> s = h.logScaled();
  EXPECT_FLOAT_EQ(s[0], 1.0f);
  EXPECT_NEAR(s[11], std::log1p(110.0) / std::log1p(1889.0), 1e-6);
  EXPECT_FLOAT_EQ(s[15], static_cast<float>(std::log(2.0) / std::log1p(1889.0)));
  EXPECT_FLOAT_EQ(s[3], 0.0f);
}

TEST(HuHistogram, RefusesABadRange) {
  EXPECT_THROW(HuHistogram(twoPhases(), 0, -1024, 1024), std::invalid_argument);
  EXPECT_THROW(HuHistogram(twoPhases(), 8, 100, 100), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
