#include "ecg/UsbEcgPacket.h"

#include <stdexcept>

#include "ecg/Crc16.h"

namespace cardio {

std::vector<std::uint8_t> UsbEcgPacket::encode() const {
  if (microvolts.size() > kMaxSamples || sampleRateHz == 0 ||
      (trigger && triggerIndex >= microvolts.size()))
    throw std::invalid_argument(
        "USB ECG packet: over 25 samples, rate 0 or trigger index out of range");
  std::vector<std::uint8_t> b{
      kMagic0, kMagic1, kVersion,
      static_cast<std::uint8_t>((trigger ? kTriggerFlag : 0) | (leadsOff ? kLeadsOffFlag : 0))};
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(sequence >> (8 * i)));
  b.push_back(static_cast<std::uint8_t>(sampleRateHz));
  b.push_back(static_cast<std::uint8_t>(sampleRateHz >> 8));
  b.push_back(static_cast<std::uint8_t>(microvolts.size()));
  b.push_back(trigger ? triggerIndex : 0);
  for (const std::int16_t v : microvolts) {
    const auto u = static_cast<std::uint16_t>(v);
    b.push_back(static_cast<std::uint8_t>(u));
    b.push_back(static_cast<std::uint8_t>(u >> 8));
  }
  const std::uint16_t crc = crc16Ccitt(b.data(), b.size());
  b.push_back(static_cast<std::uint8_t>(crc));
  b.push_back(static_cast<std::uint8_t>(crc >> 8));
  return b;
}

}  // namespace cardio
