#include "ecg/BeatDetector.h"

#include <stdexcept>

#include "ecg/PanTompkinsDetector.h"
#include "ecg/ThresholdDetector.h"

namespace cardio {

std::unique_ptr<BeatDetector> makeBeatDetector(const std::string& name, double sampleRateHz) {
  if (name == "paper") return std::make_unique<ThresholdDetector>(sampleRateHz);
  if (name == "pan-tompkins") return std::make_unique<PanTompkinsDetector>(sampleRateHz);
  throw std::invalid_argument("unknown R-peak detector '" + name +
                              "' (expected paper or pan-tompkins)");
}

std::vector<DetectedBeat> detectBeats(BeatDetector& detector, const EcgSignal& signal) {
  std::vector<DetectedBeat> beats;
  for (std::size_t n = 0; n < signal.millivolts.size(); ++n)
    detector.push(signal.timeOf(n), signal.millivolts[n], beats);
  return beats;
}

}  // namespace cardio
