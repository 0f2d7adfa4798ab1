#include "ecg/EcgSignal.h"

#include <cmath>
#include <stdexcept>

namespace cardio {

void EcgSignal::validate() const {
  const std::string who = source.empty() ? "ECG" : source;
  if (!(sampleRateHz > 0) || !std::isfinite(sampleRateHz))
    throw std::invalid_argument(who + ": sample rate must be positive");
  for (std::size_t i = 0; i < millivolts.size(); ++i)
    if (!std::isfinite(millivolts[i]))
      throw std::invalid_argument(who + ": sample " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < rPeakTimesS.size(); ++i)
    if (!std::isfinite(rPeakTimesS[i]) || (i > 0 && rPeakTimesS[i] <= rPeakTimesS[i - 1]))
      throw std::invalid_argument(who + ": R-peak times must be finite and increasing");
  if (!rPeakIsPvc.empty() && rPeakIsPvc.size() != rPeakTimesS.size())
    throw std::invalid_argument(who + ": one PVC flag per R peak expected");
}

}  // namespace cardio
