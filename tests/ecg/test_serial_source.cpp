#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "ecg/EcgSourceFactory.h"
#include "ecg/OpenBciDecoder.h"
#include "ecg/SerialEcgSource.h"
#include "ecg/SerialOptions.h"
#include "support/EcgByteStreams.h"
#include "support/PseudoTerminal.h"
#include "support/SourceWatch.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

using State = EcgSourceState;
using Clock = std::chrono::steady_clock;

// Calls write(k) for k = 0..count-1 at `rateHz`, paced to absolute deadlines like a device.
template <typename Write>
void writeAtRate(double rateHz, int count, Write write) {
  const auto start = Clock::now();
  for (int k = 0; k < count; ++k) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(k / rateHz)));
    write(k);
  }
}

// A Cyton at 250 Hz through a pty: the source starts it with 'b' and stops it with 's'; a lost
// byte costs one packet, counted as lost, garbage costs nothing but its bytes; every other
// sample arrives in order with its value, and the stamps never run backwards.
TEST(SerialEcgSource, OpenBciThroughAPseudoTerminal) {
  PseudoTerminal pty;
  auto source = EcgSourceFactory::create("serial:" + pty.slavePath() + ",format=openbci,channel=2");
  EXPECT_EQ(source->sampleRateHz(), 250);
  source->start();
  ASSERT_EQ(pty.readByte(5000), 'b') << "the source did not start the board";
  const std::vector<std::uint8_t> garbage = {0x00, 0xA0, 0xC0, 0x17, 0xA0};
  std::thread board([&] {
    writeAtRate(250, 300, [&](int k) {
      auto packet = openBciPacket(k & 0xFF, {0, k * 1000 - 150000, 0, 0, 0, 0, 0, 0});
      if (k == 150) packet.erase(packet.begin() + 20);  // a lost byte
      pty.write(packet);
      if (k == 100) pty.write(garbage);
    });
  });
  std::vector<EcgReading> out;
  std::vector<State> states;
  const bool all = watchSource(*source, out, states, [&] { return out.size() >= 299; });
  board.join();
  source->stop();
  ASSERT_TRUE(all) << out.size() << " samples; " << source->lastError();
  EXPECT_EQ(pty.readByte(1000), 's') << "the source did not stop the board";
  ASSERT_EQ(out.size(), 299u);
  int k = 0;
  for (const EcgReading& r : out) {
    if (k == 150) ++k;
    EXPECT_DOUBLE_EQ(r.millivolts, OpenBciDecoder::countsToMillivolts(k * 1000 - 150000, 24));
    ++k;
  }
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_GE(out[i].timeS, out[i - 1].timeS);
  const EcgSourceStats stats = source->stats();
  EXPECT_EQ(stats.lost, 1u);
  EXPECT_EQ(stats.badBytes, garbage.size() + 32);
  EXPECT_GE(source->delayS(), 0.0);
  EXPECT_TRUE(inOrder(states, {State::Running}));
}

// An AD8232-style board printing ADC values: the leads are off for the first 0.2 s ('!'), then
// values at 250 Hz with a garbage line and a lost newline (two values run together, both lost). The
// source states the lead-off, converts counts to mV and measures the rate from the arrivals (no
// time stamps in the format).
TEST(SerialEcgSource, TextLinesThroughAPseudoTerminal) {
  PseudoTerminal pty;
  const std::string spec = "serial:" + pty.slavePath() + ",format=text,scale=0.01,offset=2048";
  auto source = EcgSourceFactory::create(spec);
  EXPECT_EQ(source->sampleRateHz(), 0);  // unknown until measured
  source->start();
  const auto value = [](int k) {
    return 2048 + static_cast<int>(std::lround(500 * std::sin(k / 10.0)));
  };
  std::thread board([&] {
    writeAtRate(250, 375, [&](int k) {
      if (k < 50) {
        pty.write("!\r\n");
      } else {
        pty.write(std::to_string(value(k)) + (k == 300 ? "" : "\r\n"));
        if (k == 200) pty.write("#garbage\n");
      }
    });
  });
  std::vector<EcgReading> out;
  std::vector<State> states;
  const bool all = watchSource(*source, out, states, [&] { return out.size() >= 323; });
  board.join();
  source->stop();
  ASSERT_TRUE(all) << out.size() << " samples; " << source->lastError();
  ASSERT_EQ(out.size(), 323u);
  for (int i = 0; i < 323; ++i)
    EXPECT_NEAR(out[i].millivolts, (value(i < 250 ? i + 50 : i + 52) - 2048) * 0.01, 1e-12);
  EXPECT_TRUE(inOrder(states, {State::Disconnected, State::Running}));
  EXPECT_NE(source->lastError().find("leads off"), std::string::npos) << source->lastError();
  // "#garbage\n" and the 8 digits, '\r' and '\n' of the merged line (values have 4 digits).
  EXPECT_EQ(source->stats().badBytes, 9u + 10u);
  // 1.3 s of arrivals: the estimate is within a few scheduling delays of the true 250 Hz.
  EXPECT_NEAR(source->sampleRateHz(), 250, 250 * 0.05);
}

// The device vanishes (pty hung up, its path gone), the source says so and retries; a new device
// under the same path (as an adapter plugged back, or a udev symlink) is picked up; then silence
// reads as stalled.
TEST(SerialEcgSource, RecoversWhenTheDeviceComesBack) {
  TempDir dir("serial");
  const std::string path = dir.file("ttyECG");
  auto first = std::make_unique<PseudoTerminal>();
  std::filesystem::create_symlink(first->slavePath(), path);
  auto source = EcgSourceFactory::create("serial:" + path + ",format=text");
  source->start();
  std::vector<EcgReading> out;
  std::vector<State> states;
  writeAtRate(250, 50, [&](int) { first->write("1000\n"); });
  ASSERT_TRUE(watchSource(*source, out, states, [&] { return out.size() >= 50; }));

  first->closeMaster();
  std::filesystem::remove(path);
  ASSERT_TRUE(
      watchSource(*source, out, states, [&] { return source->state() == State::Disconnected; }));
  EXPECT_NE(source->lastError().find("went away"), std::string::npos) << source->lastError();
  ASSERT_TRUE(watchSource(*source, out, states, [&] {
    return source->lastError().find("No such file") != std::string::npos;
  })) << source->lastError();

  PseudoTerminal second;
  std::filesystem::create_symlink(second.slavePath(), path);
  writeAtRate(250, 50, [&](int) { second.write("3000\n"); });
  ASSERT_TRUE(watchSource(*source, out, states, [&] { return out.size() >= 100; }))
      << source->lastError();
  ASSERT_TRUE(watchSource(*source, out, states, [&] { return source->state() == State::Stalled; }));
  source->stop();
  EXPECT_EQ(out.size(), 100u);
  const SerialOptions defaults;
  EXPECT_DOUBLE_EQ(out[0].millivolts, (1000 - defaults.offsetCounts) * defaults.scaleMv);
  EXPECT_DOUBLE_EQ(out[99].millivolts, (3000 - defaults.offsetCounts) * defaults.scaleMv);
  EXPECT_EQ(source->stats().reconnects, 1u);
  EXPECT_TRUE(
      inOrder(states, {State::Running, State::Disconnected, State::Running, State::Stalled}));
}

// A Cyton that comes back is started again with 'b', and its sample numbers, restarted by the
// board, are not taken for lost samples.
TEST(SerialEcgSource, OpenBciIsRestartedAfterAReconnect) {
  TempDir dir("serial");
  const std::string path = dir.file("ttyCyton");
  auto first = std::make_unique<PseudoTerminal>();
  std::filesystem::create_symlink(first->slavePath(), path);
  auto source = EcgSourceFactory::create("serial:" + path);
  source->start();
  ASSERT_EQ(first->readByte(5000), 'b');
  std::vector<EcgReading> out;
  std::vector<State> states;
  writeAtRate(250, 20, [&](int k) { first->write(openBciPacket(k, {k, 0, 0, 0, 0, 0, 0, 0})); });
  ASSERT_TRUE(watchSource(*source, out, states, [&] { return out.size() >= 20; }));
  first->closeMaster();
  std::filesystem::remove(path);
  ASSERT_TRUE(
      watchSource(*source, out, states, [&] { return source->state() == State::Disconnected; }));

  PseudoTerminal second;
  std::filesystem::create_symlink(second.slavePath(), path);
  ASSERT_EQ(second.readByte(5000), 'b') << "not restarted after the reconnect";
  writeAtRate(250, 20, [&](int k) {
    second.write(openBciPacket(200 + k, {-k, 0, 0, 0, 0, 0, 0, 0}));
  });
  ASSERT_TRUE(watchSource(*source, out, states, [&] { return out.size() >= 40; }));
  source->stop();
  EXPECT_EQ(second.readByte(1000), 's');
  ASSERT_EQ(out.size(), 40u);
  EXPECT_DOUBLE_EQ(out[19].millivolts, OpenBciDecoder::countsToMillivolts(19, 24));
  EXPECT_DOUBLE_EQ(out[39].millivolts, OpenBciDecoder::countsToMillivolts(-19, 24));
  EXPECT_EQ(source->stats().lost, 0u);
  EXPECT_EQ(source->stats().reconnects, 1u);
}

TEST(SerialEcgSource, AMissingDeviceIsDisconnectedWithTheReason) {
  auto source = EcgSourceFactory::create("serial:/dev/ttyCardioNoSuchPort,format=text");
  source->start();
  std::vector<EcgReading> out;
  std::vector<State> states;
  ASSERT_TRUE(watchSource(*source, out, states, [&] { return !source->lastError().empty(); }));
  source->stop();
  EXPECT_EQ(source->state(), State::Disconnected);
  EXPECT_EQ(source->lastError(),
            "serial:/dev/ttyCardioNoSuchPort,format=text: cannot open /dev/ttyCardioNoSuchPort: "
            "No such file or directory; retrying");
}

// A pty has no modem status lines: the trigger format says so instead of waiting forever.
TEST(SerialTriggerSource, APortWithoutModemLinesFailsClearly) {
  PseudoTerminal pty;
  auto source = EcgSourceFactory::create("serial:" + pty.slavePath() + ",format=trigger,line=cts");
  source->start();
  std::vector<EcgReading> out;
  std::vector<State> states;
  ASSERT_TRUE(watchSource(*source, out, states, [&] { return source->state() == State::Failed; }));
  source->stop();
  const std::string error = source->lastError();
  EXPECT_NE(error.find(pty.slavePath() + " cannot report modem status lines"), std::string::npos)
      << error;
  EXPECT_NE(error.find("CTS"), std::string::npos) << error;
  EXPECT_TRUE(out.empty());
}

TEST(SerialPort, LatencyTimerIsUnknownForAPseudoTerminal) {
  PseudoTerminal pty;
  EXPECT_EQ(SerialPort::latencyTimerMs(pty.slavePath()), -1);
  EXPECT_EQ(SerialPort::latencyTimerMs("/dev/ttyCardioNoSuchPort"), -1);
}

}  // namespace
}  // namespace cardio
