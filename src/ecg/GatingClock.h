#pragma once
// The ECG gating clock (paper sec. 3.7, ECG-gating): from detected R peaks it decides which
// cardiac time a frame shows at the instant it will be on screen. Every decision is made from
// timestamps passed in, so the same clock runs against the wall clock or a simulated one.
//   delayed (the paper): the display runs one cycle behind the ECG. When R_k is known the cycle
//     just measured, dT = R_k - R_{k-1}, is replayed from R_k on, phase j at R_k + j dT / N,
//     each phase on screen for dt = dT / N. Where the replay ends before the next R is known
//     (the ECG's cycle is longer), the present cycle follows at its predicted length.
//   predictive (ours): no cycle of delay. A frame shows the cardiac time at its own present
//     instant, (t - R) / dT' with dT' the predicted R-R (RrEstimator). Late in a cycle whose R
//     has not been detected by the frame's start, dT' is the median R-R given that (a normal
//     spread about the prediction, sigma from its recent misses): the tail of diastole is
//     stretched; past that length the next cycle is assumed to have begun, and the next
//     detected R re-anchors the cycle.
// In both modes the display never runs backwards by more than one phase: where a re-anchor
// would, it holds one phase back until the ECG catches up.
#include <cmath>
#include <cstddef>
#include <deque>

#include "ecg/BeatDetector.h"
#include "ecg/RrEstimator.h"

namespace cardio {

enum class GatingMode { Delayed, Predictive };

struct GatingClockOptions {
  GatingMode mode = GatingMode::Delayed;
  std::size_t phases = 10;    // N, the phases of one R-R
  bool interpolation = true;  // blend between phases, or show the nearest whole phase
};

struct GatedFrame {
  double position = 0;  // cardiac cycles since the first gated R, fractional part the R-R share
  double fraction = 0;  // position's R-R share, [0, 1)
  std::size_t phase = 0, nextPhase = 0;  // the two phases to blend ...
  double weight = 0;                     // ... with this weight on nextPhase (0 unless blended)
};

class GatingClock {
 public:
  // Throws std::invalid_argument for fewer than two phases.
  explicit GatingClock(const GatingClockOptions& options);

  // A detected beat, handed over at (or after) beat.detectedAtS, in the order detected.
  void onBeat(const DetectedBeat& beat);
  bool gated() const { return beats_ >= 2; }  // an R-R is known
  // dT in use: the replayed cycle (delayed) or the predicted one (predictive). Needs gated().
  double intervalS() const;
  double phaseBudgetS() const { return intervalS() / options_.phases; }  // dt = dT / N
  // The R-R expected from the last R on (either mode), and that R. Need gated().
  double predictedIntervalS() const { return estimator_.predictedS(); }
  double lastRS() const { return lastRS_; }
  // Delayed mode: the first phase instant R + j dt at or after `earliestS` (past the replay,
  // of the predicted cycle after it).
  // With `framesPerPhase` > 1, the instants between phases too (R + j dt / framesPerPhase).
  double nextPhaseInstant(double earliestS, int framesPerPhase = 1) const;
  // What a frame that will be on screen at `presentS`, started at `nowS` (every beat detected
  // by then handed over; NaN: at presentS), shows. Needs gated().
  GatedFrame present(double presentS, double nowS = std::nan(""));

 private:
  double positionAt(double presentS, double nowS) const;
  // The spread of the R-R about its prediction: 1.4826 times the median recent miss.
  double spreadS() const;

  GatingClockOptions options_;
  RrEstimator estimator_;
  std::size_t beats_ = 0;
  double lastRS_ = 0, lastIntervalS_ = 0;
  double highestShown_ = -1e300;  // the largest position shown so far
  double detectionDelayS_ = 0;    // the last beat's, detection less R
  std::deque<double> misses_;     // |predicted - measured| of the last accepted R-Rs, s
};

}  // namespace cardio
