#include "ecg/GatingClock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace cardio {
namespace {

constexpr std::size_t kMissesHeld = 8;  // the R-R misses the spread is the median of
constexpr double kMadToSigma = 1.4826;  // median absolute deviation to a normal's sigma

// The upper tail of the standard normal, Q(z) = P(Z > z).
double upperTail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

// The median cycle length given that the cycle (predicted mu, spread sigma, normal) has lasted
// tau already: mu + sigma Q^-1(Q(z) / 2), z = (tau - mu) / sigma. Far in the tail, where Q
// underflows, the tail is exponential with rate z / sigma and its median lies sigma ln 2 / z on.
double medianCycleGivenElapsed(double mu, double sigma, double tau) {
  if (!(sigma > 0)) return mu;
  const double z = (tau - mu) / sigma;
  if (z > 8) return tau + sigma * std::log(2.0) / z;
  const double target = upperTail(z) / 2;
  double lo = std::max(z, 0.0), hi = std::max(z, 0.0) + 10;  // Q(lo) >= target > Q(hi)
  for (int i = 0; i < 50; ++i) {
    const double mid = (lo + hi) / 2;
    (upperTail(mid) > target ? lo : hi) = mid;
  }
  return mu + sigma * (lo + hi) / 2;
}

}  // namespace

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
    const double miss = beats_ > 1 ? rr - estimator_.predictedS() : 0;
    if (estimator_.addInterval(rr, beat.qrsWidthS) && beats_ > 1) {
      misses_.push_back(std::abs(miss));
      if (misses_.size() > kMissesHeld) misses_.pop_front();
    }
  }
  lastRS_ = beat.rTimeS;
  detectionDelayS_ = std::max(0.0, beat.detectedAtS - beat.rTimeS);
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

double GatingClock::spreadS() const {
  if (misses_.size() < kMissesHeld) return 0;  // too few to tell: no stretch
  std::vector<double> sorted(misses_.begin(), misses_.end());
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return kMadToSigma * sorted[sorted.size() / 2];
}

double GatingClock::positionAt(double presentS, double nowS) const {
  const double cycles = static_cast<double>(beats_ - 1);
  const double sinceR = presentS - lastRS_;
  if (options_.mode == GatingMode::Predictive) {
    // No R detected by `nowS` says the R-R is longer than nowS - delay - R: the cycle shown is
    // the median length the R-R has given that (its spread the predictor's recent misses), so
    // a late R stretches the tail of diastole instead of starting a cycle that has not begun;
    // past that length the next cycle is assumed begun, at the predicted length.
    const double predicted = estimator_.predictedS();
    const double expected =
        medianCycleGivenElapsed(predicted, spreadS(), nowS - detectionDelayS_ - lastRS_);
    if (sinceR < expected) return cycles + sinceR / expected;
    return cycles + 1 + (sinceR - expected) / predicted;
  }
  // Delayed: the replay of the cycle just measured; where it ends before the next R is known,
  // the cycle the ECG is in now follows at its predicted length (the reference one cycle
  // later is that cycle).
  if (sinceR < lastIntervalS_) return cycles + sinceR / lastIntervalS_;
  return cycles + 1 + (sinceR - lastIntervalS_) / estimator_.predictedS();
}

GatedFrame GatingClock::present(double presentS, double nowS) {
  const double n = static_cast<double>(options_.phases);
  double position = positionAt(presentS, std::isnan(nowS) ? presentS : nowS);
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
