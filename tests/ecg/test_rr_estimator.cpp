// The R-R estimator's rules on hand-made interval series.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ecg/RrEstimator.h"
#include "ecg/SinusCyclePredictor.h"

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

// With QRS widths (the detectors measure them at half height): a wide premature beat is
// ventricular and its compensatory pause is expected; a narrow one may start a new rate.
TEST(RrEstimator, WidePrematureBeatIsAPvcAndItsPauseIsExpected) {
  RrEstimator e;
  for (int i = 0; i < 8; ++i) e.addInterval(1.0, 0.03);
  EXPECT_FALSE(e.addInterval(0.6, 0.07));
  EXPECT_NEAR(e.averageS(), 1.0, 1e-12) << "rejected: the next cycle is not rescaled";
  EXPECT_NEAR(e.predictedS(), 1.4, 1e-12) << "2 sinus cycles less the coupling interval";
  EXPECT_FALSE(e.addInterval(1.4, 0.03)) << "the pause is not a new rate";
  EXPECT_NEAR(e.predictedS(), 1.0, 1e-12);
  EXPECT_TRUE(e.addInterval(1.0, 0.03));
}

TEST(RrEstimator, NarrowRateStepIsExpectedFromItsFirstBeatAndAdoptedAtItsSecond) {
  RrEstimator e;
  for (int i = 0; i < 8; ++i) e.addInterval(1.0, 0.03);
  EXPECT_FALSE(e.addInterval(0.667, 0.03));
  EXPECT_NEAR(e.predictedS(), 0.667, 1e-12) << "the second beat of the new rate is expected";
  EXPECT_TRUE(e.addInterval(0.66, 0.03));
  EXPECT_NEAR(e.predictedS(), (0.667 + 0.66) / 2, 1e-12);
  EXPECT_TRUE(e.addInterval(0.67, 0.03));
  // A step down is followed the same way.
  for (int i = 0; i < 8; ++i) e.addInterval(0.667, 0.03);
  EXPECT_FALSE(e.addInterval(1.0, 0.03));
  EXPECT_NEAR(e.predictedS(), 1.0, 1e-12);
  EXPECT_TRUE(e.addInterval(1.01, 0.03));
}

TEST(RrEstimator, PrematureBeatsOfAnIrregularRhythmExpectTheMean) {
  RrEstimator e;
  for (double rr : {0.6, 0.7, 0.55, 0.68, 0.62, 0.72, 0.58, 0.66}) e.addInterval(rr, 0.03);
  const double average = e.averageS();
  e.addInterval(0.4, 0.03);
  EXPECT_NEAR(e.predictedS(), average, 1e-12);
  e.addInterval(0.4, 0.07);
  EXPECT_NEAR(e.predictedS(), (0.4 + 0.4) / 2, 1e-12) << "two that agree: a new rate";
}

// Respiratory sinus arrhythmia: R-R = 1 s + 40 ms sin(2 pi 0.25 Hz t), sampled at the beats.
TEST(SinusCyclePredictor, FollowsTheRespiratorySwingWhereTheMeanLags) {
  SinusCyclePredictor p;
  EXPECT_THROW(p.predictedS(), std::logic_error);
  double t = 0, meanError = 0, trendError = 0;
  std::vector<double> cycles;
  for (int k = 0; k < 80; ++k) {
    const double rr = 1.0 + 0.04 * std::sin(2 * 3.14159265358979 * 0.25 * t);
    if (k >= 40) {
      double mean = 0;
      for (std::size_t i = cycles.size() - 8; i < cycles.size(); ++i) mean += cycles[i] / 8;
      meanError += std::abs(mean - rr) / 40;
      trendError += std::abs(p.predictedS() - rr) / 40;
      EXPECT_TRUE(p.usingTrend());
    }
    p.add(rr);
    cycles.push_back(rr);
    t += rr;
  }
  EXPECT_GT(meanError, 0.015);
  EXPECT_LT(trendError, 0.1 * meanError);
  p.reset();
  EXPECT_EQ(p.cycles(), 0u);
}

// At 40 bpm the first 16 beats span 24 s: the AR model is fitted from the 10th cycle on and
// in use from the 14th (four predictions scored), so the swing is followed from the start.
TEST(SinusCyclePredictor, FollowsTheSwingFromTheFourteenthCycle) {
  SinusCyclePredictor p;
  double t = 0, meanError = 0, trendError = 0;
  std::vector<double> cycles;
  for (int k = 0; k < 20; ++k) {
    const double rr = 1.5 + 0.06 * std::sin(2 * 3.14159265358979 * 0.1 * t);
    if (k >= 14) {
      EXPECT_TRUE(p.usingTrend()) << "cycle " << k;
      double mean = 0;
      for (std::size_t i = cycles.size() - 8; i < cycles.size(); ++i) mean += cycles[i] / 8;
      meanError += std::abs(mean - rr);
      trendError += std::abs(p.predictedS() - rr);
    }
    p.add(rr);
    cycles.push_back(rr);
    t += rr;
  }
  EXPECT_LT(trendError, 0.5 * meanError);
}

TEST(SinusCyclePredictor, UnpredictableCyclesGiveTheMeanOfTheLastEight) {
  // Independent draws (as in atrial fibrillation): the AR model predicts no better than the
  // mean, and the mean is what is used.
  SinusCyclePredictor p;
  std::uint64_t state = 12345;
  std::vector<double> cycles;
  double usedError = 0, meanError = 0;
  for (int k = 0; k < 200; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double rr = 0.6 + 0.2 * static_cast<double>(state >> 11) * 0x1.0p-53;
    if (k >= 40) {
      double mean = 0;
      for (std::size_t i = cycles.size() - 8; i < cycles.size(); ++i) mean += cycles[i] / 8;
      meanError += std::abs(mean - rr);
      usedError += std::abs(p.predictedS() - rr);
    }
    p.add(rr);
    cycles.push_back(rr);
  }
  EXPECT_LT(usedError, 1.05 * meanError);
}
