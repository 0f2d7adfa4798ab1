#include "ecg/ThresholdDetector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cardio {
namespace {

constexpr double kWindowS = 2.0;  // max and mean over a beat even at 40 bpm; an artefact
                                  // raises xi for no longer than this
constexpr double kLearnS = 2.0;   // the first xi needs at least one beat
// No second beat within 200 ms of an R peak, nor within 35 % of the last R-R (the T wave on a
// swaying baseline can reach xi; a premature beat comes later than that).
constexpr double kRefractoryS = 0.2;
constexpr double kRefractoryRrShare = 0.35;
constexpr double kHoldS = 0.01;      // the pulse ends after 10 ms below xi (noise chatter)
constexpr double kMaxPulseS = 0.15;  // bounded latency even when the signal stays above xi
constexpr double kSearchS = 0.03;    // the R peak is looked for this far around the pulse
constexpr double kBandLowHz = 0.5, kBandHighHz = 40.0;
constexpr double kMinSwingMv = 0.1;  // below this between max and mean: no ECG (lead off)
constexpr double kPi = 3.14159265358979323846;

}  // namespace

ThresholdDetector::ThresholdDetector(double sampleRateHz)
    : locator_(sampleRateHz > 0 ? sampleRateHz : 1, kLearnS + 1.0),
      highPassAlpha_(1 / (1 + 2 * kPi * kBandLowHz / sampleRateHz)),
      lowPassAlpha_(1 - std::exp(-2 * kPi * kBandHighHz / sampleRateHz)) {
  if (!(sampleRateHz > 0))
    throw std::invalid_argument("paper R-peak detector: sample rate must be positive, got " +
                                std::to_string(sampleRateHz));
}

double ThresholdDetector::monitorBand(double millivolts) {
  if (!bandPrimed_) {  // start from the first sample, not from a step up from 0
    lowPassed_ = previousLowPassed_ = millivolts;
    bandPrimed_ = true;
  }
  lowPassed_ += lowPassAlpha_ * (millivolts - lowPassed_);
  highPassed_ = highPassAlpha_ * (highPassed_ + lowPassed_ - previousLowPassed_);
  previousLowPassed_ = lowPassed_;
  return highPassed_;
}

void ThresholdDetector::updateWindow(const Sample& s) {
  window_.push_back(s);
  windowSum_ += s.mv;
  while (window_.front().t < s.t - kWindowS) {
    windowSum_ -= window_.front().mv;
    window_.pop_front();
  }
  while (!maxima_.empty() && maxima_.back().mv <= s.mv) maxima_.pop_back();
  maxima_.push_back(s);
  while (maxima_.front().t < s.t - kWindowS) maxima_.pop_front();
  const double mean = windowSum_ / window_.size();
  swing_ = maxima_.front().mv - mean;
  xi_ = (maxima_.front().mv + mean) / 2;
}

double ThresholdDetector::refractoryS() const {
  return std::max(kRefractoryS, kRefractoryRrShare * lastRrS_);
}

void ThresholdDetector::trigger(const Sample& s, double xi, double nowS,
                                std::vector<DetectedBeat>& beats) {
  if (s.mv >= xi && swing_ >= kMinSwingMv) {
    if (!inPulse_ && s.t - lastRS_ >= refractoryS()) {
      inPulse_ = true;
      pulseStartS_ = s.t;
    }
    if (inPulse_) lastHighS_ = s.t;
  }
  if (!inPulse_ || (s.t - lastHighS_ < kHoldS && s.t - pulseStartS_ < kMaxPulseS)) return;
  inPulse_ = false;
  const RPeakLocator::Peak peak = locator_.locate(pulseStartS_ - kSearchS, lastHighS_ + kSearchS);
  const double r = peak.timeS;
  if (r - lastRS_ < refractoryS()) return;
  if (lastRS_ > -1e299) lastRrS_ = r - lastRS_;
  lastRS_ = r;
  beats.push_back({r, nowS, peak.widthS});
}

void ThresholdDetector::push(double timeS, double millivolts, std::vector<DetectedBeat>& beats) {
  const Sample s{timeS, monitorBand(millivolts)};
  locator_.push(timeS, millivolts);
  updateWindow(s);
  if (learnt_) {
    trigger(s, xi_, timeS, beats);
    return;
  }
  learning_.push_back(s);
  if (timeS - learning_.front().t < kLearnS) return;
  // The first xi, from all the learnt samples, decides their beats too (decided now).
  learnt_ = true;
  for (const Sample& old : learning_) trigger(old, xi_, timeS, beats);
  learning_.clear();
}

}  // namespace cardio
