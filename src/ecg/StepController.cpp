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

double StepController::fullResolutionS(double step) const {
  // The last frame measured, scaled to this step as the table's calibration says, and to full
  // resolution.
  const double stepRatio =
      table_.calibratedS(mode_, step) / table_.calibratedS(mode_, measuredStep_);
  return measuredS_ / (measuredResolution_ * measuredResolution_) * stepRatio;
}

StepSetting StepController::next(double budgetS) {
  const double tableStep = table_.step(mode_, budgetS);
  // While the resolution is scaled the step stays at the largest: full resolution first.
  if (measuredResolution_ < 1) correction_ = table_.maxStep() / tableStep;
  last_.step = std::clamp(tableStep * correction_, table_.minStep(), table_.maxStep());
  // Keep the correction where the step can follow it, so that it does not wind up.
  correction_ = last_.step / tableStep;
  last_.targetS = (1 - margin_) * budgetS;
  last_.resolution = 1;
  if (measuredS_ <= 0) return last_;
  // Where the budget fell faster than the kappa rule follows (a short R-R), a step that the last
  // frame says would spend more than half the margin (more than the frame-to-frame spread at
  // the target) goes to the largest at once.
  if (fullResolutionS(last_.step) > (1 - margin_ / 2) * budgetS) {
    last_.step = table_.maxStep();
    correction_ = last_.step / tableStep;
  }
  // Resolution, where the step cannot do it alone: the resolution that meets this target at
  // full resolution's time (time goes with the pixel count). Asking again gives the same answer.
  if (last_.step >= table_.maxStep() * (1 - 1e-9))
    last_.resolution =
        std::clamp(std::sqrt(last_.targetS / fullResolutionS(last_.step)), minResolution_, 1.0);
  return last_;
}

void StepController::measured(double renderS) {
  if (!(renderS > 0) || last_.targetS <= 0) return;
  measuredS_ = renderS;
  measuredStep_ = last_.step;
  measuredResolution_ = last_.resolution;
  // While the resolution is scaled, next() sets it; the step waits at the largest step until
  // full resolution is back.
  if (last_.resolution < 1) return;
  const double kappa = (renderS - last_.targetS) / last_.targetS;
  correction_ *= 1 + kappa;  // s~ = s (1 + kappa)
}

}  // namespace cardio
