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
}

}  // namespace cardio
