// Both streaming R-peak detectors against the synthetic ECG's true R peaks (sinus at the ends
// of the rate range, PVCs, atrial fibrillation, noise with baseline sway): the targets
// Se, +P >= 99.5 % and median timing error <= 5 ms, and a bounded detection delay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ecg/BeatDetector.h"
#include "ecg/DetectionScore.h"
#include "ecg/SyntheticEcg.h"

using namespace cardio;

namespace {

EcgSignal generate(const std::string& source) {
  return SyntheticEcg(SyntheticEcgOptions::parse(source)).generate();
}

class DetectorOnSynthetic : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
};

TEST_P(DetectorOnSynthetic, FindsTheTrueBeatsOnTime) {
  const auto& [detectorName, source] = GetParam();
  const EcgSignal ecg = generate(source);
  const std::unique_ptr<BeatDetector> detector = makeBeatDetector(detectorName, ecg.sampleRateHz);
  const std::vector<DetectedBeat> beats = detectBeats(*detector, ecg);
  std::vector<double> times;
  for (const DetectedBeat& b : beats) {
    times.push_back(b.rTimeS);
    EXPECT_GE(b.delayS(), 0) << "a beat is decided after its R peak";
    // After the two learning seconds, a beat is decided within its R-R: no later than the
    // search-back at 166 % of the average R-R, and the trigger well before.
    if (b.rTimeS > 2.5) {
      EXPECT_LE(b.delayS(), detectorName == "paper" ? 0.2 : 0.45) << source << " R " << b.rTimeS;
    }
  }
  // The last half second holds beats not yet decided when the record ends.
  const DetectionScore s =
      DetectionScore::compare(ecg.rPeakTimesS, times, 0.15, -1e300, ecg.durationS() - 0.5);
  EXPECT_GE(s.sensitivity, 0.995) << detectorName << " " << source << " FN " << s.falseNegatives;
  EXPECT_GE(s.positivePredictivity, 0.995)
      << detectorName << " " << source << " FP " << s.falsePositives;
  EXPECT_LE(s.medianTimingErrorS, 0.005) << detectorName << " " << source;
  EXPECT_LE(s.maxTimingErrorS, 0.02) << detectorName << " " << source;
}

INSTANTIATE_TEST_SUITE_P(
    Synthetic, DetectorOnSynthetic,
    ::testing::Combine(::testing::Values("paper", "pan-tompkins"),
                       ::testing::Values("synthetic:hr=72,duration=60,rate=360",
                                         "synthetic:hr=40,duration=60,rate=360",
                                         "synthetic:hr=180,duration=40,rate=360",
                                         "synthetic:hr=72,pvc=0.15,duration=60,rate=360,seed=3",
                                         "synthetic:hr=90,af=1,duration=60,rate=360,seed=4",
                                         "synthetic:hr=72,noise=0.1,wander=0.3,duration=60,"
                                         "rate=360,seed=5",
                                         "synthetic:hr=60,stephr=90,stepat=20,duration=40,"
                                         "rate=500,seed=6")));

TEST(BeatDetector, BothDetectorsMissNothingAfterAnArtefactLiftsTheLevels) {
  // A 4 mV, 0.4 s artefact, then beats: the paper's xi forgets it after its 2 s window, Pan-
  // Tompkins's signal level is halved when the search-back finds nothing.
  EcgSignal ecg = generate("synthetic:hr=72,duration=40,rate=360,seed=8");
  const std::size_t from = static_cast<std::size_t>(10 * ecg.sampleRateHz);
  for (std::size_t n = from; n < from + 144; ++n) ecg.millivolts[n] += 4.0;
  for (const char* name : {"paper", "pan-tompkins"}) {
    const auto detector = makeBeatDetector(name, ecg.sampleRateHz);
    std::vector<double> times;
    for (const DetectedBeat& b : detectBeats(*detector, ecg)) times.push_back(b.rTimeS);
    // Beats from 14 s on are all found again.
    const DetectionScore s = DetectionScore::compare(ecg.rPeakTimesS, times, 0.15, 14.0, 39.5);
    EXPECT_EQ(s.falseNegatives, 0u) << name;
    EXPECT_EQ(s.falsePositives, 0u) << name;
  }
}

TEST(BeatDetector, FlatSignalGivesNoBeatsAndBadInputIsRefused) {
  for (const char* name : {"paper", "pan-tompkins"}) {
    const auto detector = makeBeatDetector(name, 250);
    std::vector<DetectedBeat> beats;
    for (int n = 0; n < 2500; ++n) detector->push(n / 250.0, 0.1, beats);
    EXPECT_TRUE(beats.empty()) << name;
    EXPECT_EQ(detector->name(), name);
  }
  EXPECT_THROW(makeBeatDetector("hamilton", 250), std::invalid_argument);
  EXPECT_THROW(makeBeatDetector("pan-tompkins", 20), std::invalid_argument);
  EXPECT_THROW(makeBeatDetector("paper", 0), std::invalid_argument);
}

}  // namespace
