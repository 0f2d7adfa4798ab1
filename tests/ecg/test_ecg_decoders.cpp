#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ecg/Crc16.h"
#include "ecg/OpenBciDecoder.h"
#include "ecg/TextLineDecoder.h"
#include "ecg/UsbEcgPacket.h"
#include "ecg/UsbPacketDecoder.h"
#include "support/EcgByteStreams.h"

namespace cardio {
namespace {

using Bytes = std::vector<std::uint8_t>;

// ---- OpenBCI Cyton ----

TEST(OpenBciDecoder, ScaleIsTheAds1299LsbAtGain24) {
  // 4.5 V / 24 / (2^23 - 1) = 22.35 nV per count.
  EXPECT_NEAR(OpenBciDecoder::countsToMillivolts(1, 24), 4.5 / 24 / 8388607 * 1000, 1e-15);
  EXPECT_NEAR(OpenBciDecoder::countsToMillivolts(8388607, 24), 4500.0 / 24, 1e-9);
  const std::uint8_t minus1[3] = {0xFF, 0xFF, 0xFF}, most[3] = {0x80, 0x00, 0x00};
  EXPECT_EQ(OpenBciDecoder::int24(minus1), -1);
  EXPECT_EQ(OpenBciDecoder::int24(most), -8388608);
}

TEST(OpenBciDecoder, DecodesEveryChannelOfACleanStream) {
  Bytes stream;
  for (int n = 0; n < 300; ++n) {
    const auto packet = openBciPacket(n & 0xFF, {n * 100, -n, 0, 1, -1, 8388607, -8388608, 7});
    stream.insert(stream.end(), packet.begin(), packet.end());
  }
  OpenBciDecoder decoder;
  std::vector<OpenBciDecoder::Sample> out;
  // Fed in awkward pieces: packets split across calls must still come out whole.
  for (std::size_t at = 0; at < stream.size(); at += 7)
    decoder.decode(stream.data() + at, std::min<std::size_t>(7, stream.size() - at), out);
  ASSERT_EQ(out.size(), 300u);
  for (int n = 0; n < 300; ++n) {
    EXPECT_EQ(out[n].sampleNumber, n & 0xFF);
    EXPECT_DOUBLE_EQ(out[n].millivolts[0], OpenBciDecoder::countsToMillivolts(n * 100, 24));
    EXPECT_DOUBLE_EQ(out[n].millivolts[1], OpenBciDecoder::countsToMillivolts(-n, 24));
    EXPECT_DOUBLE_EQ(out[n].millivolts[6], OpenBciDecoder::countsToMillivolts(-8388608, 24));
  }
  EXPECT_EQ(decoder.badBytes(), 0u);
  EXPECT_EQ(decoder.lostSamples(), 0u);
}

TEST(OpenBciDecoder, ResynchronisesAfterLostAndGarbageBytes) {
  Bytes stream = {0x13, 0x37, 0xC0, 0xA0, 0x00};  // garbage, including a header and a footer
  std::size_t garbage = stream.size();
  for (int n = 0; n < 20; ++n) {
    auto packet = openBciPacket(n, {n, 0, 0, 0, 0, 0, 0, 0});
    if (n == 5) packet.erase(packet.begin() + 10);  // a lost byte: packet 5 cannot be trusted
    stream.insert(stream.end(), packet.begin(), packet.end());
    if (n == 12) {
      stream.insert(stream.end(), {0xA0, 0xA0, 0x55});  // garbage between packets
      garbage += 3;
    }
  }
  OpenBciDecoder decoder;
  std::vector<OpenBciDecoder::Sample> out;
  decoder.decode(stream.data(), stream.size(), out);
  ASSERT_EQ(out.size(), 19u);  // all but the damaged packet 5
  for (const auto& s : out) {
    EXPECT_NE(s.sampleNumber, 5);
    EXPECT_DOUBLE_EQ(s.millivolts[0], OpenBciDecoder::countsToMillivolts(s.sampleNumber, 24));
  }
  EXPECT_EQ(decoder.lostSamples(), 1u);
  EXPECT_EQ(decoder.badBytes(), garbage + 32);  // the garbage and what is left of packet 5
}

TEST(OpenBciDecoder, SampleNumberGapsWrapAt256) {
  Bytes stream;
  for (int n : {250, 251, 255, 3}) {
    const auto p = openBciPacket(n, {0, 0, 0, 0, 0, 0, 0, 0});
    stream.insert(stream.end(), p.begin(), p.end());
  }
  OpenBciDecoder decoder;
  std::vector<OpenBciDecoder::Sample> out;
  decoder.decode(stream.data(), stream.size(), out);
  EXPECT_EQ(out.size(), 4u);
  EXPECT_EQ(decoder.lostSamples(), 3u + 3u);  // 252..254, then 0..2
}

// ---- text lines ----

TEST(TextLineDecoder, ValuesLeadOffAndGarbage) {
  const std::string text =
      "512\r\n 600 \n\n!\nabc\n7000\n-12.5\n123456789012345678901234567890123\n42";
  TextLineDecoder decoder(4095);
  std::vector<TextLineDecoder::Item> out;
  decoder.decode(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), out);
  ASSERT_EQ(out.size(), 4u);  // 42 waits for its newline
  EXPECT_FALSE(out[0].leadOff);
  EXPECT_EQ(out[0].value, 512);
  EXPECT_EQ(out[1].value, 600);
  EXPECT_TRUE(out[2].leadOff);
  EXPECT_EQ(out[3].value, -12.5);
  // "abc\n" (4), "7000\n" out of range (5), the 33-character line and its newline (34).
  EXPECT_EQ(decoder.badBytes(), 4u + 5u + 34u);
  const std::string rest = "\n";
  decoder.decode(reinterpret_cast<const std::uint8_t*>(rest.data()), 1, out);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[4].value, 42);
}

TEST(TextLineDecoder, ALostNewlineRunsTwoValuesTogetherAndIsRejected) {
  const std::string text = "2048\n20492050\n2051\n";
  TextLineDecoder decoder(4095);
  std::vector<TextLineDecoder::Item> out;
  decoder.decode(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].value, 2048);
  EXPECT_EQ(out[1].value, 2051);
  EXPECT_EQ(decoder.badBytes(), 9u);
}

// ---- USB packets ----

TEST(Crc16, CcittFalseCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(crc16Ccitt(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0x29B1);
}

TEST(UsbEcgPacket, LayoutMatchesTheSpecification) {
  UsbEcgPacket p;
  p.sequence = 0x01020304;
  p.sampleRateHz = 500;
  p.trigger = true;
  p.triggerIndex = 1;
  p.microvolts = {-1, 1000};
  const Bytes b = p.encode();
  const Bytes head = {0x45, 0x43, 1, 1, 0x04, 0x03, 0x02, 0x01,
                      0xF4, 0x01, 2, 1, 0xFF, 0xFF, 0xE8, 0x03};
  ASSERT_EQ(b.size(), 18u);
  EXPECT_EQ(Bytes(b.begin(), b.begin() + 16), head);
  const std::uint16_t crc = crc16Ccitt(b.data(), 16);
  EXPECT_EQ(b[16], crc & 0xFF);
  EXPECT_EQ(b[17], crc >> 8);
  EXPECT_EQ(UsbEcgPacket::bytesFor(UsbEcgPacket::kMaxSamples), 64u);
  p.microvolts.assign(26, 0);
  EXPECT_THROW(p.encode(), std::invalid_argument);
}

TEST(UsbPacketDecoder, DecodesPacketsSplitAnywhere) {
  Bytes stream;
  for (std::uint32_t seq = 0; seq < 50; ++seq) {
    const Bytes b = usbPacket(seq, 10, seq % 7 == 0 ? 3 : -1).encode();
    stream.insert(stream.end(), b.begin(), b.end());
  }
  UsbPacketDecoder decoder;
  std::vector<UsbEcgPacket> out;
  for (std::size_t at = 0; at < stream.size(); at += 5)
    decoder.decode(stream.data() + at, std::min<std::size_t>(5, stream.size() - at), out);
  ASSERT_EQ(out.size(), 50u);
  for (std::uint32_t seq = 0; seq < 50; ++seq) {
    EXPECT_EQ(out[seq].sequence, seq);
    EXPECT_EQ(out[seq].trigger, seq % 7 == 0);
    EXPECT_EQ(out[seq].microvolts, usbPacket(seq, 10, -1).microvolts);
  }
  EXPECT_EQ(decoder.corruptBytes() + decoder.lostPackets() + decoder.stalePackets(), 0u);
}

TEST(UsbPacketDecoder, GapsDuplicatesCorruptionAndReordering) {
  // Sent: 0 1 2 [3 lost] 4 4(duplicate) 6 5(overtaken) 7(corrupt) 8, garbage between.
  Bytes stream;
  const auto add = [&](const Bytes& b) { stream.insert(stream.end(), b.begin(), b.end()); };
  for (std::uint32_t seq : {0u, 1u, 2u, 4u, 4u, 6u, 5u}) add(usbPacket(seq, 8, -1).encode());
  Bytes corrupt = usbPacket(7, 8, -1).encode();
  corrupt[14] ^= 0x10;  // one flipped sample bit: the CRC catches it
  add(corrupt);
  add({0x45, 0x45, 0x43, 0x09, 0x00});  // garbage, with a false magic
  add(usbPacket(8, 8, -1).encode());
  UsbPacketDecoder decoder;
  std::vector<UsbEcgPacket> out;
  decoder.decode(stream.data(), stream.size(), out);
  std::vector<std::uint32_t> sequences;
  for (const auto& p : out) sequences.push_back(p.sequence);
  EXPECT_EQ(sequences, (std::vector<std::uint32_t>{0, 1, 2, 4, 6, 8}));
  EXPECT_EQ(decoder.lostPackets(), 1u + 1u + 1u);  // 3, 5 (behind 6 when it came), 7
  EXPECT_EQ(decoder.stalePackets(), 2u);           // the duplicate 4 and the late 5
  EXPECT_GE(decoder.corruptBytes(), corrupt.size());
  EXPECT_EQ(decoder.packets(), 8u);  // accepted by CRC: all but the corrupt one
}

TEST(UsbPacketDecoder, FollowsADeviceRestartAndSequenceWrap) {
  Bytes stream;
  for (std::uint32_t seq : {0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u, 1000u, 0u, 1u}) {
    const Bytes b = usbPacket(seq, 2, -1).encode();
    stream.insert(stream.end(), b.begin(), b.end());
  }
  UsbPacketDecoder decoder;
  std::vector<UsbEcgPacket> out;
  decoder.decode(stream.data(), stream.size(), out);
  EXPECT_EQ(out.size(), 7u);  // the wrap is in order; 1000 -> 0 is a restart, not stale
  EXPECT_EQ(decoder.lostPackets(), 998u);
  EXPECT_EQ(decoder.stalePackets(), 0u);
}

TEST(UsbPacketDecoder, RandomGarbageNeverYieldsAPacket) {
  std::mt19937 random(7);
  Bytes noise(200000);
  for (auto& b : noise) b = static_cast<std::uint8_t>(random());
  UsbPacketDecoder decoder;
  std::vector<UsbEcgPacket> out;
  decoder.decode(noise.data(), noise.size(), out);
  EXPECT_TRUE(out.empty());
  OpenBciDecoder openBci;
  std::vector<OpenBciDecoder::Sample> samples;
  openBci.decode(noise.data(), noise.size(), samples);
  // Random bytes pass the header-and-footer test about once per 256 x 256 / 7 bytes: a few.
  EXPECT_LT(samples.size(), 100u);
}

}  // namespace
}  // namespace cardio
