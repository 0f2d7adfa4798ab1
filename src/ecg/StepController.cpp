#include "ecg/StepController.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {

StepController::StepController(StepLookupTable table, RenderMode mode, double margin,
                               double minResolution)
    : table_(std::move(table)), mode_(mode), margin_(margin), minResolution_(minResolution) {
  if (!(margin >= 0 && margin < 0.5))
    throw std::invalid_argument("step controller: margin must be in [0, 0.5)");
  if (!(minResolution > 0 && minResolution <= 1))
    throw std::invalid_argument("step controller: minimum resolution must be in (0, 1]");
}

StepSetting StepController::next(double budgetS) {
  const double s = table_.step(mode_, budgetS) * correction_;
  last_.step = std::clamp(s, table_.minStep(), table_.maxStep());
  // Keep the correction where the step can follow it, so that it does not wind up.
  correction_ = last_.step / table_.step(mode_, budgetS);
  const double target = (1 - margin_) * budgetS;
  // A shorter budget while the resolution is scaled: scale it with the budget at once (render
  // time goes with the pixel count), before kappa sees the frame.
  if (last_.resolution < 1 && last_.targetS > 0 && target < last_.targetS)
    last_.resolution =
        std::clamp(last_.resolution * std::sqrt(target / last_.targetS), minResolution_, 1.0);
  last_.targetS = target;
  return last_;
}

void StepController::measured(double renderS) {
  if (!(renderS > 0) || last_.targetS <= 0) return;
  const double kappa = (renderS - last_.targetS) / last_.targetS;
  const bool tooSlow = kappa > 0;
  const bool atLargestStep = last_.step >= table_.maxStep() * (1 - 1e-9);
  // Resolution first goes back up to full, then the step comes down; down it goes only
  // when the largest step is already too slow.
  if ((tooSlow && atLargestStep) || (!tooSlow && last_.resolution < 1)) {
    last_.resolution = std::clamp(last_.resolution / std::sqrt(1 + kappa), minResolution_, 1.0);
    return;
  }
  correction_ *= 1 + kappa;  // s~ = s (1 + kappa)
}

}  // namespace cardio
