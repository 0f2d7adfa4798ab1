// The sampling-step lookup table against a closed-form render time, and the kappa rule and the
// resolution control keeping simulated frames inside their budget.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ecg/RenderTimeModel.h"
#include "ecg/StepController.h"
#include "ecg/StepLookupTable.h"

using namespace cardio;

namespace {

// t = a + b / s: the step that renders in t is b / (t - a).
constexpr double kA = 0.01, kB = 0.01;
double analytic(RenderMode, double step) { return kA + kB / step; }

}  // namespace

TEST(StepLookupTable, CellsSolveTheCalibrationRowsAreTwentyMillisecondsApart) {
  const StepLookupTable table = StepLookupTable::calibrate(analytic, 0.14, 10, 0.01, 4.0);
  ASSERT_EQ(table.rows(), 11u);  // t_0 .. t_10, the budget in the middle
  EXPECT_NEAR(table.budgetS(5), 0.14, 1e-12);
  for (std::size_t i = 0; i < table.rows(); ++i) {
    if (i > 0) {
      EXPECT_NEAR(table.budgetS(i) - table.budgetS(i - 1), 0.02, 1e-12);
    }
    const double t = table.budgetS(i);
    for (const RenderMode m :
         {RenderMode::Mono, RenderMode::Stereo, RenderMode::Multires, RenderMode::StereoMultires})
      EXPECT_NEAR(table.cell(m, i), kB / (t - kA), 1e-6 * kB / (t - kA)) << "row " << i;
  }
  // Between rows: s = s_i + alpha (s_i+1 - s_i).
  const double t = 0.153, alpha = (t - 0.14) / 0.02;
  const double expected =
      table.cell(RenderMode::Mono, 5) +
      alpha * (table.cell(RenderMode::Mono, 6) - table.cell(RenderMode::Mono, 5));
  EXPECT_NEAR(table.step(RenderMode::Mono, t), expected, 1e-12);
  // Outside the rows: the end rows.
  EXPECT_NEAR(table.step(RenderMode::Mono, 1.0), table.cell(RenderMode::Mono, 10), 1e-12);
  EXPECT_NEAR(table.step(RenderMode::Mono, 0.001), table.cell(RenderMode::Mono, 0), 1e-12);
}

TEST(StepLookupTable, ClampsToTheStepRangeAndRefusesBadShapes) {
  // A budget of 0.02 s: the rows would start below 0, so they start at 0.02 s.
  const StepLookupTable small = StepLookupTable::calibrate(analytic, 0.02, 10, 0.5, 4.0);
  EXPECT_NEAR(small.budgetS(0), 0.02, 1e-12) << "rows start at 0.02 s";
  EXPECT_NEAR(small.cell(RenderMode::Mono, 0), 1.0, 1e-6);    // b / (0.02 - a)
  EXPECT_NEAR(small.cell(RenderMode::Mono, 10), 0.5, 1e-12);  // minStep beats 0.22 s
  const StepLookupTable slow = StepLookupTable::calibrate(
      [](RenderMode, double s) { return 1.0 + 1.0 / s; }, 0.1, 10, 0.125, 2.0);
  EXPECT_NEAR(slow.cell(RenderMode::Mono, 5), 2.0, 1e-12) << "unreachable: the largest step";
  EXPECT_THROW(StepLookupTable::calibrate(analytic, 0.1, 9), std::invalid_argument);
  EXPECT_THROW(StepLookupTable::calibrate(analytic, 0.1, 21), std::invalid_argument);
  EXPECT_THROW(StepLookupTable::calibrate(analytic, 0, 10), std::invalid_argument);
  EXPECT_THROW(StepLookupTable::calibrate(analytic, 0.1, 10, 1.0, 0.5), std::invalid_argument);
}

TEST(StepController, KappaRuleBringsAMiscalibratedRendererInsideItsBudget) {
  // Calibrated on the noise-free model, rendered by one 60 % slower with +-5 % noise.
  const RenderTimeModel calibration(0.004, 0.006, 0);
  RenderTimeModel renderer(0.0064, 0.0096, 0.05, 11);
  StepController control(StepLookupTable::calibrate(
                             [&](RenderMode, double s) { return calibration.expectedS(s); }, 0.04),
                         RenderMode::Mono);
  const double budget = 0.04;
  int over = 0;
  double firstStep = 0, lastStep = 0;
  for (int frame = 0; frame < 200; ++frame) {
    const StepSetting s = control.next(budget);
    const double t = renderer.drawS(s.step, s.resolution);
    if (frame == 0) firstStep = s.step;
    lastStep = s.step;
    EXPECT_EQ(s.resolution, 1.0) << "the step alone can meet this budget";
    if (frame >= 5 && t > budget) ++over;
    control.measured(t);
  }
  EXPECT_EQ(over, 0) << "every frame after the first few inside its budget";
  EXPECT_GT(lastStep, 1.4 * firstStep) << "kappa made the step larger for the slower renderer";
}

TEST(StepController, ResolutionTakesOverWhereTheLargestStepIsTooSlowAndComesBack) {
  RenderTimeModel renderer(0.03, 0.05, 0.05, 5);  // the llvmpipe fit: 54 ms even at step 2
  StepController control(
      StepLookupTable::calibrate([&](RenderMode, double s) { return renderer.expectedS(s); }, 0.03),
      RenderMode::Mono);
  int over = 0;
  StepSetting s;
  for (int frame = 0; frame < 100; ++frame) {
    s = control.next(0.03);
    const double t = renderer.drawS(s.step, s.resolution);
    if (frame >= 10 && t > 0.03) ++over;
    control.measured(t);
  }
  EXPECT_EQ(over, 0);
  EXPECT_NEAR(s.step, 2.0, 1e-9);
  EXPECT_LT(s.resolution, 0.8);
  EXPECT_GT(s.resolution, 0.6);                // sqrt(0.88 * 30 / 54.6) = 0.70
  for (int frame = 0; frame < 100; ++frame) {  // a budget it can meet at full resolution
    s = control.next(0.2);
    control.measured(renderer.drawS(s.step, s.resolution));
  }
  EXPECT_EQ(s.resolution, 1.0);
  EXPECT_LT(s.step, 2.0) << "then the step comes down again";
  EXPECT_NEAR(renderer.expectedS(s.step), 0.88 * 0.2, 0.02);
}

TEST(StepController, ABudgetThatFallsFasterThanKappaFollowsGetsTheLargestStepAtOnce) {
  // A short R-R shrinks the budget from one frame to the next. With a table calibrated a little
  // wrong (0.08 s voxel per step where the renderer takes 0.05: a two-point fit on a busy
  // machine), the kappa correction learnt at the old budget under-corrects at the new one: a
  // step the last frame says would eat half the margin goes to the largest (and the resolution
  // scales) before the frame, not after kappa has seen it miss.
  RenderTimeModel renderer(0.03, 0.05, 0.0, 5);
  const RenderTimeModel calibration(0.03, 0.08, 0.0, 5);
  const auto table = [&] {
    return StepLookupTable::calibrate(
        [&](RenderMode, double s) { return calibration.expectedS(s); }, 0.07);
  };
  StepController control(table(), RenderMode::Mono);
  StepSetting s;
  for (int frame = 0; frame < 50; ++frame) {
    s = control.next(0.07);
    control.measured(renderer.drawS(s.step, s.resolution));
  }
  ASSERT_LT(s.step, 1.8) << "settled inside the step range";
  ASSERT_EQ(s.resolution, 1.0);
  ASSERT_NEAR(renderer.expectedS(s.step), 0.88 * 0.07, 1e-3);
  // The table and kappa alone would give step 1.76 here: 58 ms against a 56 ms budget.
  s = control.next(0.056);
  EXPECT_NEAR(s.step, 2.0, 1e-9);
  EXPECT_LT(s.resolution, 1.0);
  // Inside the budget (the target is missed by what the table's miscalibration says about
  // step 2 itself, which the next frame's measurement corrects).
  EXPECT_LT(renderer.expectedS(s.step, s.resolution), 0.056);
  // A small fall that the step can absorb keeps full resolution.
  StepController gentle(table(), RenderMode::Mono);
  for (int frame = 0; frame < 50; ++frame) {
    s = gentle.next(0.07);
    gentle.measured(renderer.drawS(s.step, s.resolution));
  }
  const double settled = s.step;
  s = gentle.next(0.068);
  EXPECT_EQ(s.resolution, 1.0);
  EXPECT_GT(s.step, settled);
  EXPECT_LT(s.step, 2.0);
}
