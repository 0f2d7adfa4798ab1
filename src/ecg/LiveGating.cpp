#include "ecg/LiveGating.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cardio {
namespace {

std::string seconds(double s) {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed << s << " s";
  return out.str();
}

}  // namespace

LiveGating::LiveGating(EcgSource& source, const LiveGatingOptions& options)
    : source_(source), options_(options), freeIntervalS_(60 / options.fallbackHeartRateBpm) {
  if (!(options.fallbackHeartRateBpm > 0))
    throw std::invalid_argument("gating: the fallback heart rate must be positive");
  makeBeatDetector(options.detector, 360);  // a bad name fails here, not at the first sample
  restart();
  reason_ = "waiting for R peaks";
}

void LiveGating::start() {
  if (source_.state() == EcgSourceState::Idle) source_.start();
}

void LiveGating::restart() {
  clock_ = std::make_unique<GatingClock>(options_.clock);
  detector_.reset();
  detectorRateHz_ = 0;
  lastRS_ = -1e300;
}

double LiveGating::intervalS() const { return gated_ ? clock_->intervalS() : freeIntervalS_; }

void LiveGating::onBeat(const DetectedBeat& beat) {
  clock_->onBeat(beat);
  if (lastRS_ > -1e300) {
    rrSumS_ += beat.rTimeS - lastRS_;
    ++rrCount_;
  }
  lastRS_ = beat.rTimeS;
  ++beats_;
  rTimes_.push_back(beat.rTimeS);
}

void LiveGating::feed(const EcgReading& reading) {
  if (reading.kind == EcgReading::Kind::Trigger) {
    onBeat({reading.timeS, reading.timeS});  // a monitor's R trigger: the beat itself
    return;
  }
  lastSampleS_ = reading.timeS;
  samples_.push_back({reading.timeS, reading.millivolts, false});
  const double rate = source_.sampleRateHz();
  if (rate <= 0) return;  // a text source still measuring its rate
  if (!detector_ || rate != detectorRateHz_) {
    detector_ = makeBeatDetector(options_.detector, rate);
    detectorRateHz_ = rate;
  }
  std::vector<DetectedBeat> beats;
  detector_->push(reading.timeS, reading.millivolts, beats);
  for (const DetectedBeat& b : beats) onBeat(b);
}

std::string LiveGating::problemAt(double nowS) const {
  switch (source_.state()) {
    case EcgSourceState::Disconnected:
      return "source disconnected (" + source_.lastError() + ")";
    case EcgSourceState::Stalled:
      return "source stalled";
    case EcgSourceState::Failed:
      return "source failed (" + source_.lastError() + ")";
    case EcgSourceState::Finished:
      return "source finished";
    default:
      break;
  }
  // Trigger-only sources deliver no samples: only the R peaks count for them.
  if (source_.stats().samples > 0 && nowS - lastSampleS_ > options_.silentAfterS)
    return "no samples for " + seconds(nowS - lastSampleS_);
  if (!clock_->gated()) return "waiting for R peaks";
  if (nowS - lastRS_ > options_.missedCycles * clock_->intervalS())
    return "no R peak for " + seconds(nowS - lastRS_);
  return "";
}

void LiveGating::runFree(const std::string& reason) {
  if (gated_) {
    // From where the display is, at the last measured rate: no jump.
    anchorS_ = lastPresentS_;
    anchorPosition_ = lastPosition_;
    freeIntervalS_ = clock_->intervalS();
    gated_ = false;
    ++fallbacks_;
  }
  // A gap leaves the detector's filters and the clock's R-R history stale: start both afresh.
  if (clock_->gated() || reason.rfind("waiting", 0) != 0) restart();
  reason_ = reason;
}

void LiveGating::poll(double nowS) {
  EcgReading reading;
  while (source_.queue().pop(reading)) feed(reading);
  trim(nowS);
  const std::string problem = problemAt(nowS);
  if (problem.empty()) {
    if (!gated_ && fallbacks_ > 0) ++resumes_;
    gated_ = true;
    reason_.clear();
    freeIntervalS_ = clock_->intervalS();
  } else if (gated_ || problem != reason_) {
    runFree(problem);
  }
}

GatedFrame LiveGating::freeFrame(double presentS) const {
  // As GatingClock::present shows a position: blended, or the nearest whole phase.
  const double n = static_cast<double>(options_.clock.phases);
  const double x = (anchorPosition_ + (presentS - anchorS_) / freeIntervalS_) * n;
  long long whole = static_cast<long long>(std::floor(x));
  double weight = x - std::floor(x);
  if (!options_.clock.interpolation) {
    if (weight >= 0.5) ++whole;
    weight = 0;
  }
  const long long count = static_cast<long long>(options_.clock.phases);
  GatedFrame f;
  f.phase = static_cast<std::size_t>(((whole % count) + count) % count);
  f.nextPhase = (f.phase + 1) % options_.clock.phases;
  f.weight = weight;
  f.position = (static_cast<double>(whole) + weight) / n;
  f.fraction = (static_cast<double>(f.phase) + weight) / n;
  return f;
}

GatedFrame LiveGating::present(double presentS, double nowS) {
  if (framesGated_ + framesFree_ == 0 && !gated_) anchorS_ = presentS;
  const GatedFrame f = gated_ ? clock_->present(presentS, nowS) : freeFrame(presentS);
  ++(gated_ ? framesGated_ : framesFree_);
  lastPosition_ = f.position;
  lastPresentS_ = presentS;
  shown_.push_back({presentS, f.fraction, gated_});
  return f;
}

void LiveGating::trim(double nowS) {
  const double from = nowS - options_.historyS;
  while (!samples_.empty() && samples_.front().timeS < from) samples_.pop_front();
  while (!shown_.empty() && shown_.front().timeS < from) shown_.pop_front();
  while (!rTimes_.empty() && rTimes_.front() < from) rTimes_.pop_front();
}

}  // namespace cardio
