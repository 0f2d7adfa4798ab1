#include "ecg/GatingClock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {

GatingClock::GatingClock(const GatingClockOptions& options) : options_(options) {
  if (options_.phases < 2)
    throw std::invalid_argument("gating clock: needs at least two phases, got " +
                                std::to_string(options_.phases));
}

void GatingClock::onBeat(const DetectedBeat& beat) {
  if (beats_ > 0) {
    const double rr = beat.rTimeS - lastRS_;
    if (!(rr > 0)) return;  // out of order: not a new beat
    lastIntervalS_ = rr;
    estimator_.addInterval(rr, beat.qrsWidthS);
  }
  lastRS_ = beat.rTimeS;
  ++beats_;
}

double GatingClock::intervalS() const {
  if (!gated()) throw std::logic_error("gating clock: no R-R interval yet");
  return options_.mode == GatingMode::Delayed ? lastIntervalS_ : estimator_.predictedS();
}

double GatingClock::nextPhaseInstant(double earliestS, int framesPerPhase) const {
  const double n = static_cast<double>(options_.phases) * framesPerPhase;
  double start = lastRS_, dt = lastIntervalS_ / n;
  if (earliestS > lastRS_ + lastIntervalS_) {  // past the replay: the predicted next cycle
    start = lastRS_ + lastIntervalS_;
    dt = estimator_.predictedS() / n;
  }
  const double j = std::ceil((earliestS - start) / dt - 1e-9);
  return start + std::max(0.0, j) * dt;
}

double GatingClock::positionAt(double presentS) const {
  const double cycles = static_cast<double>(beats_ - 1);
  const double sinceR = presentS - lastRS_;
  if (options_.mode == GatingMode::Predictive) return cycles + sinceR / estimator_.predictedS();
  // Delayed: the replay of the cycle just measured; where it ends before the next R is known,
  // the cycle the ECG is in now follows at its predicted length (the reference one cycle
  // later is that cycle).
  if (sinceR < lastIntervalS_) return cycles + sinceR / lastIntervalS_;
  return cycles + 1 + (sinceR - lastIntervalS_) / estimator_.predictedS();
}

GatedFrame GatingClock::present(double presentS) {
  const double n = static_cast<double>(options_.phases);
  double position = positionAt(presentS);
  // A late R would send the display back to the start of the cycle: at most one phase back,
  // then hold until the ECG catches up.
  position = std::max(position, highestShown_ - 1.0 / n);
  highestShown_ = std::max(highestShown_, position);

  GatedFrame frame;
  const double phases = std::floor(position * n);
  double weight = position * n - phases;
  long long whole = static_cast<long long>(phases);
  if (!options_.interpolation) {  // the nearest whole phase, as the paper shows them
    if (weight >= 0.5) ++whole;
    weight = 0;
  }
  const long long count = static_cast<long long>(options_.phases);
  frame.phase = static_cast<std::size_t>(((whole % count) + count) % count);
  frame.nextPhase = (frame.phase + 1) % options_.phases;
  frame.weight = weight;
  frame.position = (static_cast<double>(whole) + weight) / n;
  frame.fraction = (static_cast<double>(frame.phase) + weight) / n;
  return frame;
}

}  // namespace cardio
