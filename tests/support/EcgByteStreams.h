#pragma once
// Byte streams the ECG devices send, built from the formats' definitions, for the decoder and
// source tests.
#include <array>
#include <cstdint>
#include <vector>

#include "ecg/UsbEcgPacket.h"

namespace cardio {

// One OpenBCI Cyton packet: header, sample number, eight 24-bit big-endian channels, six aux
// bytes, footer 0xC0.
inline std::vector<std::uint8_t> openBciPacket(int sampleNumber, const std::array<int, 8>& counts) {
  std::vector<std::uint8_t> p{0xA0, static_cast<std::uint8_t>(sampleNumber)};
  for (const int c : counts) {
    const auto u = static_cast<std::uint32_t>(c) & 0xFFFFFF;
    p.push_back(static_cast<std::uint8_t>(u >> 16));
    p.push_back(static_cast<std::uint8_t>(u >> 8));
    p.push_back(static_cast<std::uint8_t>(u));
  }
  for (int i = 0; i < 6; ++i) p.push_back(0);
  p.push_back(0xC0);
  return p;
}

// A USB packet whose samples encode its sequence number (sample i = seq * 10 + i uV), with a
// trigger at `triggerIndex` (none when negative).
inline UsbEcgPacket usbPacket(std::uint32_t sequence, int samples, int triggerIndex) {
  UsbEcgPacket p;
  p.sequence = sequence;
  p.sampleRateHz = 500;
  p.trigger = triggerIndex >= 0;
  p.triggerIndex = static_cast<std::uint8_t>(p.trigger ? triggerIndex : 0);
  for (int i = 0; i < samples; ++i)
    p.microvolts.push_back(static_cast<std::int16_t>((sequence % 3000) * 10 + i));
  return p;
}

}  // namespace cardio
