#pragma once
// A recorded or generated ECG lead: samples in millivolts at a fixed rate, with the R-peak times
// where they are known (synthetic signals, annotated records) for measuring detectors.
#include <string>
#include <vector>

namespace cardio {

struct EcgSignal {
  double sampleRateHz = 360.0;
  std::vector<double> millivolts;
  std::vector<double> rPeakTimesS;  // true R-peak times, empty when unknown
  std::vector<bool> rPeakIsPvc;     // per rPeakTimesS entry: a premature ventricular beat
  std::string lead;                 // e.g. "MLII"; empty when unknown
  std::string source;               // where it came from, for error messages

  double durationS() const { return millivolts.size() / sampleRateHz; }
  double timeOf(std::size_t sample) const { return sample / sampleRateHz; }
  // Throws std::invalid_argument naming `source` on a bad rate, non-finite samples, R-peak
  // times out of order or PVC flags that do not match them.
  void validate() const;
};

}  // namespace cardio
