#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "ecg/SyntheticEcg.h"
#include "io/ecg/EcgFile.h"
#include "io/ecg/OpenEcgSource.h"
#include "support/SourceWatch.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

using State = EcgSourceState;

const std::string kRecord208 = std::string(CARDIO4D_SAMPLE_DIR) + "/mitdb208/208.hea";

std::vector<EcgReading> playToEnd(EcgSource& source, std::vector<State>& states) {
  std::vector<EcgReading> out;
  source.start();
  EXPECT_TRUE(watchSource(source, out, states, [&] { return source.state() == State::Finished; }))
      << toString(source.state()) << " " << source.lastError();
  source.stop();
  return out;
}

// MIT-BIH 208 as fast as possible: all 108 000 samples of lead MLII, exactly as the reader
// gives them, one sample period apart on the source's clock.
TEST(EcgFileSource, MitBih208PlaysEverySample) {
  if (!std::filesystem::exists(kRecord208)) GTEST_SKIP() << "no " << kRecord208;
  const EcgSignal record = readEcgFile(kRecord208);
  auto source = openEcgSource("file:" + kRecord208 + ",speed=max");
  EXPECT_EQ(source->sampleRateHz(), 360);
  std::vector<State> states;
  const std::vector<EcgReading> out = playToEnd(*source, states);
  ASSERT_EQ(out.size(), record.millivolts.size());
  EXPECT_EQ(out.size(), 108000u);
  std::size_t wrong = 0;
  for (std::size_t n = 0; n < out.size(); ++n)
    if (out[n].millivolts != record.millivolts[n] ||
        std::abs(out[n].timeS - out[0].timeS - n / 360.0) > 1e-6)
      ++wrong;
  EXPECT_EQ(wrong, 0u);
  EXPECT_TRUE(source->trueRTimesS().empty());  // the record comes without annotations here
}

// A CSV in real time with a disconnect: the leads-off second is missing and stated, the rest
// arrives with the file's values, and the truth written with it is not invented.
TEST(EcgFileSource, CsvInRealTimeWithADisconnect) {
  TempDir dir("filesource");
  SyntheticEcgOptions options = SyntheticEcgOptions::parse("hr=90,duration=1.2,rate=250,seed=5");
  const EcgSignal signal = SyntheticEcg(options).generate();
  const std::string csv = dir.file("ecg.csv");
  writeEcgCsv(signal, csv);
  auto source = openEcgSource("file:" + csv + ",disconnect=0.4:0.4");
  std::vector<State> states;
  const std::vector<EcgReading> out = playToEnd(*source, states);
  ASSERT_EQ(out.size(), 200u);  // 300 samples less 0.4 s at 250 Hz
  const EcgSignal read = readEcgFile(csv);
  for (std::size_t i = 0; i < out.size(); ++i)
    EXPECT_EQ(out[i].millivolts, read.millivolts[i < 100 ? i : i + 100]);
  EXPECT_TRUE(
      inOrder(states, {State::Running, State::Disconnected, State::Running, State::Finished}));
  EXPECT_EQ(source->stats().reconnects, 1u);
}

TEST(EcgFileSource, ACsvWithoutTimesTakesItsRateFromTheSpec) {
  TempDir dir("filesource");
  const std::string csv = dir.file("values.csv");
  {
    std::ofstream out(csv);
    for (int i = 0; i < 40; ++i) out << i * 0.01 << "\n";
  }
  auto source = openEcgSource("file:" + csv + ",rate=200,speed=max");
  EXPECT_EQ(source->sampleRateHz(), 200);
  std::vector<State> states;
  const std::vector<EcgReading> out = playToEnd(*source, states);
  ASSERT_EQ(out.size(), 40u);
  EXPECT_NEAR(out[39].timeS - out[0].timeS, 39 / 200.0, 1e-9);
  EXPECT_DOUBLE_EQ(out[39].millivolts, 0.39);
  EXPECT_THROW(openEcgSource("file:" + csv + ",speed=max"), std::invalid_argument);
}

TEST(EcgFileSource, AMissingFileNamesTheFile) {
  try {
    openEcgSource("file:/nonexistent/rec.hea,speed=max");
    FAIL() << "opened a missing file";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rec.hea"), std::string::npos) << e.what();
  }
  EXPECT_THROW(openEcgSource("file:/tmp/x.csv,speed=fast"), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
