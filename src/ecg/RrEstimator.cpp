#include "ecg/RrEstimator.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace cardio {
namespace {

constexpr std::size_t kAveragedIntervals = 8;
constexpr double kAcceptLow = 0.8, kAcceptHigh = 1.2;
constexpr double kAgreement = 0.2;  // a second outlier, or the pause, this close
constexpr double kRegularCv = 0.05;
constexpr double kWideQrs = 1.5;  // times the accepted beats' median QRS width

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

bool RrEstimator::ventricular(double qrsWidthS) const {
  if (!(qrsWidthS > 0) || widths_.empty()) return true;  // R-R alone cannot tell
  std::vector<double> sorted(widths_.begin(), widths_.end());
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return qrsWidthS > kWideQrs * sorted[sorted.size() / 2];
}

void RrEstimator::accept(double rrS, double qrsWidthS) {
  accepted_.push_back(rrS);
  if (accepted_.size() > kAveragedIntervals) accepted_.pop_front();
  if (qrsWidthS > 0) widths_.push_back(qrsWidthS);
  if (widths_.size() > kAveragedIntervals) widths_.pop_front();
  sinus_.add(rrS);
}

bool RrEstimator::addInterval(double rrS, double qrsWidthS) {
  if (!(rrS > 0) || !std::isfinite(rrS))
    throw std::invalid_argument("R-R estimator: interval must be positive, got " +
                                std::to_string(rrS));
  const double sinusExpected = accepted_.empty() ? rrS : sinus_.predictedS();
  const Expect expected = expect_;
  last_ = rrS;
  expect_ = Expect::Sinus;
  if (expected == Expect::CompensatoryPause && std::abs(rrS - pauseS_) <= kAgreement * pauseS_) {
    // The premature beat and its pause span two sinus cycles: the sinus rhythm goes on.
    const double cycle = (prematureS_ + rrS) / 2;
    sinus_.add(cycle);
    sinus_.add(cycle);
    pending_ = 0;
    return false;
  }
  const double average = accepted_.empty() ? rrS : averageS();
  if (rrS >= kAcceptLow * average && rrS <= kAcceptHigh * average) {
    pending_ = 0;
    accept(rrS, qrsWidthS);
    return true;
  }
  if (pending_ > 0 && std::abs(rrS - pending_) <= kAgreement * pending_) {
    accepted_.clear();  // a new rate: forget the old one
    sinus_.reset();
    accept(pending_, 0);
    accept(rrS, qrsWidthS);
    pending_ = 0;
    return true;
  }
  if (regular()) {
    if (rrS < kAcceptLow * average && ventricular(qrsWidthS)) {
      expect_ = Expect::CompensatoryPause;
      prematureS_ = rrS;
      pauseS_ = 2 * sinusExpected - rrS;
    } else {
      expect_ = Expect::NewRate;
    }
  }
  pending_ = rrS;
  return false;
}

double RrEstimator::predictedS() const {
  if (accepted_.empty()) throw std::logic_error("R-R estimator: no interval yet");
  switch (expect_) {
    case Expect::CompensatoryPause:
      return pauseS_;
    case Expect::NewRate:
      return last_;
    case Expect::Sinus:
      break;
  }
  // The respiratory swing is sinus rhythm's; an irregular rhythm (AF) gets the plain mean.
  return regular() ? sinus_.predictedS() : averageS();
}

}  // namespace cardio
