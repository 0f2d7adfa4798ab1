#pragma once
// The R-R interval the gating clock expects next, robust to ectopic beats: an interval outside
// 80-120 % of the mean of the last 8 accepted ones does not rescale the next cycle. The next
// sinus cycle comes from SinusCyclePredictor (the respiratory swing of the R-R where it is
// predictable, else the mean of the last 8). Two consecutive outliers that agree within 20 %
// are a new sustained rate, adopted at once. In a regular rhythm an outlier is told apart by
// its QRS: a premature beat with a wide QRS (over 1.5 times the accepted beats' median) is
// ventricular, and the next interval is expected to be the compensatory pause (the sinus node
// keeps its rhythm: the two intervals sum to two sinus cycles); one with a narrow QRS is taken
// for the first beat of a new rate, so a rate step is followed from its second beat. Without a
// QRS width (a trigger input), every premature beat is taken for ventricular.
#include <cstddef>
#include <deque>

#include "ecg/SinusCyclePredictor.h"

namespace cardio {

class RrEstimator {
 public:
  // One interval between consecutive R peaks, s, and the QRS width of the beat that ends it (s;
  // 0: unknown); returns whether it was accepted. Throws std::invalid_argument for an interval
  // that is not positive.
  bool addInterval(double rrS, double qrsWidthS = 0);

  // Mean of the last 8 accepted intervals, and the next interval expected; both throw
  // std::logic_error before the first interval.
  double averageS() const;
  double predictedS() const;
  // Regular: the accepted intervals vary by less than 5 % (sinus, with or without ectopy;
  // atrial fibrillation is not).
  bool regular() const;

 private:
  enum class Expect { Sinus, CompensatoryPause, NewRate };
  bool ventricular(double qrsWidthS) const;
  void accept(double rrS, double qrsWidthS);

  std::deque<double> accepted_, widths_;
  SinusCyclePredictor sinus_;
  double pending_ = 0;  // an outlier waiting for a second one (0: none)
  double last_ = 0, prematureS_ = 0, pauseS_ = 0;
  Expect expect_ = Expect::Sinus;
};

}  // namespace cardio
