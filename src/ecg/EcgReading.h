#pragma once
// One item an ECG source hands to the gating: a sample (mV) or a trigger event (an R-wave pulse
// from a monitor, or a device's trigger flag), stamped on the acquisition clock.
#include <cstdint>

namespace cardio {

struct EcgReading {
  enum class Kind : std::uint8_t { Sample, Trigger };
  Kind kind = Kind::Sample;
  double timeS = 0;       // acquisition clock (EcgSource::nowS(): steady_clock), s
  double millivolts = 0;  // Sample only
};

}  // namespace cardio
