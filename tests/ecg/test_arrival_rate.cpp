// The arrival-rate estimate of a source without time stamps, against known arrival schedules.
#include <gtest/gtest.h>

#include <cmath>

#include "ecg/ArrivalRateEstimator.h"

namespace cardio {
namespace {

TEST(ArrivalRateEstimator, EvenArrivalsGiveTheirRate) {
  ArrivalRateEstimator rate;
  for (int k = 0; k < 250; ++k) rate.add(100.0 + k / 250.0);
  EXPECT_EQ(rate.rateHz(), 0.0);  // 0.996 s: not yet
  for (int k = 250; k < 500; ++k) rate.add(100.0 + k / 250.0);
  EXPECT_NEAR(rate.rateHz(), 250.0, 1e-6);
}

TEST(ArrivalRateEstimator, BurstsAndALateStartCostLittle) {
  // 16 ms adapter bursts, and the first 25 samples held 100 ms by a busy reader then caught up:
  // the endpoints alone would read 270 Hz over 1.3 s.
  ArrivalRateEstimator rate;
  for (int k = 0; k < 325; ++k) {
    const double sent = k / 250.0;
    const double burst = 0.016 * std::ceil(sent / 0.016);
    rate.add(k < 25 ? 0.1 : burst);
  }
  EXPECT_NEAR(rate.rateHz(), 250.0, 250 * 0.03);
}

TEST(ArrivalRateEstimator, ResetStartsAgain) {
  ArrivalRateEstimator rate;
  for (int k = 0; k < 400; ++k) rate.add(k / 100.0);
  EXPECT_NEAR(rate.rateHz(), 100.0, 1e-6);
  rate.reset();
  EXPECT_EQ(rate.rateHz(), 0.0);
  for (int k = 0; k < 600; ++k) rate.add(50.0 + k / 500.0);
  EXPECT_NEAR(rate.rateHz(), 500.0, 1e-6);
}

}  // namespace
}  // namespace cardio
