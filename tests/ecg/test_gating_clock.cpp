// The gating clock's decisions on hand-placed beats, where the cardiac time to show is known.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ecg/GatingClock.h"

using namespace cardio;

namespace {

GatingClock clockWith(GatingMode mode, bool interpolation, const std::vector<double>& rTimes) {
  GatingClock clock({mode, 10, interpolation});
  for (double r : rTimes) clock.onBeat({r, r + 0.05});
  return clock;
}

// R-Rs alternating 0.98 / 1.02 s (13 of them, before the AR model may be used): predicted 1.0 s,
// the last 8 misses 0.02 s but for 0.024 and 0.0229 (the mean over 5 and 7 cycles), median 0.02.
// Detected 10 ms after each R.
GatingClock jitteredPredictive(double& lastR) {
  GatingClock clock({GatingMode::Predictive, 10, true});
  lastR = 0;
  clock.onBeat({0.0, 0.01});
  for (int i = 0; i < 13; ++i) {
    lastR += i % 2 ? 1.02 : 0.98;
    clock.onBeat({lastR, lastR + 0.01});
  }
  return clock;
}

}  // namespace

TEST(GatingClock, DelayedReplaysTheMeasuredCycleOnePhasePerDt) {
  GatingClock clock = clockWith(GatingMode::Delayed, false, {0.0, 0.8, 1.8});
  ASSERT_TRUE(clock.gated());
  EXPECT_NEAR(clock.intervalS(), 1.0, 1e-12) << "the cycle just measured";
  EXPECT_NEAR(clock.phaseBudgetS(), 0.1, 1e-12);
  for (int j = 0; j < 10; ++j) {
    const double instant = clock.nextPhaseInstant(1.8 + 0.1 * j - 0.01);
    EXPECT_NEAR(instant, 1.8 + 0.1 * j, 1e-9);
    const GatedFrame f = clock.present(instant);
    EXPECT_EQ(f.phase, static_cast<std::size_t>(j));
    EXPECT_EQ(f.weight, 0);
  }
}

TEST(GatingClock, DelayedBlendsAndFollowsThePredictedCyclePastTheReplay) {
  GatingClock clock = clockWith(GatingMode::Delayed, true, {0.0, 1.0, 2.0, 3.0, 3.8});
  // 0.8 s replayed from 3.8 s; at 3.8 + 0.12 s: 15 % of it, between phases 1 and 2.
  const GatedFrame f = clock.present(3.92);
  EXPECT_EQ(f.phase, 1u);
  EXPECT_EQ(f.nextPhase, 2u);
  EXPECT_NEAR(f.weight, 0.5, 1e-9);
  // Past the 0.8 s replay with no new R: the present cycle at its predicted length, the
  // compensatory pause after the premature 0.8 s in a regular 1.0 s rhythm: 1.2 s.
  const GatedFrame after = clock.present(3.8 + 0.8 + 0.25);
  EXPECT_NEAR(after.fraction, 0.25 / 1.2, 1e-9);
}

TEST(GatingClock, PredictiveShowsTheCardiacTimeAtThePresentInstant) {
  GatingClock clock = clockWith(GatingMode::Predictive, true, {0.0, 1.0, 2.0});
  EXPECT_NEAR(clock.intervalS(), 1.0, 1e-12);
  EXPECT_NEAR(clock.present(2.37).fraction, 0.37, 1e-9);
  // Past the predicted end: the next cycle is assumed to have begun.
  EXPECT_NEAR(clock.present(3.04).fraction, 0.04, 1e-9);
  // Without interpolation: the nearest whole phase.
  GatingClock whole = clockWith(GatingMode::Predictive, false, {0.0, 1.0, 2.0});
  EXPECT_EQ(whole.present(2.34).phase, 3u);
  EXPECT_EQ(whole.present(2.36).phase, 4u);
}

TEST(GatingClock, PredictiveRestartsOnAnEarlyRAndNeverRunsBackMoreThanOnePhase) {
  GatingClock early = clockWith(GatingMode::Predictive, true, {0.0, 1.0, 2.0, 3.0});
  EXPECT_NEAR(early.present(3.55).fraction, 0.55, 1e-9);
  early.onBeat({3.6, 3.65});  // early R: restart at it
  EXPECT_NEAR(early.present(3.7).fraction, 0.1 / 1.4, 1e-9)
      << "a premature beat in a regular rhythm: the compensatory pause is expected";

  GatingClock late = clockWith(GatingMode::Predictive, true, {0.0, 1.0, 2.0});
  const GatedFrame before = late.present(3.35);  // 0.35 into the assumed next cycle
  EXPECT_NEAR(before.fraction, 0.35, 1e-9);
  late.onBeat({3.3, 3.36});  // the R was late by 0.3 s: true cycle time is 0.05 now
  const GatedFrame held = late.present(3.37);
  EXPECT_NEAR(held.position, before.position - 0.1, 1e-9) << "one phase back, no further";
  EXPECT_NEAR(late.present(3.40).position, held.position, 1e-9) << "held until the ECG catches up";
  EXPECT_GT(late.present(3.6).position, held.position);
  EXPECT_NEAR(late.present(3.6).fraction, 0.3 / late.intervalS(), 1e-9);
}

TEST(GatingClock, PredictiveStretchesTheTailOfACycleWhoseRIsLate) {
  double r = 0;
  GatingClock clock = jitteredPredictive(r);
  ASSERT_NEAR(clock.predictedIntervalS(), 1.0, 1e-12);
  // Mid-cycle nothing is known yet: the predicted length.
  EXPECT_NEAR(clock.present(r + 0.5, r + 0.5).fraction, 0.5, 1e-9);
  // 40 ms past the predicted end and no R detected up to 10 ms before: the cycle is longer
  // (median 1.042 s given that, sigma 1.4826 * 20 ms): the end of diastole, not a new cycle.
  const GatedFrame late = clock.present(r + 1.04, r + 1.04);
  EXPECT_GT(late.fraction, 0.95);
  EXPECT_LT(late.position, 14.0);
  // Far in the tail the median excess is sigma ln 2 / z: at 1.3 s, no R until 1.3 - 0.01 s.
  const double sigma = 1.4826 * 0.02, known = 1.29, z = (known - 1.0) / sigma;
  const double median = known + sigma * std::log(2.0) / z;
  EXPECT_NEAR(clock.present(r + 1.3, r + 1.3).fraction, 1.3 - median, 1e-9)
      << "past that median the next cycle is taken to have begun, at the predicted length";
}

TEST(GatingClock, PredictiveStretchesOnlyByWhatWasKnownWhenTheFrameStarted) {
  double r = 0;
  GatingClock clock = jitteredPredictive(r);
  // A frame started mid-cycle (no news of a late R then) and on screen 0.54 s later: the
  // predicted length, the next cycle 0.04 s in.
  EXPECT_NEAR(clock.present(r + 1.04, r + 0.5).fraction, 0.04, 1e-9);
  // The same instant, with no R detected until it: still the previous cycle's tail.
  GatingClock stretched = jitteredPredictive(r);
  const GatedFrame tail = stretched.present(r + 1.04, r + 1.04);
  EXPECT_GT(tail.position, 13.95);
  EXPECT_LT(tail.position, 14.0);
}

TEST(GatingClock, PredictiveStretchRunsForwardSmoothly) {
  double r = 0;
  GatingClock clock = jitteredPredictive(r);
  double previous = clock.present(r + 0.9, r + 0.9).position;
  for (double t = 0.905; t < 1.3; t += 0.005) {
    const double position = clock.present(r + t, r + t).position;
    EXPECT_GE(position, previous) << t;
    EXPECT_LT(position - previous, 0.02) << "no jump at " << t;
    previous = position;
  }
}

TEST(GatingClock, NeedsTwoBeatsAndTwoPhases) {
  GatingClock clock({GatingMode::Predictive, 10, true});
  clock.onBeat({1.0, 1.05});
  EXPECT_FALSE(clock.gated());
  EXPECT_THROW(clock.intervalS(), std::logic_error);
  EXPECT_THROW(GatingClock({GatingMode::Delayed, 1, true}), std::invalid_argument);
}
