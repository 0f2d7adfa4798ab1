#include "ecg/OpenBciDecoder.h"

#include <algorithm>
#include <stdexcept>

namespace cardio {

OpenBciDecoder::OpenBciDecoder(double gain) : gain_(gain) {
  if (!(gain > 0)) throw std::invalid_argument("OpenBCI: gain must be positive");
}

std::int32_t OpenBciDecoder::int24(const std::uint8_t* b) {
  const std::int32_t v = (b[0] << 16) | (b[1] << 8) | b[2];
  return (v & 0x800000) ? v - 0x1000000 : v;
}

double OpenBciDecoder::countsToMillivolts(std::int32_t counts, double gain) {
  return counts * (kReferenceV / gain / ((1 << 23) - 1)) * 1000.0;
}

OpenBciDecoder::Sample OpenBciDecoder::unpack(const std::uint8_t* packet) const {
  Sample s{packet[1], {}};
  for (int c = 0; c < 8; ++c)
    s.millivolts[c] = countsToMillivolts(int24(packet + 2 + 3 * c), gain_);
  return s;
}

void OpenBciDecoder::decode(const std::uint8_t* bytes, std::size_t n, std::vector<Sample>& out) {
  pending_.insert(pending_.end(), bytes, bytes + n);
  std::size_t at = 0;
  while (pending_.size() - at >= kPacketBytes) {
    if (pending_[at] != kHeader || !isFooter(pending_[at + kPacketBytes - 1])) {
      // Not a packet here: skip to the next header (a lost byte shifted the frame).
      const auto next = std::find(pending_.begin() + at + 1, pending_.end(), kHeader);
      const std::size_t skip = (next - pending_.begin()) - at;
      badBytes_ += skip;
      at += skip;
      continue;
    }
    const Sample s = unpack(&pending_[at]);
    if (lastSampleNumber_ >= 0) lostSamples_ += (s.sampleNumber - lastSampleNumber_ - 1) & 0xFF;
    lastSampleNumber_ = s.sampleNumber;
    out.push_back(s);
    at += kPacketBytes;
  }
  pending_.erase(pending_.begin(), pending_.begin() + at);
}

void OpenBciDecoder::reset() {
  pending_.clear();
  lastSampleNumber_ = -1;
}

}  // namespace cardio
