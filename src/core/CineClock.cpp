#include "core/CineClock.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cardio {

CineClock::CineClock(std::vector<double> phasePercent, double heartRateBpm, Clock::time_point start)
    : phasePercent_(std::move(phasePercent)), heartRateBpm_(heartRateBpm), anchor_(start) {
  if (phasePercent_.empty()) throw std::invalid_argument("cine clock: no phases to play");
  for (std::size_t k = 0; k < phasePercent_.size(); ++k) {
    const double p = phasePercent_[k];
    if (!(p >= 0.0 && p < 100.0) || (k > 0 && p <= phasePercent_[k - 1]))
      throw std::invalid_argument("cine clock: phase " + std::to_string(k) + " at " +
                                  std::to_string(p) + " % of R-R is out of order or range");
  }
  if (!(heartRateBpm > 0.0) || !std::isfinite(heartRateBpm))
    throw std::invalid_argument("cine clock: heart rate must be positive, got " +
                                std::to_string(heartRateBpm));
}

double CineClock::cardiacFraction(Clock::time_point t) const {
  if (paused_) return anchorFraction_;
  const double elapsedMs = std::chrono::duration<double, std::milli>(t - anchor_).count();
  const double f = anchorFraction_ + elapsedMs / rrIntervalMs();
  const double wrapped = f - std::floor(f);
  return wrapped < 1.0 ? wrapped : 0.0;  // floor rounding can leave exactly 1
}

std::size_t CineClock::phaseAt(double fraction) const {
  const double percent = fraction * 100.0;
  std::size_t k = phasePercent_.size() - 1;  // before phase 0: last phase of the previous beat
  for (std::size_t i = 0; i < phasePercent_.size(); ++i)
    if (phasePercent_[i] <= percent) k = i;
  return k;
}

std::size_t CineClock::phaseIndex(Clock::time_point t) const { return phaseAt(cardiacFraction(t)); }

void CineClock::reanchor(Clock::time_point t) {
  anchorFraction_ = cardiacFraction(t);
  anchor_ = t;
}

void CineClock::pause(Clock::time_point t) {
  if (paused_) return;
  reanchor(t);
  paused_ = true;
}

void CineClock::resume(Clock::time_point t) {
  if (!paused_) return;
  anchor_ = t;
  paused_ = false;
}

void CineClock::stepPhase(int delta) {
  if (!paused_) return;
  const long n = static_cast<long>(phasePercent_.size());
  const long k = ((static_cast<long>(phaseAt(anchorFraction_)) + delta) % n + n) % n;
  anchorFraction_ = phasePercent_[static_cast<std::size_t>(k)] / 100.0;
}

void CineClock::setHeartRate(double bpm, Clock::time_point t) {
  if (!(bpm > 0.0) || !std::isfinite(bpm))
    throw std::invalid_argument("cine clock: heart rate must be positive, got " +
                                std::to_string(bpm));
  reanchor(t);
  heartRateBpm_ = bpm;
}

}  // namespace cardio
