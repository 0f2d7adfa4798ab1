#include "ecg/PanTompkinsDetector.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace cardio {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHighPassHz = 5.0, kLowPassHz = 15.0;
constexpr double kIntegrationS = 0.15;  // about the widest QRS
constexpr double kLearnS = 2.0;
constexpr double kRefractoryS = 0.2;
constexpr double kTWaveS = 0.36;
constexpr double kSearchBackFactor = 1.66;
constexpr int kRrAverageBeats = 8;
// The integrated QRS peaks about 100 ms after the R (band-pass delay plus half the window):
// the raw R peak is looked for this far before it.
constexpr double kRSearchFromS = 0.25, kRSearchToS = 0.0;
constexpr double kSlopeSpanS = 2.0;

}  // namespace

double PanTompkinsDetector::Biquad::step(double x) {
  const double y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
  x2 = x1;
  x1 = x;
  y2 = y1;
  y1 = y;
  return y;
}

PanTompkinsDetector::PanTompkinsDetector(double sampleRateHz)
    : rate_(sampleRateHz), locator_(sampleRateHz >= 50 ? sampleRateHz : 50, kLearnS + 1.0) {
  if (!(sampleRateHz >= 50))
    throw std::invalid_argument(
        "pan-tompkins R-peak detector: sample rate must be at least 50 Hz, "
        "got " +
        std::to_string(sampleRateHz));
  // Second-order Butterworth sections by the bilinear transform (Q = 1/sqrt 2).
  const double cw = std::cos(2 * kPi * kHighPassHz / rate_);
  const double aw = std::sin(2 * kPi * kHighPassHz / rate_) / std::sqrt(2.0);
  highPass_ = {(1 + cw) / 2 / (1 + aw), -(1 + cw) / (1 + aw), (1 + cw) / 2 / (1 + aw),
               -2 * cw / (1 + aw), (1 - aw) / (1 + aw)};
  const double cl = std::cos(2 * kPi * kLowPassHz / rate_);
  const double al = std::sin(2 * kPi * kLowPassHz / rate_) / std::sqrt(2.0);
  lowPass_ = {(1 - cl) / 2 / (1 + al), (1 - cl) / (1 + al), (1 - cl) / 2 / (1 + al),
              -2 * cl / (1 + al), (1 - al) / (1 + al)};
}

PanTompkinsDetector::Integrated PanTompkinsDetector::filter(double timeS, double millivolts) {
  if (squares_.empty()) {  // as if the first value had always been there: no start-up step
    highPass_.x1 = highPass_.x2 = millivolts;
  }
  const double bp = lowPass_.step(highPass_.step(millivolts));
  std::copy_backward(bp_, bp_ + 4, bp_ + 5);
  bp_[0] = bp;
  const double derivative = (2 * bp_[0] + bp_[1] - bp_[3] - 2 * bp_[4]) * rate_ / 8;
  squares_.push_back(derivative * derivative);
  squareSum_ += squares_.back();
  if (squares_.size() > static_cast<std::size_t>(std::lround(kIntegrationS * rate_))) {
    squareSum_ -= squares_.front();
    squares_.pop_front();
  }
  slopes_.emplace_back(timeS, std::abs(derivative));
  while (slopes_.front().first < timeS - kSlopeSpanS) slopes_.pop_front();
  return {timeS, std::max(0.0, squareSum_ / squares_.size()), std::abs(derivative)};
}

double PanTompkinsDetector::maxSlope(double fromS, double toS) const {
  double best = 0;
  for (const auto& [t, slope] : slopes_)
    if (t >= fromS && t <= toS) best = std::max(best, slope);
  return best;
}

double PanTompkinsDetector::thresholdI1() const {
  const double i1 = npki_ + 0.25 * (spki_ - npki_);
  return irregular_ ? i1 / 2 : i1;
}

double PanTompkinsDetector::rrAverage2() const {
  const std::deque<double>& rr = rr2_.empty() ? rr1_ : rr2_;
  return std::accumulate(rr.begin(), rr.end(), 0.0) / rr.size();
}

void PanTompkinsDetector::acceptQrs(const Peak& p, double nowS, std::vector<DetectedBeat>& beats) {
  const RPeakLocator::Peak peak = locator_.locate(p.t - kRSearchFromS, p.t - kRSearchToS);
  const double r = peak.timeS;
  lastQrsPeakS_ = searchFromS_ = p.t;
  lastQrsSlope_ = p.slope;
  haveSearchBack_ = false;
  if (r - lastRS_ < kRefractoryS) return;
  if (lastRS_ > -1e299) {
    const double rr = r - lastRS_;
    // RR AVERAGE2 keeps the intervals within 92-116 % of itself; eight irregular ones in a
    // row mean a new rhythm, and it restarts from RR AVERAGE1.
    const bool regular = rr2_.empty() || (rr >= 0.92 * rrAverage2() && rr <= 1.16 * rrAverage2());
    irregular_ = !regular;
    rr1_.push_back(rr);
    if (rr1_.size() > kRrAverageBeats) rr1_.pop_front();
    if (regular) {
      rr2_.push_back(rr);
      if (rr2_.size() > kRrAverageBeats) rr2_.pop_front();
    } else if (rr1_.size() == kRrAverageBeats &&
               std::none_of(rr1_.begin(), rr1_.end(), [&](double v) {
                 return v >= 0.92 * rrAverage2() && v <= 1.16 * rrAverage2();
               })) {
      rr2_ = rr1_;
    }
  }
  lastRS_ = r;
  beats.push_back({r, nowS, peak.widthS});
}

void PanTompkinsDetector::classify(const Peak& p, double nowS, std::vector<DetectedBeat>& beats) {
  const double since = p.t - lastQrsPeakS_;
  const bool tWave = since < kTWaveS && p.slope < 0.5 * lastQrsSlope_;
  if (p.value > thresholdI1() && since > kRefractoryS && !tWave) {
    spki_ = 0.125 * p.value + 0.875 * spki_;
    acceptQrs(p, nowS, beats);
    return;
  }
  npki_ = 0.125 * p.value + 0.875 * npki_;
  if (since > kRefractoryS && !tWave && (!haveSearchBack_ || p.value > searchBack_.value)) {
    searchBack_ = p;
    haveSearchBack_ = true;
  }
}

void PanTompkinsDetector::searchBack(double sampleS, double nowS,
                                     std::vector<DetectedBeat>& beats) {
  if (rr1_.empty()) return;
  if (sampleS - searchFromS_ < kSearchBackFactor * rrAverage2()) return;
  if (haveSearchBack_ && searchBack_.value > thresholdI1() / 2) {
    spki_ = 0.25 * searchBack_.value + 0.75 * spki_;
    acceptQrs(searchBack_, nowS, beats);
    return;
  }
  // Nothing even at THRESHOLD I2: an artefact has lifted the signal level above the beats
  // that follow it. Halve it, and look again one average R-R later.
  spki_ /= 2;
  searchFromS_ = sampleS - (kSearchBackFactor - 1) * rrAverage2();
  haveSearchBack_ = false;
}

void PanTompkinsDetector::findPeak(const Integrated& s, double nowS,
                                   std::vector<DetectedBeat>& beats) {
  // A peak of the integrated signal: a rise, then a fall to half of the highest value.
  if (s.mwi > previousMwi_ && !rising_) {
    rising_ = true;
    candidate_ = {s.t, s.mwi, 0};
  }
  if (rising_ && s.mwi > candidate_.value) candidate_ = {s.t, s.mwi, 0};
  previousMwi_ = s.mwi;
  if (rising_ && s.mwi < 0.5 * candidate_.value) {
    rising_ = false;
    candidate_.slope = maxSlope(candidate_.t - kIntegrationS - 0.05, candidate_.t);
    classify(candidate_, nowS, beats);
  }
  searchBack(s.t, nowS, beats);
}

void PanTompkinsDetector::push(double timeS, double millivolts, std::vector<DetectedBeat>& beats) {
  locator_.push(timeS, millivolts);
  const Integrated s = filter(timeS, millivolts);
  if (learnt_) {
    findPeak(s, timeS, beats);
    return;
  }
  learning_.push_back(s);
  if (timeS - learning_.front().t < kLearnS) return;
  // Training (PT's learning phase 1): signal level from the largest integrated value, noise
  // level from the mean; then the learnt samples are decided (now) like the rest.
  double peak = 0, sum = 0;
  for (const Integrated& v : learning_) {
    peak = std::max(peak, v.mwi);
    sum += v.mwi;
  }
  spki_ = peak / 2;
  npki_ = sum / learning_.size() / 2;
  learnt_ = true;
  for (const Integrated& v : learning_) findPeak(v, timeS, beats);
  learning_.clear();
}

}  // namespace cardio
