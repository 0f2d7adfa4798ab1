#pragma once
// A streaming R-peak detector: samples go in one at a time, in time order, and each beat comes
// out a bounded time after its R peak, with the R time back-dated to the peak (the filters and
// the decision rules see a QRS only after it has passed) and the time at which it was decided.
#include <memory>
#include <string>
#include <vector>

#include "ecg/EcgSignal.h"

namespace cardio {

struct DetectedBeat {
  double rTimeS = 0;       // the R peak, on the samples' clock
  double detectedAtS = 0;  // the sample at which the detector decided
  double qrsWidthS = 0;    // the R wave's width at half height (0: unknown, e.g. a trigger)
  double delayS() const { return detectedAtS - rTimeS; }
};

class BeatDetector {
 public:
  virtual ~BeatDetector() = default;
  // One sample (time on the acquisition clock, millivolts); appends the beats decided at it.
  virtual void push(double timeS, double millivolts, std::vector<DetectedBeat>& beats) = 0;
  virtual std::string name() const = 0;
};

// "paper" (ThresholdDetector) or "pan-tompkins" (PanTompkinsDetector), designed for the nominal
// sample rate; throws std::invalid_argument naming the detector otherwise.
std::unique_ptr<BeatDetector> makeBeatDetector(const std::string& name, double sampleRateHz);

// Streams a whole signal through `detector`, as an acquisition thread would deliver it.
std::vector<DetectedBeat> detectBeats(BeatDetector& detector, const EcgSignal& signal);

}  // namespace cardio
