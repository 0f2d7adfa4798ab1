#pragma once
// The gating loop under a simulated clock: the ECG's samples reach the detector at their own
// times, detected beats reach the GatingClock at their detection times, and a renderer whose
// frame times come from a RenderTimeModel presents frames whose step and resolution the
// StepController picks from a StepLookupTable calibrated on that model. Deterministic for a
// seed. delayed: frames scheduled to be on screen at the phase instants R + j dt / f (started
// the measured latency before them), budget dt / f, with f = 1 frame per phase for whole
// phases (the paper) and f = framesPerPhase when blending. predictive: frames back to back,
// budget dt / framesPerPhase, each showing the cardiac time at its predicted present instant
// (start + measured latency).
#include <cstdint>
#include <string>
#include <vector>

#include "ecg/EcgSignal.h"
#include "ecg/GatingClock.h"
#include "ecg/StepLookupTable.h"

namespace cardio {

struct GateSimulationOptions {
  GatingClockOptions clock;
  std::string detector = "paper";  // makeBeatDetector's names
  RenderMode renderMode = RenderMode::Mono;
  double renderNoise = 0.05;  // RenderTimeModel's frame-to-frame spread
  double sourceLatencyS = 0;  // acquisition to queue
  int framesPerPhase = 3;     // refresh at least every dt / 2 (issue 9): every dt / 3
  std::uint64_t seed = 1;
};

struct GateFrame {
  double startS = 0, presentS = 0, renderS = 0, budgetS = 0;
  double step = 0, resolution = 1;
  GatedFrame shown;
};

class GateSimulation {
 public:
  GateSimulation(const EcgSignal& ecg, const GateSimulationOptions& options);
  // Every frame presented over the signal, in order (none before the clock has an R-R).
  std::vector<GateFrame> run();
  // When the clock first had an R-R (after run()).
  double gatedAtS() const { return gatedAtS_; }
  // For each beat that reached a gated clock: its R time and how far the R-R the clock expected
  // missed the one that came (ms, signed: predicted - true; after run()).
  struct RrPrediction {
    double rTimeS, errorMs;
  };
  const std::vector<RrPrediction>& rrPredictions() const { return rrPredictions_; }

 private:
  const EcgSignal& ecg_;
  GateSimulationOptions options_;
  double gatedAtS_ = 0;
  std::vector<RrPrediction> rrPredictions_;
};

}  // namespace cardio
