#pragma once
// One packet of the USB ECG device format, version 1 (docs/ECG-USB.md is the specification;
// all fields little-endian):
//   0  2   magic 'E' 'C' (0x45 0x43)
//   2  1   version, 1
//   3  1   flags: bit 0 trigger (an R-wave trigger at sample triggerIndex), bit 1 leads off
//   4  4   sequence number, +1 per packet, wrapping at 2^32
//   8  2   sample rate, Hz (1..65535)
//   10 1   sample count n, 0..25
//   11 1   trigger index, < n when the trigger flag is set, else 0
//   12 2n  samples, int16, microvolts
//   12+2n 2 CRC-16/CCITT-FALSE (Crc16.h) of bytes 0 .. 11+2n
// At most 64 bytes: one full-speed bulk or interrupt packet.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cardio {

struct UsbEcgPacket {
  static constexpr std::uint8_t kMagic0 = 0x45, kMagic1 = 0x43, kVersion = 1;
  static constexpr std::size_t kHeaderBytes = 12, kCrcBytes = 2, kMaxSamples = 25;
  static constexpr std::uint8_t kTriggerFlag = 1, kLeadsOffFlag = 2;

  std::uint32_t sequence = 0;
  std::uint16_t sampleRateHz = 500;
  bool trigger = false;
  std::uint8_t triggerIndex = 0;
  bool leadsOff = false;
  std::vector<std::int16_t> microvolts;

  static std::size_t bytesFor(std::size_t samples) {
    return kHeaderBytes + 2 * samples + kCrcBytes;
  }
  // The packet's bytes, CRC included (what a device sends); std::invalid_argument when it
  // breaks the format's limits.
  std::vector<std::uint8_t> encode() const;
};

}  // namespace cardio
