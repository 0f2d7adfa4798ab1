#pragma once
// The OpenBCI Cyton board's serial packet (OpenBCI "Cyton Data Format"): 33 bytes, header 0xA0,
// a sample number counting 0..255, eight channels of 24-bit big-endian two's complement ADS1299
// counts, six auxiliary bytes, and a footer 0xC0..0xC6 naming what the aux bytes hold. 250
// samples/s at 115200 baud. A count is 4.5 V / gain / (2^23 - 1) (ADS1299 reference 4.5 V,
// default gain 24). Decodes a byte stream that may lose or garble bytes: a packet is accepted
// only with its header and a footer 33 bytes apart; anything else is skipped byte by byte up to
// the next header, and gaps in the sample numbers count as lost samples.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cardio {

class OpenBciDecoder {
 public:
  static constexpr std::size_t kPacketBytes = 33;
  static constexpr std::uint8_t kHeader = 0xA0;
  static constexpr double kSampleRateHz = 250;
  static constexpr double kReferenceV = 4.5;
  static constexpr double kDefaultGain = 24;

  struct Sample {
    std::uint8_t sampleNumber;
    std::array<double, 8> millivolts;  // channels 1..8
  };

  explicit OpenBciDecoder(double gain = kDefaultGain);

  // Appends the complete packets in `bytes` (with what was left over from earlier calls).
  void decode(const std::uint8_t* bytes, std::size_t n, std::vector<Sample>& out);
  // Forgets partial packets and the sample-number history (after a reconnect).
  void reset();

  std::uint64_t badBytes() const { return badBytes_; }
  std::uint64_t lostSamples() const { return lostSamples_; }
  static double countsToMillivolts(std::int32_t counts, double gain);
  // A 24-bit big-endian two's complement number.
  static std::int32_t int24(const std::uint8_t* b);

 private:
  static bool isFooter(std::uint8_t b) { return b >= 0xC0 && b <= 0xC6; }
  Sample unpack(const std::uint8_t* packet) const;

  double gain_;
  std::vector<std::uint8_t> pending_;
  int lastSampleNumber_ = -1;
  std::uint64_t badBytes_ = 0, lostSamples_ = 0;
};

}  // namespace cardio
