#pragma once
// The sync-error scenarios of `cardio4d gate` (issue 9): sinus rhythm at 40-180 bpm with the
// generator's default heart-rate variability (1 bpm standard deviation), a sustained step from
// 60 to 90 bpm, PVCs on a tenth of the beats, atrial fibrillation, and a noisy, wandering
// sinus 72. Two minutes each at 360 Hz (MIT-BIH's rate), seeded.
#include <string>
#include <vector>

namespace cardio {

struct GateScenario {
  std::string name;
  std::string source;   // a synthetic: spec
  double stepAtS = -1;  // the rate step's time, -1 without one
};

const std::vector<GateScenario>& gateScenarios();

}  // namespace cardio
