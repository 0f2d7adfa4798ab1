// Temporal interpolation's CPU blend: between its two phases voxel by voxel, exact at the ends,
// and closer to the true in-between heart (the phantom generated at that time) than either phase.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "core/phantom/HeartPhantom.h"
#include "core/TemporalBlend.h"

namespace cardio {
namespace {

PhaseSeries phantom(int phases) {
  PhantomOptions o = PhantomOptions::parse("size=48,noise=0");
  o.phases = phases;
  return HeartPhantom(o).generate();
}

TEST(TemporalBlend, HalfwayEveryVoxelLiesBetweenItsTwoPhases) {
  const PhaseSeries series = phantom(4);
  const Volume& a = series.phase(1).volume;
  const Volume& b = series.phase(2).volume;
  const Volume half = temporalBlend(a, b, 0.5);
  std::size_t moved = 0, strictlyBetween = 0;
  for (std::size_t i = 0; i < a.voxelCount(); ++i) {
    const int lo = std::min(a.data()[i], b.data()[i]), hi = std::max(a.data()[i], b.data()[i]);
    ASSERT_GE(half.data()[i], lo) << "voxel " << i;
    ASSERT_LE(half.data()[i], hi) << "voxel " << i;
    if (hi - lo >= 2) {
      ++moved;
      strictlyBetween += half.data()[i] > lo && half.data()[i] < hi;
    }
  }
  // The heart moves between the phases, and where it does the blend is neither phase.
  EXPECT_GT(moved, 1000u);
  EXPECT_EQ(strictlyBetween, moved);
}

TEST(TemporalBlend, WeightsZeroAndOneGiveThePhasesThemselves) {
  const PhaseSeries series = phantom(4);
  const Volume& a = series.phase(0).volume;
  const Volume& b = series.phase(1).volume;
  EXPECT_EQ(huRmse(temporalBlend(a, b, 0.0), a), 0.0);
  EXPECT_EQ(huRmse(temporalBlend(a, b, 1.0), b), 0.0);
  EXPECT_GT(huRmse(a, b), 1.0);
}

TEST(TemporalBlend, OverTheCycleIsCloserToTheTrueHeartThanShowingAPhase) {
  // Phase j of a 40-phase phantom is the true heart at t = j / 40, between phases k = j / 4 and
  // k + 1 of a 10-phase one (the same anatomy, no noise). Over the cycle, compare what the viewer
  // can show at t: phase k (interpolation off), the phase nearer in time, or the blend at weight
  // w = (j mod 4) / 4. (At single times the blend can lose: where the motion is far from linear
  // within an interval, the true heart sits close to one phase.)
  const int n = 10, m = 4;
  const PhaseSeries coarse = phantom(n);
  const PhaseSeries truth = phantom(n * m);
  double floorSum = 0, nearerSum = 0, blendSum = 0;
  for (int j = 0; j < n * m; ++j) {
    if (j % m == 0) continue;
    const int k = j / m;
    const double w = double(j % m) / m;
    const Volume& a = coarse.phase(k).volume;
    const Volume& b = coarse.phase((k + 1) % n).volume;
    const Volume& now = truth.phase(j).volume;
    floorSum += huRmse(a, now);
    nearerSum += huRmse(w < 0.5 ? a : b, now);
    blendSum += huRmse(temporalBlend(a, b, w), now);
  }
  const double count = n * (m - 1);
  std::cout << "[ blend ] mean HU RMSE vs the true heart: phase k " << floorSum / count
            << ", nearer phase " << nearerSum / count << ", blended " << blendSum / count << "\n";
  EXPECT_LT(blendSum, 0.8 * nearerSum);
  EXPECT_LT(blendSum, 0.6 * floorSum);
}

TEST(TemporalBlend, RefusesMismatchedVolumesAndBadWeights) {
  VolumeGeometry small, large;
  small.dimensions = {4, 4, 4};
  large.dimensions = {4, 4, 5};
  EXPECT_THROW(temporalBlend(Volume(small), Volume(large), 0.5), std::invalid_argument);
  EXPECT_THROW(huRmse(Volume(small), Volume(large)), std::invalid_argument);
  EXPECT_THROW(temporalBlend(Volume(small), Volume(small), 1.5), std::invalid_argument);
  EXPECT_THROW(temporalBlend(Volume(small), Volume(small), -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
