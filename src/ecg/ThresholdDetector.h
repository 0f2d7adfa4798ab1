#pragma once
// The paper's R-peak trigger (sec. 3.7, Initialization): the threshold xi = (max(ecg) +
// mean(ecg)) / 2, here over the last few seconds so that it follows the signal; the digital
// trigger is 1 while ecg >= xi, and each trigger pulse is one beat, its R time the peak within
// the pulse. The paper's formula lost its operator in print; midway between the recent maximum
// and the mean is what its Fig. 5 shows (the red line half way up the R waves). The trigger sees
// the ECG through a monitor's 0.5-40 Hz monitoring band, so that baseline sway and T waves on
// top of it do not cross xi.
#include <deque>
#include <vector>

#include "ecg/BeatDetector.h"
#include "ecg/RPeakLocator.h"

namespace cardio {

class ThresholdDetector : public BeatDetector {
 public:
  // Throws std::invalid_argument for a sample rate that is not positive.
  explicit ThresholdDetector(double sampleRateHz);

  void push(double timeS, double millivolts, std::vector<DetectedBeat>& beats) override;
  std::string name() const override { return "paper"; }

 private:
  struct Sample {
    double t, mv;
  };
  void updateWindow(const Sample& s);
  double refractoryS() const;
  void trigger(const Sample& s, double xi, double nowS, std::vector<DetectedBeat>& beats);

  double monitorBand(double millivolts);

  RPeakLocator locator_;
  double highPassAlpha_, lowPassAlpha_;  // one-pole monitoring band 0.5-40 Hz
  double lowPassed_ = 0, previousLowPassed_ = 0, highPassed_ = 0;
  bool bandPrimed_ = false;
  std::deque<Sample> window_;  // the last kWindowS seconds, for the mean
  std::deque<Sample> maxima_;  // decreasing maxima of window_ (sliding maximum)
  double windowSum_ = 0;
  std::vector<Sample> learning_;  // the first seconds, replayed once xi is known
  bool learnt_ = false;
  double xi_ = 0;
  double swing_ = 0;  // recent maximum less mean
  bool inPulse_ = false;
  double pulseStartS_ = 0, lastHighS_ = 0;
  double lastRS_ = -1e300;
  double lastRrS_ = 0;
};

}  // namespace cardio
