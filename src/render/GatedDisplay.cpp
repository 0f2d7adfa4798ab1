#include "render/GatedDisplay.h"

#include <vtkRenderWindow.h>

#include <stdexcept>

#include "ecg/RenderTimeModel.h"
#include "render/CardiacScene.h"

namespace cardio {
namespace {

constexpr double kSmoothing = 0.3;  // weight of the newest frame in the latency estimate
// Coarse to fine; a step whose frames take longer than the ceiling ends the calibration (the
// finer ones are slower still, and the table would not pick them), after at least two steps.
constexpr double kCalibrationSteps[] = {2.0, 1.0, 0.5, 0.25};
constexpr int kCalibrationRepeats = 2;  // per step, after the warm-up frame
constexpr double kCalibrationCeilingS = 0.5;
constexpr double kMinResolution = 0.25;  // per axis: a sixteenth of the pixels

double renderTimed(vtkRenderWindow* window) {
  const double start = EcgSource::nowS();
  window->Render();
  window->WaitForCompletion();  // glFinish: the frame is drawn, not merely queued
  return EcgSource::nowS() - start;
}

}  // namespace

GatedDisplay::GatedDisplay(CardiacScene& scene, LiveGating& gating)
    : scene_(scene), gating_(gating) {}

double GatedDisplay::budgetS() const { return gating_.phaseBudgetS() / kFramesPerPhase; }

void GatedDisplay::calibrate(vtkRenderWindow* window) {
  scene_.setRenderScale(1.0);
  // Least squares of t against x = 1 / step.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  int steps = 0;
  double lastS = 0;  // the mean frame time at the last step
  for (const double step : kCalibrationSteps) {
    if (steps >= 2 && lastS > kCalibrationCeilingS) break;
    scene_.setSampleStep(step);
    renderTimed(window);
    lastS = 0;
    for (int r = 0; r < kCalibrationRepeats; ++r) {
      const double t = renderTimed(window), x = 1 / step;
      n += 1, sx += x, sy += t, sxx += x * x, sxy += x * t;
      lastS += t / kCalibrationRepeats;
    }
    ++steps;
  }
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  // The table needs a time that falls as the step grows: a GL whose frame time does not depend
  // on the step (all overhead) gets a token slope.
  calibration_.perStepS = std::max(b, 1e-6);
  calibration_.perFrameS = std::max(0.0, (sy - calibration_.perStepS * sx) / n);
  calibration_.frames = static_cast<int>(n) + steps;
  const RenderTimeModel model(calibration_.perFrameS, calibration_.perStepS, 0);
  const auto renderTime = [model](RenderMode, double step) { return model.expectedS(step); };
  control_.emplace(StepLookupTable::calibrate(renderTime, budgetS(), 20), RenderMode::Mono, 0.12,
                   kMinResolution);
  latencyS_ = model.expectedS(scene_.sampleStep());
}

GateFrame GatedDisplay::begin(double nowS) {
  if (!control_) throw std::logic_error("gated display: calibrate() before the first frame");
  gating_.poll(nowS);
  GateFrame frame;
  frame.startS = nowS;
  frame.budgetS = budgetS();
  setting_ = control_->next(frame.budgetS);
  frame.step = setting_.step;
  frame.resolution = setting_.resolution;
  scene_.setSampleStep(setting_.step);
  scene_.setRenderScale(setting_.resolution);
  frame.shown = gating_.present(nowS + latencyS_, nowS);
  scene_.showCardiacTime(frame.shown.fraction);
  return frame;
}

void GatedDisplay::paused() { scene_.setRenderScale(1.0); }

void GatedDisplay::end(GateFrame& frame, double renderedS, double presentedS) {
  frame.presentS = presentedS;
  frame.renderS = presentedS - frame.startS;
  control_->measured(frame.renderS);
  latencyS_ += kSmoothing * (frame.renderS - latencyS_);
  renderS_ = renderS_ > 0 ? renderS_ + kSmoothing * (renderedS - frame.startS - renderS_)
                          : renderedS - frame.startS;
}

}  // namespace cardio
