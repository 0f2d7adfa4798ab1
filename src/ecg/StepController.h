#pragma once
// Keeps each frame inside its time budget (paper sec. 3.7, Adjustment): the step comes from the
// StepLookupTable for the budget, and after each frame the kappa rule corrects it from the
// measured render time t~: kappa = (t~ - t) / t, s~ = s (1 + kappa). The correction is kept
// across budget changes (it is what the table got wrong on this machine). Where the largest
// step still misses the budget (a CPU rasteriser, a 4K window), a second control scales the
// render resolution to (t / t~_full)^1/2, t~_full the last frame's time at full resolution
// (render time goes with the pixel count; for the last frame this is kappa's (1 + kappa)^-1/2),
// at once for a new budget; resolution is given back before the step is made smaller again. A
// step that the last frame says would eat half the margin (the budget fell faster than kappa
// follows) goes to the largest at once. The
// target t is the budget less a margin for the frame-to-frame spread of render times.
#include "ecg/StepLookupTable.h"

namespace cardio {

struct StepSetting {
  double step = 0;        // ray-sampling step, voxels
  double resolution = 1;  // render resolution per axis, (0, 1]; drawn upscaled
  double targetS = 0;     // the render time aimed at
};

class StepController {
 public:
  // Throws std::invalid_argument for a margin outside [0, 0.5) or a minimum resolution
  // outside (0, 1].
  StepController(StepLookupTable table, RenderMode mode, double margin = 0.12,
                 double minResolution = 0.25);

  // The setting for a frame with this per-frame budget (s).
  StepSetting next(double budgetS);
  // The frame just rendered with the last setting took this long (s).
  void measured(double renderS);

 private:
  // The time a frame at this step and full resolution takes, from the last one measured.
  double fullResolutionS(double step) const;

  StepLookupTable table_;
  RenderMode mode_;
  double margin_, minResolution_;
  double correction_ = 1;  // the kappa rule's accumulated factor on the table's step
  double measuredS_ = 0, measuredStep_ = 0, measuredResolution_ = 1;  // the last frame
  StepSetting last_;
};

}  // namespace cardio
