// The R-R estimator's rules on hand-made interval series.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ecg/RrEstimator.h"

using namespace cardio;

TEST(RrEstimator, AveragesTheLastEightAcceptedIntervals) {
  RrEstimator e;
  EXPECT_THROW(e.predictedS(), std::logic_error);
  for (double rr : {0.80, 0.82, 0.84, 0.86, 0.88, 0.90, 0.92, 0.94, 0.96, 0.98})
    EXPECT_TRUE(e.addInterval(rr));
  EXPECT_NEAR(e.averageS(), (0.84 + 0.98) / 2, 1e-12);  // 0.84 .. 0.98
  EXPECT_NEAR(e.predictedS(), e.averageS(), 1e-12);
  EXPECT_THROW(e.addInterval(0), std::invalid_argument);
}

TEST(RrEstimator, PvcDoesNotRescaleAndItsPauseIsExpected) {
  RrEstimator e;
  for (int i = 0; i < 8; ++i) e.addInterval(1.0);
  ASSERT_TRUE(e.regular());
  EXPECT_FALSE(e.addInterval(0.6));  // premature: outside 80-120 %
  EXPECT_NEAR(e.averageS(), 1.0, 1e-12);
  EXPECT_NEAR(e.predictedS(), 1.4, 1e-12) << "the compensatory pause";
  EXPECT_FALSE(e.addInterval(1.4));  // the pause, also outside: still not a new rate
  EXPECT_NEAR(e.predictedS(), 1.0, 1e-12);
  EXPECT_TRUE(e.addInterval(1.0));
  EXPECT_NEAR(e.predictedS(), 1.0, 1e-12);
}

TEST(RrEstimator, NewSustainedRateIsAdoptedAtItsSecondBeat) {
  RrEstimator e;
  for (int i = 0; i < 8; ++i) e.addInterval(1.0);
  EXPECT_FALSE(e.addInterval(0.667));
  EXPECT_TRUE(e.addInterval(0.667));
  EXPECT_NEAR(e.predictedS(), 0.667, 1e-12);
  EXPECT_TRUE(e.addInterval(0.66));
}

TEST(RrEstimator, IrregularRhythmGetsNoCompensatoryPause) {
  RrEstimator e;
  for (double rr : {0.6, 0.7, 0.55, 0.68, 0.62, 0.72, 0.58, 0.66}) e.addInterval(rr);
  EXPECT_FALSE(e.regular());
  const double average = e.averageS();
  e.addInterval(0.4);
  EXPECT_NEAR(e.predictedS(), average, 1e-12);
}
