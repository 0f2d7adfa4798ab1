#pragma once
// Back-dates a detection to its R peak: keeps the last few seconds of raw samples and finds, in
// a window where a detector says the QRS lies, the sample farthest from the baseline (the
// median from 200 ms before the window to its end), on a lightly smoothed copy so that noise
// does not move the peak. Also the width of the R wave there: the time its deviation from the
// baseline stays above half the peak's (a ventricular beat's QRS is about twice as wide).
#include <cstddef>
#include <deque>

namespace cardio {

class RPeakLocator {
 public:
  // Keeps `spanS` seconds; smooths with a centred moving average of `smoothS` seconds.
  RPeakLocator(double sampleRateHz, double spanS, double smoothS = 0.01);

  void push(double timeS, double millivolts);
  struct Peak {
    double timeS = 0;
    double widthS = 0;  // full width at half the peak's deviation; 0 when none held
  };
  // The R peak within [fromS, toS] (clipped to the samples held); at `toS` if none held.
  Peak locate(double fromS, double toS) const;

 private:
  struct Sample {
    double t, mv;
  };
  double smoothedDeviation(std::size_t i, double baseline) const;
  double halfWidthS(std::size_t peak, double baseline, double peakDeviation) const;

  std::deque<Sample> samples_;
  double spanS_;
  std::size_t smoothHalf_;
};

}  // namespace cardio
