// The gating clock's decisions on hand-placed beats, where the cardiac time to show is known.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ecg/GatingClock.h"

using namespace cardio;

namespace {

GatingClock clockWith(GatingMode mode, bool interpolation, const std::vector<double>& rTimes) {
  GatingClock clock({mode, 10, interpolation});
  for (double r : rTimes) clock.onBeat({r, r + 0.05});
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

TEST(GatingClock, NeedsTwoBeatsAndTwoPhases) {
  GatingClock clock({GatingMode::Predictive, 10, true});
  clock.onBeat({1.0, 1.05});
  EXPECT_FALSE(clock.gated());
  EXPECT_THROW(clock.intervalS(), std::logic_error);
  EXPECT_THROW(GatingClock({GatingMode::Delayed, 1, true}), std::invalid_argument);
}
