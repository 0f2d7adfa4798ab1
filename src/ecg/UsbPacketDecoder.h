#pragma once
// Decodes a byte stream of UsbEcgPacket v1 packets. A packet is accepted when its magic,
// version, limits and CRC hold; otherwise one byte is skipped and the search for the next magic
// goes on (a corrupt or cut packet costs only itself). Sequence numbers put accepted packets in
// order: a jump forward counts the packets in between as lost; a packet at or behind the last
// delivered one (a duplicate, or one overtaken by a later packet) is dropped as stale, so the
// output never runs backwards; a jump back by more than kRestartWindow is a device restart and
// is followed.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ecg/UsbEcgPacket.h"

namespace cardio {

class UsbPacketDecoder {
 public:
  static constexpr std::int64_t kRestartWindow = 64;

  void decode(const std::uint8_t* bytes, std::size_t n, std::vector<UsbEcgPacket>& out);
  // Forgets partial packets and the sequence history (after a reconnect).
  void reset();

  std::uint64_t packets() const { return packets_; }
  std::uint64_t corruptBytes() const { return corruptBytes_; }
  std::uint64_t lostPackets() const { return lostPackets_; }
  std::uint64_t stalePackets() const { return stalePackets_; }

 private:
  enum class Parse { Packet, Invalid, NeedMore };
  Parse parse(const std::uint8_t* p, std::size_t available, UsbEcgPacket& packet,
              std::size_t& length) const;
  bool inOrder(std::uint32_t sequence);

  std::vector<std::uint8_t> pending_;
  bool haveSequence_ = false;
  std::uint32_t lastSequence_ = 0;
  std::uint64_t packets_ = 0, corruptBytes_ = 0, lostPackets_ = 0, stalePackets_ = 0;
};

}  // namespace cardio
