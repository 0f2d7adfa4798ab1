#pragma once
// Back-dates a detection to its R peak: keeps the last few seconds of raw samples and finds, in
// a window where a detector says the QRS lies, the sample farthest from the baseline (the
// median from 200 ms before the window to its end), on a lightly smoothed copy so that noise
// does not move the peak.
#include <cstddef>
#include <deque>

namespace cardio {

class RPeakLocator {
 public:
  // Keeps `spanS` seconds; smooths with a centred moving average of `smoothS` seconds.
  RPeakLocator(double sampleRateHz, double spanS, double smoothS = 0.01);

  void push(double timeS, double millivolts);
  // Time of the R peak within [fromS, toS] (clipped to the samples held); `toS` if none held.
  double locate(double fromS, double toS) const;

 private:
  struct Sample {
    double t, mv;
  };
  std::deque<Sample> samples_;
  double spanS_;
  std::size_t smoothHalf_;
};

}  // namespace cardio
