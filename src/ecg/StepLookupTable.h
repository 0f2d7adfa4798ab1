#pragma once
// The paper's sampling-step lookup table (sec. 3.7, Lookup table construction): one column per
// render mode (mono, stereo, multires, stereo + multires), one row per per-phase time budget
// t_0, t_1, ..., t_n in steps of 0.02 s (10 <= n <= 20, the present budget dt the median where
// it can be), each cell the ray-sampling step that renders in that time, found by a short
// calibration; between rows the step is interpolated linearly, s = s_i + alpha (s_i+1 - s_i),
// alpha = (t - t_i) / (t_i+1 - t_i).
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace cardio {

enum class RenderMode { Mono = 0, Stereo = 1, Multires = 2, StereoMultires = 3 };
constexpr std::size_t kRenderModes = 4;
std::string renderModeName(RenderMode mode);

class StepLookupTable {
 public:
  static constexpr double kRowSpacingS = 0.02;
  // Frame time in seconds of `mode` at a step (voxels); must fall as the step grows. A renderer
  // measures it (the modes it does not have yet reuse mono); the simulated clock models it.
  using Calibration = std::function<double(RenderMode mode, double step)>;

  // Rows around `budgetS` (clipped to start at 0.02 s), each cell solved for on
  // [minStep, maxStep] by bisection; a budget that even maxStep misses gets maxStep, one that
  // minStep beats gets minStep. Throws std::invalid_argument for rows outside 10..20, a step
  // range that is empty or not positive, or a budget that is not positive.
  static StepLookupTable calibrate(const Calibration& renderTime, double budgetS,
                                   std::size_t rows = 10, double minStep = 0.125,
                                   double maxStep = 2.0);

  // The interpolated step for a budget (clamped to the first and last rows).
  double step(RenderMode mode, double budgetS) const;
  std::size_t rows() const { return budgets_.size(); }
  double budgetS(std::size_t row) const { return budgets_.at(row); }
  double cell(RenderMode mode, std::size_t row) const;
  // The calibration the table was built from: how the render time changes with the step.
  double calibratedS(RenderMode mode, double step) const { return calibration_(mode, step); }
  double minStep() const { return minStep_; }
  double maxStep() const { return maxStep_; }

 private:
  std::vector<double> budgets_;
  std::array<std::vector<double>, kRenderModes> steps_;
  Calibration calibration_;
  double minStep_ = 0, maxStep_ = 0;
};

}  // namespace cardio
