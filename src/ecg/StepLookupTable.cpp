#include "ecg/StepLookupTable.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {
namespace {

constexpr int kBisections = 40;

double solveStep(const StepLookupTable::Calibration& renderTime, RenderMode mode, double budgetS,
                 double minStep, double maxStep) {
  if (renderTime(mode, maxStep) >= budgetS) return maxStep;
  if (renderTime(mode, minStep) <= budgetS) return minStep;
  double lo = minStep, hi = maxStep;  // renderTime(lo) > budget >= renderTime(hi)
  for (int i = 0; i < kBisections; ++i) {
    const double mid = std::sqrt(lo * hi);  // steps span decades: bisect in log
    (renderTime(mode, mid) > budgetS ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

std::string renderModeName(RenderMode mode) {
  switch (mode) {
    case RenderMode::Mono:
      return "mono";
    case RenderMode::Stereo:
      return "stereo";
    case RenderMode::Multires:
      return "multires";
    case RenderMode::StereoMultires:
      return "stereo+multires";
  }
  return "unknown";
}

StepLookupTable StepLookupTable::calibrate(const Calibration& renderTime, double budgetS,
                                           std::size_t rows, double minStep, double maxStep) {
  if (rows < 10 || rows > 20)
    throw std::invalid_argument("step lookup table: rows must be 10..20, got " +
                                std::to_string(rows));
  if (!(minStep > 0) || !(maxStep > minStep))
    throw std::invalid_argument("step lookup table: step range must be positive and not empty");
  if (!(budgetS > 0)) throw std::invalid_argument("step lookup table: budget must be positive");
  StepLookupTable table;
  table.calibration_ = renderTime;
  table.minStep_ = minStep;
  table.maxStep_ = maxStep;
  const double first = std::max(kRowSpacingS, budgetS - kRowSpacingS * (rows / 2));
  const double start = kRowSpacingS * std::round(first / kRowSpacingS);
  for (std::size_t i = 0; i <= rows; ++i) table.budgets_.push_back(start + kRowSpacingS * i);
  for (std::size_t m = 0; m < kRenderModes; ++m)
    for (const double t : table.budgets_)
      table.steps_[m].push_back(
          solveStep(renderTime, static_cast<RenderMode>(m), t, minStep, maxStep));
  return table;
}

double StepLookupTable::cell(RenderMode mode, std::size_t row) const {
  return steps_.at(static_cast<std::size_t>(mode)).at(row);
}

double StepLookupTable::step(RenderMode mode, double budgetS) const {
  const std::vector<double>& s = steps_.at(static_cast<std::size_t>(mode));
  if (budgetS <= budgets_.front()) return s.front();
  if (budgetS >= budgets_.back()) return s.back();
  const auto upper = std::upper_bound(budgets_.begin(), budgets_.end(), budgetS);
  const std::size_t i = static_cast<std::size_t>(upper - budgets_.begin()) - 1;
  const double alpha = (budgetS - budgets_[i]) / (budgets_[i + 1] - budgets_[i]);
  return s[i] + alpha * (s[i + 1] - s[i]);
}

}  // namespace cardio
