#include <gtest/gtest.h>

#include <stdexcept>

#include "core/CineClock.h"

namespace cardio {
namespace {

using Clock = CineClock::Clock;
using std::chrono::milliseconds;

std::vector<double> tenPhases() { return {0, 10, 20, 30, 40, 50, 60, 70, 80, 90}; }

TEST(CineClock, SixtyBpmPlaysOnePhasePerHundredMs) {
  const Clock::time_point t0{};
  CineClock clock(tenPhases(), 60.0, t0);
  EXPECT_DOUBLE_EQ(clock.rrIntervalMs(), 1000.0);
  EXPECT_EQ(clock.phaseIndex(t0), 0u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(99)), 0u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(100)), 1u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(450)), 4u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(999)), 9u);
  EXPECT_NEAR(clock.cardiacFraction(t0 + milliseconds(250)), 0.25, 1e-12);
  EXPECT_NEAR(clock.cardiacTimeMs(t0 + milliseconds(250)), 250.0, 1e-9);
}

TEST(CineClock, HundredTwentyBpmPlaysTwiceAsFast) {
  const Clock::time_point t0{};
  CineClock clock(tenPhases(), 120.0, t0);
  EXPECT_DOUBLE_EQ(clock.rrIntervalMs(), 500.0);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(49)), 0u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(50)), 1u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(250)), 5u);
  EXPECT_NEAR(clock.cardiacFraction(t0 + milliseconds(125)), 0.25, 1e-12);
}

TEST(CineClock, WrapsAroundAfterEachBeat) {
  const Clock::time_point t0{};
  CineClock clock(tenPhases(), 60.0, t0);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(1000)), 0u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(1350)), 3u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(7990)), 9u);
  EXPECT_NEAR(clock.cardiacFraction(t0 + milliseconds(7250)), 0.25, 1e-9);
  EXPECT_LT(clock.cardiacFraction(t0 + milliseconds(2000)), 1e-9);
}

TEST(CineClock, UnevenPhasesShowTheLastPhaseStarted) {
  const Clock::time_point t0{};
  // Phases at 5 %, 40 %, 75 %: before 5 % the previous beat's last phase is still shown.
  CineClock clock({5, 40, 75}, 60.0, t0);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(10)), 2u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(60)), 0u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(399)), 0u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(400)), 1u);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(800)), 2u);
}

TEST(CineClock, PauseFreezesAndResumeContinuesWithoutAJump) {
  const Clock::time_point t0{};
  CineClock clock(tenPhases(), 60.0, t0);
  clock.pause(t0 + milliseconds(330));
  EXPECT_TRUE(clock.paused());
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(5000)), 3u);
  EXPECT_NEAR(clock.cardiacFraction(t0 + milliseconds(9000)), 0.33, 1e-12);
  clock.resume(t0 + milliseconds(10000));
  EXPECT_FALSE(clock.paused());
  EXPECT_NEAR(clock.cardiacFraction(t0 + milliseconds(10000)), 0.33, 1e-12);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(10070)), 4u);
}

TEST(CineClock, StepsPhasesOnlyWhilePausedAndWraps) {
  const Clock::time_point t0{};
  CineClock clock(tenPhases(), 60.0, t0);
  clock.stepPhase(1);  // running: ignored
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(10)), 0u);
  clock.pause(t0 + milliseconds(950));
  clock.stepPhase(1);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(2000)), 0u);
  clock.stepPhase(-1);
  clock.stepPhase(-1);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(2000)), 8u);
  clock.stepPhase(23);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(2000)), 1u);
}

TEST(CineClock, HeartRateChangeKeepsTheCardiacTime) {
  const Clock::time_point t0{};
  CineClock clock(tenPhases(), 60.0, t0);
  clock.setHeartRate(120.0, t0 + milliseconds(200));
  EXPECT_NEAR(clock.cardiacFraction(t0 + milliseconds(200)), 0.2, 1e-12);
  // From then on 500 ms per beat: 100 ms more is another 20 % of R-R.
  EXPECT_NEAR(clock.cardiacFraction(t0 + milliseconds(300)), 0.4, 1e-12);
  EXPECT_EQ(clock.phaseIndex(t0 + milliseconds(300)), 4u);
}

TEST(CineClock, RejectsBadSetUp) {
  const Clock::time_point t0{};
  EXPECT_THROW(CineClock({}, 60.0, t0), std::invalid_argument);
  EXPECT_THROW(CineClock({0, 50, 40}, 60.0, t0), std::invalid_argument);
  EXPECT_THROW(CineClock({0, 100}, 60.0, t0), std::invalid_argument);
  EXPECT_THROW(CineClock({0, 50}, 0.0, t0), std::invalid_argument);
  CineClock clock({0, 50}, 60.0, t0);
  EXPECT_THROW(clock.setHeartRate(-5.0, t0), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
