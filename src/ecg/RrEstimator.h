#pragma once
// The R-R interval the gating clock expects next, robust to ectopic beats: an interval outside
// 80-120 % of the mean of the accepted ones does not rescale the next cycle; the estimate is
// the mean of the last 8 accepted intervals (on PVC-rich rhythms it predicts best); two
// consecutive outliers that agree within 20 % are a new sustained rate, adopted at once. After
// a premature beat in a regular rhythm the next interval is expected to be the compensatory
// pause (the sinus node keeps its rhythm: the two intervals sum to two cycles).
#include <cstddef>
#include <deque>

namespace cardio {

class RrEstimator {
 public:
  // One interval between consecutive R peaks, s; returns whether it was accepted. Throws
  // std::invalid_argument for one that is not positive.
  bool addInterval(double rrS);

  // Mean of the last 8 accepted intervals, and the next interval expected; both throw
  // std::logic_error before the first interval.
  double averageS() const;
  double predictedS() const;
  // Regular: the accepted intervals vary by less than 5 % (sinus, with or without ectopy;
  // atrial fibrillation is not).
  bool regular() const;

 private:
  std::deque<double> accepted_;
  double pending_ = 0;  // an outlier waiting for a second one (0: none)
  double last_ = 0;
  bool lastPremature_ = false;
};

}  // namespace cardio
