// The EC57 / bxb beat comparison on hand-made beat lists, where every count is known.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ecg/DetectionScore.h"

using namespace cardio;

TEST(DetectionScore, CountsMatchesMissesAndExtrasWithinTheWindow) {
  const std::vector<double> ref{1.0, 2.0, 3.0, 4.0, 5.0};
  // 1.0 exact, 2.0 late by 10 ms, 3.0 missed (nearest at 3.2, outside 150 ms: a false
  // positive too), 4.0 early by 30 ms, 5.0 late by 150 ms (on the window's edge: matched).
  const std::vector<double> det{1.0, 2.01, 3.2, 3.97, 5.15};
  const DetectionScore s = DetectionScore::compare(ref, det);
  EXPECT_EQ(s.truePositives, 4u);
  EXPECT_EQ(s.falseNegatives, 1u);
  EXPECT_EQ(s.falsePositives, 1u);
  EXPECT_DOUBLE_EQ(s.sensitivity, 0.8);
  EXPECT_DOUBLE_EQ(s.positivePredictivity, 0.8);
  EXPECT_DOUBLE_EQ(s.f1, 0.8);
  EXPECT_NEAR(s.medianTimingErrorS, 0.02, 1e-12);  // errors 0, 10, 30, 150 ms
  EXPECT_NEAR(s.maxTimingErrorS, 0.15, 1e-12);
}

TEST(DetectionScore, EachBeatMatchesOnceClosestPairFirst) {
  // Two detections near one beat: one matches, one is a false positive; a detection between
  // two beats goes to the closer one.
  const DetectionScore twice = DetectionScore::compare({1.0}, {0.95, 1.02});
  EXPECT_EQ(twice.truePositives, 1u);
  EXPECT_EQ(twice.falsePositives, 1u);
  EXPECT_NEAR(twice.medianTimingErrorS, 0.02, 1e-12);
  const DetectionScore between = DetectionScore::compare({1.0, 1.25}, {1.14, 1.26});
  EXPECT_EQ(between.truePositives, 2u) << "1.26 takes 1.25, leaving 1.14 for 1.0";
  EXPECT_NEAR(between.maxTimingErrorS, 0.14, 1e-12);
}

TEST(DetectionScore, ScoresOnlyTheWindowAskedAndHandlesEmptyLists) {
  const DetectionScore s =
      DetectionScore::compare({0.5, 1.0, 2.0, 9.9}, {1.0, 2.0}, 0.15, 0.8, 9.5);
  EXPECT_EQ(s.truePositives, 2u);
  EXPECT_EQ(s.falseNegatives, 0u);
  const DetectionScore none = DetectionScore::compare({1.0, 2.0}, {});
  EXPECT_EQ(none.falseNegatives, 2u);
  EXPECT_DOUBLE_EQ(none.sensitivity, 0);
  EXPECT_DOUBLE_EQ(none.positivePredictivity, 0);
  EXPECT_DOUBLE_EQ(none.f1, 0);
  EXPECT_THROW(DetectionScore::compare({2.0, 1.0}, {}), std::invalid_argument);
  EXPECT_THROW(DetectionScore::compare({1.0}, {1.0}, 0), std::invalid_argument);
}
