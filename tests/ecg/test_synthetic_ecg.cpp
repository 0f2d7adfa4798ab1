#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <stdexcept>

#include "ecg/SyntheticEcg.h"

using namespace cardio;

namespace {

EcgSignal generate(const std::string& source) {
  return SyntheticEcg(SyntheticEcgOptions::parse(source)).generate();
}

std::vector<double> intervals(const std::vector<double>& times) {
  std::vector<double> rr;
  for (std::size_t i = 1; i < times.size(); ++i) rr.push_back(times[i] - times[i - 1]);
  return rr;
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// A detector that knows nothing of the model: the largest sample of each run above 60 % of
// the signal's maximum.
std::vector<std::size_t> simpleDetector(const std::vector<double>& mv) {
  const double threshold = 0.6 * *std::max_element(mv.begin(), mv.end());
  std::vector<std::size_t> peaks;
  for (std::size_t i = 0; i < mv.size();) {
    if (mv[i] <= threshold) {
      ++i;
      continue;
    }
    std::size_t best = i;
    for (; i < mv.size() && mv[i] > threshold; ++i)
      if (mv[i] > mv[best]) best = i;
    peaks.push_back(best);
  }
  return peaks;
}

// Power of the RR series (sampled at the beats) in [f0, f1] Hz, by a direct Fourier sum.
double bandPower(const std::vector<double>& beatTimes, double f0, double f1) {
  const std::vector<double> rr = intervals(beatTimes);
  const double m = mean(rr);
  double power = 0;
  for (double f = f0; f <= f1; f += 0.002) {
    std::complex<double> sum;
    for (std::size_t i = 0; i < rr.size(); ++i)
      sum += (rr[i] - m) * std::polar(1.0, -2 * M_PI * f * beatTimes[i + 1]);
    power += std::norm(sum);
  }
  return power;
}

}  // namespace

TEST(SyntheticEcg, HeartRateMatchesRequestByTruthAndBySimpleDetector) {
  for (const double hr : {60.0, 72.0, 120.0}) {
    const EcgSignal s = generate("hr=" + std::to_string(hr) + ",hrstd=0,duration=60");
    ASSERT_NO_THROW(s.validate());
    const double truthHr = 60.0 / mean(intervals(s.rPeakTimesS));
    EXPECT_NEAR(truthHr, hr, 0.01 * hr) << "hr " << hr;
    EXPECT_NEAR(s.rPeakTimesS.size(), hr, 2) << "one minute holds about hr beats";

    const std::vector<std::size_t> detected = simpleDetector(s.millivolts);
    std::vector<double> detectedTimes;
    for (std::size_t i : detected) detectedTimes.push_back(s.timeOf(i));
    EXPECT_NEAR(60.0 / mean(intervals(detectedTimes)), hr, 0.01 * hr) << "hr " << hr;
    // The detector also sees the beats at the edges that the truth leaves out (QRS cut off).
    EXPECT_LE(detected.size() - s.rPeakTimesS.size(), 2u);
  }
}

TEST(SyntheticEcg, RPeakTimesAreTheSignalsMaximaWithinOneSample) {
  for (const char* source : {"duration=60", "duration=60,hr=100,hrstd=4,noise=0,pvc=0.15",
                             "duration=30,rate=250,hr=50,wander=0.3"}) {
    const EcgSignal s = generate(source);
    ASSERT_GT(s.rPeakTimesS.size(), 20u) << source;
    const auto window = static_cast<long>(0.1 * s.sampleRateHz);  // shorter than any R-R
    for (const double t : s.rPeakTimesS) {
      const double at = t * s.sampleRateHz;
      ASSERT_NEAR(at, std::round(at), 1e-6) << "truth lies on a sample";
      const long i = std::lround(at);
      const long lo = std::max(0L, i - window);
      const long hi = std::min<long>(s.millivolts.size() - 1, i + window);
      const long peak = std::max_element(s.millivolts.begin() + lo, s.millivolts.begin() + hi + 1) -
                        s.millivolts.begin();
      EXPECT_LE(std::abs(peak - i), 1) << source << " at " << t << " s";
    }
  }
}

TEST(SyntheticEcg, NormalRPeaksHaveTheRequestedAmplitude) {
  for (const double amplitude : {1.0, 1.5}) {
    const EcgSignal s =
        generate("duration=20,noise=0,wander=0,amplitude=" + std::to_string(amplitude));
    std::vector<double> heights;
    for (const double t : s.rPeakTimesS)
      heights.push_back(s.millivolts[std::lround(t * s.sampleRateHz)]);
    EXPECT_NEAR(median(heights), amplitude, 0.02 * amplitude);
    const auto [lo, hi] = std::minmax_element(s.millivolts.begin(), s.millivolts.end());
    EXPECT_LT(*hi, 1.05 * amplitude);
    EXPECT_GT(*lo, -0.5 * amplitude) << "Q and S dips are smaller than R";
  }
}

TEST(SyntheticEcg, SameSeedSameSignalOtherSeedOtherSignal) {
  const EcgSignal a = generate("duration=20,pvc=0.2,seed=7");
  const EcgSignal b = generate("duration=20,pvc=0.2,seed=7");
  const EcgSignal c = generate("duration=20,pvc=0.2,seed=8");
  EXPECT_EQ(a.millivolts, b.millivolts);
  EXPECT_EQ(a.rPeakTimesS, b.rPeakTimesS);
  EXPECT_EQ(a.rPeakIsPvc, b.rPeakIsPvc);
  EXPECT_NE(a.millivolts, c.millivolts);
  EXPECT_NE(a.rPeakTimesS, c.rPeakTimesS);
}

TEST(SyntheticEcg, PvcsArePrematureWithCompensatoryPause) {
  const EcgSignal s = generate("duration=180,pvc=0.1,hrstd=0");
  ASSERT_EQ(s.rPeakIsPvc.size(), s.rPeakTimesS.size());
  const std::vector<double> rr = intervals(s.rPeakTimesS);
  const double sinus = median(rr);
  int premature = 0, flagged = 0;
  for (std::size_t i = 0; i < rr.size(); ++i) {
    if (rr[i] >= 0.8 * sinus) continue;
    ++premature;
    EXPECT_TRUE(s.rPeakIsPvc[i + 1]) << "premature beat " << i + 1 << " is flagged";
    // Full compensatory pause: the PVC's neighbours are two sinus R-R apart.
    if (i + 1 < rr.size()) {
      EXPECT_NEAR(rr[i] + rr[i + 1], 2 * sinus, 2 / s.sampleRateHz);
    }
  }
  for (bool pvc : s.rPeakIsPvc) flagged += pvc;
  EXPECT_EQ(premature, flagged);
  const double fraction = static_cast<double>(flagged) / s.rPeakTimesS.size();
  EXPECT_GT(fraction, 0.05);
  EXPECT_LT(fraction, 0.15);

  const EcgSignal none = generate("duration=180,pvc=0");
  const std::vector<double> rr0 = intervals(none.rPeakTimesS);
  const double sinus0 = median(rr0);
  EXPECT_EQ(std::count_if(rr0.begin(), rr0.end(), [&](double r) { return r < 0.8 * sinus0; }), 0);
}

TEST(SyntheticEcg, PvcQrsIsWiderWithoutPWave) {
  const EcgSignal s = generate("duration=60,pvc=0.2,noise=0,wander=0,hrstd=0");
  // Width of the R wave at half its height, and the P-wave bump 120..220 ms before R.
  auto widthAtHalf = [&](std::size_t i) {
    const double half = s.millivolts[i] / 2;
    std::size_t lo = i, hi = i;
    while (lo > 0 && s.millivolts[lo] > half) --lo;
    while (hi + 1 < s.millivolts.size() && s.millivolts[hi] > half) ++hi;
    return static_cast<double>(hi - lo);
  };
  auto pWave = [&](std::size_t i) {
    const auto from = i - static_cast<std::size_t>(0.22 * s.sampleRateHz);
    const auto to = i - static_cast<std::size_t>(0.12 * s.sampleRateHz);
    return *std::max_element(s.millivolts.begin() + from, s.millivolts.begin() + to);
  };
  std::vector<double> normalWidth, pvcWidth, normalP, pvcP;
  for (std::size_t k = 1; k < s.rPeakTimesS.size(); ++k) {
    const auto i = static_cast<std::size_t>(std::lround(s.rPeakTimesS[k] * s.sampleRateHz));
    (s.rPeakIsPvc[k] ? pvcWidth : normalWidth).push_back(widthAtHalf(i));
    (s.rPeakIsPvc[k] ? pvcP : normalP).push_back(pWave(i));
  }
  ASSERT_GT(pvcWidth.size(), 3u);
  EXPECT_GT(median(pvcWidth), 1.5 * median(normalWidth));
  EXPECT_GT(median(normalP), 0.1) << "a normal beat has a P wave";
  EXPECT_LT(median(pvcP), 0.5 * median(normalP)) << "a PVC has none";
}

TEST(SyntheticEcg, HeartRateVariabilityFollowsStdAndLfHf) {
  const double hr = 72, hrStd = 3;
  const EcgSignal s = generate("duration=300,hrstd=3,lfhf=4,seed=3");
  const std::vector<double> rr = intervals(s.rPeakTimesS);
  const double m = mean(rr);
  double var = 0;
  for (double r : rr) var += (r - m) * (r - m) / rr.size();
  EXPECT_NEAR(std::sqrt(var), 60 * hrStd / (hr * hr), 0.25 * 60 * hrStd / (hr * hr));
  EXPECT_GT(bandPower(s.rPeakTimesS, 0.07, 0.13), 2 * bandPower(s.rPeakTimesS, 0.22, 0.28))
      << "lfhf=4: Mayer waves dominate";
  const EcgSignal hf = generate("duration=300,hrstd=3,lfhf=0.25,seed=3");
  EXPECT_LT(bandPower(hf.rPeakTimesS, 0.07, 0.13), 0.5 * bandPower(hf.rPeakTimesS, 0.22, 0.28))
      << "lfhf=0.25: respiratory sinus arrhythmia dominates";
}

TEST(SyntheticEcg, WanderAndNoiseHaveTheRequestedSize) {
  const EcgSignal clean = generate("duration=40,noise=0,wander=0");
  const EcgSignal wander = generate("duration=40,noise=0,wander=0.2");
  const EcgSignal noisy = generate("duration=40,noise=0.05,wander=0");
  double maxWander = 0, noiseVar = 0;
  int signChanges = 0;
  for (std::size_t i = 0; i < clean.millivolts.size(); ++i) {
    const double w = wander.millivolts[i] - clean.millivolts[i];
    maxWander = std::max(maxWander, std::abs(w));
    if (i > 0 && (w > 0) != (wander.millivolts[i - 1] - clean.millivolts[i - 1] > 0)) ++signChanges;
    const double n = noisy.millivolts[i] - clean.millivolts[i];
    noiseVar += n * n / clean.millivolts.size();
  }
  EXPECT_NEAR(maxWander, 0.2, 0.002);
  EXPECT_NEAR(signChanges, 2 * 0.25 * 40, 1) << "sways at the respiratory 0.25 Hz";
  EXPECT_NEAR(std::sqrt(noiseVar), 0.05, 0.0025);
}

TEST(SyntheticEcg, ParsesTheSourceTextAndItsCanonicalForm) {
  const SyntheticEcgOptions o = SyntheticEcgOptions::parse(
      "synthetic:hr=65,hrstd=2,lfhf=1.5,rate=360,duration=12,noise=0,wander=0.1,pvc=0.05,"
      "amplitude=1.4,seed=9");
  EXPECT_EQ(o.hr, 65);
  EXPECT_EQ(o.hrStd, 2);
  EXPECT_EQ(o.lfhf, 1.5);
  EXPECT_EQ(o.rate, 360);
  EXPECT_EQ(o.duration, 12);
  EXPECT_EQ(o.noise, 0);
  EXPECT_EQ(o.wander, 0.1);
  EXPECT_EQ(o.pvc, 0.05);
  EXPECT_EQ(o.amplitude, 1.4);
  EXPECT_EQ(o.seed, 9u);
  const SyntheticEcgOptions back = SyntheticEcgOptions::parse(o.toSource());
  EXPECT_EQ(back.toSource(), o.toSource());
  const EcgSignal s = SyntheticEcg(o).generate();
  EXPECT_EQ(s.millivolts.size(), 12u * 360u);
  EXPECT_EQ(s.sampleRateHz, 360);
  EXPECT_EQ(s.source, o.toSource());
  const SyntheticEcgOptions defaults = SyntheticEcgOptions::parse("synthetic:");
  EXPECT_EQ(defaults.hr, 72);
  EXPECT_EQ(defaults.rate, 500);
}

TEST(SyntheticEcg, RefusesBadOptionsNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad{{"bpm=72", "bpm"},
                                                             {"hr=fast", "hr"},
                                                             {"hr=5", "hr"},
                                                             {"hr=nan", "hr"},
                                                             {"hrstd=-1", "hrstd"},
                                                             {"hrstd=20", "hrstd"},
                                                             {"lfhf=-0.5", "lfhf"},
                                                             {"rate=0", "rate"},
                                                             {"rate=-500", "rate"},
                                                             {"duration=0", "duration"},
                                                             {"duration=1e9", "duration"},
                                                             {"noise=-1", "noise"},
                                                             {"wander=x", "wander"},
                                                             {"pvc=0.9", "pvc"},
                                                             {"pvc=-0.1", "pvc"},
                                                             {"amplitude=0", "amplitude"},
                                                             {"seed=-3", "seed"},
                                                             {"seed=1.5", "seed"},
                                                             {"hr=72,hr=80", "hr"},
                                                             {"hr", "hr"}};
  for (const auto& [text, key] : bad) {
    try {
      SyntheticEcgOptions::parse("synthetic:" + text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  SyntheticEcgOptions o;
  o.rate = 10;
  EXPECT_THROW(SyntheticEcg{o}, std::invalid_argument);
}

TEST(SyntheticEcg, AtrialFibrillationHasIrregularRrAboveTheFloorAndNoPWave) {
  const EcgSignal af = generate("hr=90,af=1,duration=300,rate=250,noise=0,wander=0,seed=3");
  const std::vector<double> rr = intervals(af.rPeakTimesS);
  const double m = mean(rr);
  double var = 0;
  for (double v : rr) var += (v - m) * (v - m);
  const double cv = std::sqrt(var / rr.size()) / m;
  EXPECT_NEAR(cv, 0.2, 0.03) << "MIT-BIH AF episodes: 15-32 %";
  EXPECT_NEAR(m, 60.0 / 90, 0.03);
  EXPECT_GE(*std::min_element(rr.begin(), rr.end()), 0.3 - 1.0 / 250);
  // Consecutive intervals are independent (sinus: strongly correlated).
  double lag1 = 0;
  for (std::size_t i = 1; i < rr.size(); ++i) lag1 += (rr[i] - m) * (rr[i - 1] - m);
  EXPECT_LT(std::abs(lag1 / (rr.size() - 1) / var * rr.size()), 0.2);
  // No P wave: the 250-50 ms before each R (the P wave in sinus) stays near the baseline;
  // only beats after a long R-R, whose window the previous T wave does not reach.
  const EcgSignal sinus = generate("hr=60,duration=300,rate=250,noise=0,wander=0,seed=3");
  const auto pWave = [](const EcgSignal& s) {
    double top = 0;
    for (std::size_t i = 1; i < s.rPeakTimesS.size(); ++i) {
      const double r = s.rPeakTimesS[i];
      if (r - s.rPeakTimesS[i - 1] < 0.8) continue;
      for (double t = r - 0.25; t < r - 0.05; t += 1.0 / 250)
        top = std::max(top, s.millivolts[static_cast<std::size_t>(t * 250)]);
    }
    return top;
  };
  EXPECT_GT(pWave(sinus), 0.05);
  EXPECT_LT(pWave(af), 0.5 * pWave(sinus));
}

TEST(SyntheticEcg, RateStepChangesTheMeanRateAtItsTime) {
  const EcgSignal s = generate("hr=60,stephr=90,stepat=30,hrstd=0,duration=60,rate=250");
  std::vector<double> before, after;
  for (std::size_t i = 1; i < s.rPeakTimesS.size(); ++i)
    (s.rPeakTimesS[i - 1] < 30 ? before : after).push_back(s.rPeakTimesS[i] - s.rPeakTimesS[i - 1]);
  EXPECT_NEAR(mean(before), 1.0, 0.01);
  EXPECT_NEAR(mean(after), 60.0 / 90, 0.01);
  // The heart-rate spread stays: sd(RR) = 60 sd(HR) / HR^2, a quarter at twice the rate.
  const EcgSignal hrv = generate("hr=60,stephr=120,stepat=150,hrstd=2,duration=300,rate=250");
  std::vector<double> slow, fast;
  for (std::size_t i = 1; i < hrv.rPeakTimesS.size(); ++i)
    (hrv.rPeakTimesS[i - 1] < 150 ? slow : fast)
        .push_back(hrv.rPeakTimesS[i] - hrv.rPeakTimesS[i - 1]);
  const auto sd = [](const std::vector<double>& v) {
    const double m = mean(v);
    double var = 0;
    for (std::size_t i = 2; i < v.size(); ++i) var += (v[i] - m) * (v[i] - m);
    return std::sqrt(var / (v.size() - 2));
  };
  EXPECT_NEAR(sd(fast) / sd(slow), 0.25, 0.1);
  const SyntheticEcgOptions o = SyntheticEcgOptions::parse("hr=60,stephr=90,stepat=30,af=1");
  EXPECT_EQ(SyntheticEcgOptions::parse(o.toSource()).toSource(), o.toSource());
  EXPECT_TRUE(SyntheticEcgOptions::parse(o.toSource()).af);
  EXPECT_THROW(SyntheticEcgOptions::parse("af=2"), std::invalid_argument);
  EXPECT_THROW(SyntheticEcgOptions::parse("stephr=5"), std::invalid_argument);
  EXPECT_THROW(SyntheticEcgOptions::parse("stephr=90,stepat=100,duration=30"),
               std::invalid_argument);
}
