#pragma once
// `bench --suite interpolation`: what temporal interpolation buys, against the true heart. The
// phantom is generated with N phases (what the scanner gives) and with N x M phases (the truth
// at M - 1 times inside every interval); at each in-between time t HWRC draws what the viewer can
// show (phase k, interpolation off; the phase nearer in time; the blend of k and k + 1) and each
// image and volume is measured against the true heart at t. Smoothness is the change between
// the frames of consecutive times: showing phases changes nothing for M - 1 times and then jumps
// a whole phase, the blend changes a little every time, as the true heart does. Writes the
// comparison picture at the time where showing phase k is worst.
#include <functional>
#include <string>
#include <vector>

#include "render/CameraSetup.h"

namespace cardio {

struct InterpolationSuiteConfig {
  std::string phantom = "size=128,noise=0";  // phantom: options, without phases
  int phases = 10;
  int subdivisions = 4;  // M: the truth has phases x M phases
  std::string preset = "cardiac";
  int width = 300, height = 300;
  double step = 0.5;
  ViewSpec view{30.0, -20.0, 1.4, false};  // closer on the heart
  std::string picture;                     // PNG path, "" for none
};

// One time j / (N M) of the truth (at j = kM every display shows phase k).
struct InterpolationRecord {
  double time = 0;  // fraction of R-R
  int first = 0;    // phase k; the blend weight is w of phase k + 1
  double weight = 0;
  // HU RMSE of the volume against the true heart at `time`.
  double huPhase = 0, huNearer = 0, huBlend = 0;
  // Image RMSE (0..255) of the HWRC frame against the true heart's frame.
  double imagePhase = 0, imageNearer = 0, imageBlend = 0;
  // Image RMSE (0..255) between this time's frame and the previous time's, per display and for
  // the true heart.
  double stepPhase = 0, stepNearer = 0, stepBlend = 0, stepTruth = 0;
};

struct InterpolationSummary {
  // Means over the in-between times (j not a multiple of M).
  double huPhase = 0, huNearer = 0, huBlend = 0;
  double imagePhase = 0, imageNearer = 0, imageBlend = 0;
  // The largest frame-to-frame change over the cycle.
  double maxStepPhase = 0, maxStepNearer = 0, maxStepBlend = 0, maxStepTruth = 0;
  double pictureTime = -1;  // time of the picture, -1 when none
};

// Throws std::invalid_argument for bad counts or sizes, and what the phantom and renderers throw.
std::vector<InterpolationRecord> runInterpolationSuite(
    const InterpolationSuiteConfig& config,
    const std::function<void(const InterpolationRecord&)>& onRecord,
    const std::function<void(const std::string&)>& progress, InterpolationSummary& summary);

}  // namespace cardio
