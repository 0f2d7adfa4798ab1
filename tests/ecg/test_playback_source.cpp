#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "ecg/EcgSourceFactory.h"
#include "ecg/PlaybackEcgSource.h"
#include "ecg/SyntheticEcg.h"
#include "support/SourceWatch.h"

namespace cardio {
namespace {

using State = EcgSourceState;

std::vector<EcgReading> playToEnd(EcgSource& source, std::vector<State>& states) {
  std::vector<EcgReading> out;
  source.start();
  EXPECT_TRUE(watchSource(source, out, states, [&] { return source.state() == State::Finished; }))
      << source.name() << " did not finish: " << toString(source.state());
  source.stop();
  return out;
}

// As fast as possible, through a queue smaller than the signal: every sample of the generated
// signal arrives once, in order, stamped one sample period apart, with the true R peaks on the
// same clock.
TEST(PlaybackEcgSource, SyntheticAsFastAsPossibleDeliversTheWholeSignal) {
  const std::string spec = "synthetic:hr=80,duration=160,seed=4,pvc=0.1,speed=max";
  auto source = EcgSourceFactory::create(spec);
  SyntheticEcgOptions options = SyntheticEcgOptions::parse("hr=80,duration=160,seed=4,pvc=0.1");
  const EcgSignal truth = SyntheticEcg(options).generate();
  ASSERT_GT(truth.millivolts.size(), source->queue().capacity());  // the consumer must keep up
  EXPECT_EQ(source->sampleRateHz(), truth.sampleRateHz);
  EXPECT_EQ(source->state(), State::Idle);
  EXPECT_TRUE(source->trueRTimesS().empty());  // no clock before start

  std::vector<State> states;
  const std::vector<EcgReading> out = playToEnd(*source, states);
  ASSERT_EQ(out.size(), truth.millivolts.size());
  const std::vector<double> rTimes = source->trueRTimesS();
  ASSERT_EQ(rTimes.size(), truth.rPeakTimesS.size());
  const double start = rTimes[0] - truth.rPeakTimesS[0];
  std::size_t wrong = 0;
  for (std::size_t n = 0; n < out.size(); ++n)
    if (out[n].millivolts != truth.millivolts[n] ||
        std::abs(out[n].timeS - (start + n / truth.sampleRateHz)) > 1e-9)
      ++wrong;
  EXPECT_EQ(wrong, 0u);
  for (std::size_t i = 0; i < rTimes.size(); ++i)
    EXPECT_NEAR(rTimes[i] - start, truth.rPeakTimesS[i], 1e-9);
  EXPECT_EQ(source->stats().overflowed, 0u);
  EXPECT_EQ(source->stats().samples, out.size());
  EXPECT_TRUE(std::isnan(source->delayS()));  // simulated time: nothing to measure
  EXPECT_EQ(states.back(), State::Finished);  // running too briefly to be seen for sure
}

// Dropout and disconnect remove their samples and are stated; a noise burst adds about 1 mV RMS
// and leaves everything else untouched.
TEST(PlaybackEcgSource, InjectedFaultsAreStatedAndRecovered) {
  const std::string model = "hr=70,duration=12,seed=9";
  auto source = EcgSourceFactory::create(
      "synthetic:" + model + ",speed=max,dropout=2:1.5,burst=5:1,disconnect=8:1;10:0.5");
  const EcgSignal truth = SyntheticEcg(SyntheticEcgOptions::parse(model)).generate();
  std::vector<State> states;
  const std::vector<EcgReading> out = playToEnd(*source, states);
  const double start = source->trueRTimesS()[0] - truth.rPeakTimesS[0];

  std::size_t next = 0, missingOutside = 0, changedOutside = 0, burstSamples = 0;
  double burstSquares = 0;
  for (std::size_t n = 0; n < truth.millivolts.size(); ++n) {
    const double t = truth.timeOf(n);
    const bool removed = (t >= 2 && t < 3.5) || (t >= 8 && t < 9) || (t >= 10 && t < 10.5);
    const bool hit = next < out.size() && std::abs(out[next].timeS - start - t) < 1e-9;
    if (removed) {
      EXPECT_FALSE(hit) << "a sample at " << t << " s came through a fault";
      continue;
    }
    if (!hit) {
      ++missingOutside;
      continue;
    }
    const double difference = out[next++].millivolts - truth.millivolts[n];
    if (t >= 5 && t < 6) {
      burstSquares += difference * difference;
      ++burstSamples;
    } else if (difference != 0) {
      ++changedOutside;
    }
  }
  EXPECT_EQ(missingOutside, 0u);
  EXPECT_EQ(changedOutside, 0u);
  EXPECT_EQ(next, out.size());
  ASSERT_EQ(burstSamples, 500u);
  EXPECT_NEAR(std::sqrt(burstSquares / burstSamples), EcgFaultPlan::kBurstRmsMv, 0.1);
  EXPECT_EQ(source->stats().reconnects, 2u);
  EXPECT_NE(source->lastError().find("injected fault: leads off at 10"), std::string::npos)
      << source->lastError();
}

// In real time the states are seen as they happen: stalled during a dropout (after 0.25 s of
// silence), disconnected while the leads are off, running again after each, then finished.
TEST(PlaybackEcgSource, RealTimeStatesFollowTheFaults) {
  auto source = EcgSourceFactory::create(
      "synthetic:hr=72,duration=1.6,seed=2,dropout=0.2:0.5,disconnect=1:0.3");
  std::vector<State> states;
  const double before = EcgSource::nowS();
  const std::vector<EcgReading> out = playToEnd(*source, states);
  const double after = EcgSource::nowS();
  EXPECT_TRUE(inOrder(states, {State::Running, State::Stalled, State::Running, State::Disconnected,
                               State::Running, State::Finished}));
  // 1.6 s at 500 Hz less 0.8 s of faults, stamped on the real clock within the run.
  EXPECT_EQ(out.size(), 400u);
  EXPECT_GE(out.front().timeS, before);
  EXPECT_LE(out.back().timeS, after);
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_GT(out[i].timeS, out[i - 1].timeS);
  EXPECT_GE(source->delayS(), 0.0);
  EXPECT_EQ(source->stats().reconnects, 1u);
}

TEST(EcgSourceFactory, BadSpecsNameTheSpecAndTheProblem) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "unknown kind ''"},
      {"webcam:0", "unknown kind 'webcam'"},
      {"synthetic:hr=500", "hr must be between 20 and 250"},
      {"synthetic:speed=2", "speed must be 1 (real time) or max"},
      {"synthetic:colour=red", "unknown key 'colour'"},
      {"synthetic:dropout=5", "dropout expects START:DURATION"},
      {"synthetic:burst=1:-2", "burst expects START:DURATION"},
      {"file:", "no file path"},
      {"file:/tmp/x.hea", "need a reader"},
      {"serial:", "no device"},
      {"serial:/dev/ttyUSB0,format=midi", "format must be openbci, text or trigger"},
      {"serial:/dev/ttyUSB0,channel=9", "channel must be 1..8"},
      {"serial:/dev/ttyUSB0,baud=fast", "baud expects a number"},
      {"serial:/dev/ttyUSB0,line=rts", "line must be dcd or cts"},
      {"usb:1d50", "expected usb:VID:PID"},
      {"usb:xyz:6019", "expected usb:VID:PID"},
      {"usb:1d50:60190", "expected usb:VID:PID"},
      {"usb:1d50:6019,timeout=0", "timeout must be 1..10000"},
  };
  for (const auto& [spec, problem] : cases) {
    try {
      EcgSourceFactory::create(spec);
      ADD_FAILURE() << "accepted '" << spec << "'";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("'" + spec + "'"), std::string::npos) << message;
      EXPECT_NE(message.find(problem), std::string::npos) << message;
    }
  }
}

TEST(EcgSourceFactory, SyntheticDefaultsToAFiveMinuteSignal) {
  auto source = EcgSourceFactory::create("synthetic:hr=60,seed=1,speed=max");
  const auto& playback = dynamic_cast<const PlaybackEcgSource&>(*source);
  EXPECT_DOUBLE_EQ(playback.signal().durationS(), EcgSourceFactory::kSyntheticDurationS);
  EXPECT_EQ(source->name(), "synthetic:hr=60,seed=1,speed=max");
}

}  // namespace
}  // namespace cardio
