#pragma once
// `cardio4d gate --clock real`: the sync error with the real renderer in the loop. HWRC draws a
// phantom offscreen (a small window; under Xvfb) for N seconds, gated by a live ECG source
// playing in real time; for every frame presented while gated, the cardiac time it showed
// against the source's true cardiac time at its present instant (the frame's glFinish).
#include <nlohmann/json.hpp>
#include <string>

#include "SizeOption.h"
#include "ecg/GatingClock.h"

namespace cardio {

struct RealClockRun {
  std::string scenario, source;  // a source with true R peaks (synthetic:, played at speed 1)
  double stepAtS = -1;           // the source's rate step, signal time; -1 without one
  GatingClockOptions clock;
  std::string detector = "paper";
  double seconds = 10;
  Size size{256, 256};
};

// The scoring starts this long after the display first gated (3 s under the simulated clock,
// whose runs last minutes).
constexpr double kRealClockSettleS = 1.0;

// One JSON object with the simulated clock's keys ("clock": "real") plus the measured latency,
// render time and step calibration. Throws std::invalid_argument for a source without true R
// peaks, std::runtime_error when HWRC cannot run here.
nlohmann::json runRealClock(const RealClockRun& run);

}  // namespace cardio
