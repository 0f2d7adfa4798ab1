#pragma once
// The ECG-gated display (paper sec. 3.7) on the real renderer: each frame polls the LiveGating,
// takes the step the StepController picks for the frame's budget from a StepLookupTable
// calibrated by a short render calibration, and shows the cardiac time at the instant the frame
// will be on screen (its start plus the measured frame latency: render and swap, each bounded
// by glFinish). The caller renders and presents between begin() and end(). Where the largest
// step still misses the budget, StepController's resolution control takes over: HWRC casts its
// rays at that resolution (down to a quarter per axis) and draws them upscaled
// (render/UpscaledTarget); paused() gives full resolution back.
#include <optional>

#include "ecg/GateSimulation.h"
#include "ecg/LiveGating.h"
#include "ecg/StepController.h"

class vtkRenderWindow;

namespace cardio {

class CardiacScene;

// The calibration's fit of the frame time: t = a + b / step.
struct StepCalibration {
  double perFrameS = 0, perStepS = 0;  // a, b
  int frames = 0;                      // rendered for it
};

class GatedDisplay {
 public:
  // Frames per phase: the budget is dt / framesPerPhase (issue 9: refresh at least every dt / 2).
  static constexpr int kFramesPerPhase = 3;

  GatedDisplay(CardiacScene& scene, LiveGating& gating);

  // The short render calibration: frames at steps 2, 1, 0.5 and 0.25 voxels (the first at each
  // discarded as a warm-up; the finer steps left out once frames take over 0.5 s),
  // glFinish-bounded, fitted to t = a + b / step; builds the table and the controller around
  // the present budget. `window` shows the scene.
  void calibrate(vtkRenderWindow* window);
  const StepCalibration& calibration() const { return calibration_; }

  // A frame starts at `nowS` (EcgSource::nowS()): polls the gating, sets the scene's step and
  // the cardiac time shown at nowS + latency. Call calibrate() first.
  GateFrame begin(double nowS);
  // The frame's scene was drawn (glFinish) at `renderedS` and it was on screen (swap, glFinish)
  // at `presentedS`; completes `frame` and feeds the kappa rule and the latency estimate.
  void end(GateFrame& frame, double renderedS, double presentedS);
  // The heart is paused (no frame budget): full resolution until the next begin().
  void paused();

  // Smoothed start-to-screen latency and render time of the recent frames, s.
  double latencyS() const { return latencyS_; }
  double renderS() const { return renderS_; }
  const StepSetting& setting() const { return setting_; }

 private:
  double budgetS() const;

  CardiacScene& scene_;
  LiveGating& gating_;
  StepCalibration calibration_;
  std::optional<StepController> control_;
  StepSetting setting_;
  double latencyS_ = 0, renderS_ = 0;
};

}  // namespace cardio
