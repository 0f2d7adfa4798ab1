#include "ecg/RrEstimator.h"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace cardio {
namespace {

constexpr std::size_t kAveragedIntervals = 8;
constexpr double kAcceptLow = 0.8, kAcceptHigh = 1.2;
constexpr double kSustainedAgreement = 0.2;
constexpr double kRegularCv = 0.05;

}  // namespace

double RrEstimator::averageS() const {
  if (accepted_.empty()) throw std::logic_error("R-R estimator: no interval yet");
  return std::accumulate(accepted_.begin(), accepted_.end(), 0.0) / accepted_.size();
}

bool RrEstimator::regular() const {
  if (accepted_.size() < 3) return false;
  const double mean = averageS();
  double var = 0;
  for (double rr : accepted_) var += (rr - mean) * (rr - mean);
  return std::sqrt(var / accepted_.size()) < kRegularCv * mean;
}

bool RrEstimator::addInterval(double rrS) {
  if (!(rrS > 0) || !std::isfinite(rrS))
    throw std::invalid_argument("R-R estimator: interval must be positive, got " +
                                std::to_string(rrS));
  last_ = rrS;
  lastPremature_ = false;
  const double average = accepted_.empty() ? rrS : averageS();
  const bool accept = rrS >= kAcceptLow * average && rrS <= kAcceptHigh * average;
  if (accept) {
    pending_ = 0;
    accepted_.push_back(rrS);
    if (accepted_.size() > kAveragedIntervals) accepted_.pop_front();
    return true;
  }
  if (pending_ > 0 && std::abs(rrS - pending_) <= kSustainedAgreement * pending_) {
    accepted_ = {pending_, rrS};  // a new rate: forget the old one
    pending_ = 0;
    return true;
  }
  lastPremature_ = rrS < kAcceptLow * average && regular();
  pending_ = rrS;
  return false;
}

double RrEstimator::predictedS() const {
  const double average = averageS();
  return lastPremature_ ? 2 * average - last_ : average;
}

}  // namespace cardio
