#include "ecg/UsbPacketDecoder.h"

#include "ecg/Crc16.h"

namespace cardio {
namespace {

std::uint16_t u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

}  // namespace

UsbPacketDecoder::Parse UsbPacketDecoder::parse(const std::uint8_t* p, std::size_t available,
                                                UsbEcgPacket& packet, std::size_t& length) const {
  if (available < 2) return Parse::NeedMore;
  if (p[0] != UsbEcgPacket::kMagic0 || p[1] != UsbEcgPacket::kMagic1) return Parse::Invalid;
  if (available < UsbEcgPacket::kHeaderBytes) return Parse::NeedMore;
  const std::size_t n = p[10];
  const std::uint8_t flags = p[3];
  const bool trigger = flags & UsbEcgPacket::kTriggerFlag;
  if (p[2] != UsbEcgPacket::kVersion || n > UsbEcgPacket::kMaxSamples || (flags & ~3) != 0 ||
      u16(p + 8) == 0 || (trigger && p[11] >= n))
    return Parse::Invalid;
  length = UsbEcgPacket::bytesFor(n);
  if (available < length) return Parse::NeedMore;
  if (crc16Ccitt(p, length - UsbEcgPacket::kCrcBytes) != u16(p + length - UsbEcgPacket::kCrcBytes))
    return Parse::Invalid;
  packet.sequence = static_cast<std::uint32_t>(p[4] | (p[5] << 8) | (p[6] << 16)) |
                    (static_cast<std::uint32_t>(p[7]) << 24);
  packet.sampleRateHz = u16(p + 8);
  packet.trigger = trigger;
  packet.triggerIndex = p[11];
  packet.leadsOff = flags & UsbEcgPacket::kLeadsOffFlag;
  packet.microvolts.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    packet.microvolts[i] = static_cast<std::int16_t>(u16(p + UsbEcgPacket::kHeaderBytes + 2 * i));
  return Parse::Packet;
}

bool UsbPacketDecoder::inOrder(std::uint32_t sequence) {
  if (haveSequence_) {
    const auto step = static_cast<std::int32_t>(sequence - lastSequence_);
    if (step <= 0 && step >= -kRestartWindow) {
      ++stalePackets_;
      return false;
    }
    if (step > 1) lostPackets_ += static_cast<std::uint64_t>(step - 1);
  }
  haveSequence_ = true;
  lastSequence_ = sequence;
  return true;
}

void UsbPacketDecoder::decode(const std::uint8_t* bytes, std::size_t n,
                              std::vector<UsbEcgPacket>& out) {
  pending_.insert(pending_.end(), bytes, bytes + n);
  std::size_t at = 0;
  while (at < pending_.size()) {
    UsbEcgPacket packet;
    std::size_t length = 0;
    const Parse result = parse(&pending_[at], pending_.size() - at, packet, length);
    if (result == Parse::NeedMore) break;
    if (result == Parse::Invalid) {
      ++corruptBytes_;
      ++at;
      continue;
    }
    ++packets_;
    if (inOrder(packet.sequence)) out.push_back(std::move(packet));
    at += length;
  }
  pending_.erase(pending_.begin(), pending_.begin() + at);
}

void UsbPacketDecoder::reset() {
  pending_.clear();
  haveSequence_ = false;
}

}  // namespace cardio
