// The free-running cine's render-scale control against a plant with the model's own form,
// t(s) = other + c s^2, whose fixed point is known in closed form: s* = sqrt((budget - other) / c).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/raycast/RenderScaleControl.h"

using namespace cardio;

namespace {

// Runs `frames` frames of the plant (3D render c s^2 times `noise`) through the control.
double run(RenderScaleControl& control, double c, double other, double budget, int frames,
           double noise = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(1 - noise, 1 + noise);
  for (int i = 0; i < frames; ++i) {
    const double s = control.scale();
    control.update(c * s * s * jitter(rng), other, budget);
  }
  return control.scale();
}

}  // namespace

TEST(RenderScaleControl, ConvergesToTheScaleThatHoldsTheBudget) {
  // 200 ms at full resolution, 10 ms for the rest, a 40 ms phase interval (20 phases, 75 bpm).
  RenderScaleControl control;
  const double s = run(control, 0.200, 0.010, 0.040, 12);
  const double expected = std::sqrt(0.030 / 0.200);
  EXPECT_NEAR(s, expected, RenderScaleControl::kDeadBand * expected);
  EXPECT_NEAR(0.010 + 0.200 * s * s, 0.040, 0.040 * 0.11);  // the frame holds the budget
  EXPECT_NEAR(control.fullResolutionS(), 0.200, 1e-12);
}

TEST(RenderScaleControl, HoldsTheBudgetUnderFrameTimeNoise) {
  RenderScaleControl control;
  const double s = run(control, 0.120, 0.008, 0.040, 60, 0.10, 7);
  const double expected = std::sqrt(0.032 / 0.120);
  EXPECT_NEAR(s, expected, 0.15 * expected);
}

TEST(RenderScaleControl, FullResolutionWhenTheBudgetAllowsIt) {
  RenderScaleControl control(0.25);
  control.update(0.040, 0.010, 0.040);  // too slow: scale drops
  ASSERT_LT(control.scale(), 1.0);
  EXPECT_EQ(run(control, 0.005, 0.010, 0.040, 5), 1.0);  // a cheap view: back to 1
}

TEST(RenderScaleControl, FloorsAtTheMinimumWhenTheBudgetCannotBeHeld) {
  RenderScaleControl control(0.25);
  EXPECT_EQ(run(control, 5.0, 0.010, 0.040, 5), 0.25);  // llvmpipe at 1200 x 900
  RenderScaleControl overBudget(0.3);
  EXPECT_EQ(overBudget.update(0.01, 0.050, 0.040), 0.3);  // the rest alone exceeds the budget
}

TEST(RenderScaleControl, IdleGivesFullResolutionAndKeepsTheEstimate) {
  RenderScaleControl control;
  run(control, 0.200, 0.010, 0.040, 10);
  ASSERT_LT(control.scale(), 0.5);
  control.idle();
  EXPECT_EQ(control.scale(), 1.0);
  EXPECT_NEAR(control.fullResolutionS(), 0.200, 1e-12);
  // The first playing frame after the pause lands on the fixed point at once.
  control.update(0.200, 0.010, 0.040);
  EXPECT_NEAR(control.scale(), std::sqrt(0.030 / 0.200), 1e-12);
}

TEST(RenderScaleControl, RejectsBadInput) {
  EXPECT_THROW(RenderScaleControl(0.0), std::invalid_argument);
  EXPECT_THROW(RenderScaleControl(1.5), std::invalid_argument);
  RenderScaleControl control;
  EXPECT_THROW(control.update(-1, 0, 0.04), std::invalid_argument);
  EXPECT_THROW(control.update(0.01, NAN, 0.04), std::invalid_argument);
  EXPECT_THROW(control.update(0.01, 0, 0), std::invalid_argument);
  EXPECT_EQ(control.scale(), 1.0);  // unchanged by the rejected frames
}
