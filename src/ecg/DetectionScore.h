#pragma once
// Beat-by-beat comparison of detected R peaks with reference beats, as ANSI/AAMI EC57 and WFDB's
// bxb do it: a detection matches a reference beat within the match window (150 ms), each beat
// at most once, closest pairs first; Se = TP / (TP + FN), +P = TP / (TP + FP), and the timing
// error of the matched pairs.
#include <cstddef>
#include <vector>

namespace cardio {

struct DetectionScore {
  std::size_t truePositives = 0, falseNegatives = 0, falsePositives = 0;
  double sensitivity = 0;           // Se, 0 when there are no reference beats
  double positivePredictivity = 0;  // +P, 0 when there are no detections
  double f1 = 0;                    // 2 Se +P / (Se + +P)
  double medianTimingErrorS = 0;    // median |detected - reference| of the matched pairs
  double maxTimingErrorS = 0;

  // Both lists in seconds, ascending. Only beats in [fromS, toS] are scored (leave out a
  // learning period, or the end of a record that a detector has not yet decided). Throws
  // std::invalid_argument for an unordered list or a window that is not positive.
  static DetectionScore compare(const std::vector<double>& referenceS,
                                const std::vector<double>& detectedS, double windowS = 0.15,
                                double fromS = -1e300, double toS = 1e300);
};

}  // namespace cardio
