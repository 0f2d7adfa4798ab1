// LiveGating against a live synthetic source playing in real time on its own thread (real
// clock, real queue): the detected rate and the shown cardiac time against the source's true
// R peaks, the free run when the signal drops out (from where the display was, at the last
// rate) and the return to gating. Each run lasts a few seconds of real time.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ecg/EcgSourceFactory.h"
#include "ecg/LiveGating.h"

namespace cardio {
namespace {

void sleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// The true R-R share at t, or NaN outside the true beats.
double trueFraction(const std::vector<double>& r, double t) {
  const auto next = std::upper_bound(r.begin(), r.end(), t);
  if (next == r.begin() || next == r.end()) return std::nan("");
  return (t - *(next - 1)) / (*next - *(next - 1));
}

TEST(LiveGating, PredictiveShowsTheTrueCardiacTimeOfALiveSource) {
  const auto source = EcgSourceFactory::create("synthetic:hr=90,seed=3");
  LiveGatingOptions options;
  options.clock.mode = GatingMode::Predictive;
  LiveGating gating(*source, options);
  gating.start();
  struct Shown {
    double t, fraction, rrS;
  };
  std::vector<Shown> frames;
  double gatedAt = -1;
  const double end = EcgSource::nowS() + 5.0;
  for (double now = EcgSource::nowS(); now < end; now = EcgSource::nowS()) {
    gating.poll(now);
    const GatedFrame f = gating.present(now);
    if (gating.gated()) {
      if (gatedAt < 0) gatedAt = now;
      frames.push_back({now, f.fraction, gating.intervalS()});
    }
    sleepMs(10);
  }
  ASSERT_GT(gatedAt, 0) << gating.freeRunReason();
  EXPECT_EQ(gating.fallbacks(), 0u);
  EXPECT_NEAR(gating.meanHeartRateBpm(), 90, 2);
  const std::vector<double> r = source->trueRTimesS();
  std::vector<double> errorsMs;
  for (const Shown& s : frames) {
    const double truth = trueFraction(r, s.t);
    if (s.t < gatedAt + 1 || std::isnan(truth)) continue;
    double d = s.fraction - truth;
    d -= std::round(d);
    errorsMs.push_back(std::abs(d) * s.rrS * 1000);
  }
  ASSERT_GT(errorsMs.size(), 100u);
  std::nth_element(errorsMs.begin(), errorsMs.begin() + errorsMs.size() / 2, errorsMs.end());
  // The predictive target is a mean of 10 ms; a median under 15 ms here (sleep jitter
  // and the 25 ms detection delay at each R included) says the display follows the ECG, and it
  // is far below the 333 ms a display half a cycle off would show.
  EXPECT_LT(errorsMs[errorsMs.size() / 2], 15.0);
}

TEST(LiveGating, ADropoutRunsFreeAtTheLastRateFromWhereItWasThenGatesAgain) {
  const auto source = EcgSourceFactory::create("synthetic:hr=90,seed=3,dropout=3:1");
  LiveGating gating(*source, LiveGatingOptions{});
  gating.start();
  double lastGatedPosition = 0, lastGatedT = 0, gatedRrS = 0;
  std::vector<std::pair<double, double>> free;  // (t, position) during the fallback
  std::string reason;
  const double end = EcgSource::nowS() + 10.0;
  for (double now = EcgSource::nowS(); now < end && gating.resumes() == 0;
       now = EcgSource::nowS()) {
    gating.poll(now);
    const bool wasGated = gating.gated();
    const double rrS = gating.intervalS();
    const GatedFrame f = gating.present(now);
    if (wasGated && gating.fallbacks() == 0) {
      lastGatedPosition = f.position;
      lastGatedT = now;
      gatedRrS = rrS;
    } else if (!wasGated && gating.fallbacks() == 1) {
      if (free.empty()) reason = gating.freeRunReason();
      free.push_back({now, f.position});
    }
    sleepMs(10);
  }
  ASSERT_EQ(gating.fallbacks(), 1u);
  ASSERT_EQ(gating.resumes(), 1u) << gating.freeRunReason();
  EXPECT_TRUE(gating.gated());
  EXPECT_TRUE(gating.freeRunReason().empty());
  EXPECT_TRUE(reason.find("stalled") != std::string::npos ||
              reason.find("no samples") != std::string::npos)
      << reason;
  ASSERT_GT(free.size(), 20u);
  // No jump: the free run starts where the gated display was, one cycle per last R-R.
  const auto [t0, p0] = free.front();
  EXPECT_NEAR(p0, lastGatedPosition + (t0 - lastGatedT) / gatedRrS, 1e-9);
  const auto [t1, p1] = free.back();
  EXPECT_NEAR((p1 - p0) / (t1 - t0), 1 / gatedRrS, 1e-9);
  // The free run lasts the dropout plus the new R-R: about 1 s + 2 beats (0.67 s each).
  EXPECT_GT(t1 - t0, 1.0);
  EXPECT_LT(t1 - t0, 4.0);
}

TEST(LiveGating, RefusesAnUnknownDetectorAndABadFallbackRate) {
  const auto source = EcgSourceFactory::create("synthetic:hr=72");
  LiveGatingOptions options;
  options.detector = "hamilton";
  EXPECT_THROW(LiveGating(*source, options), std::invalid_argument);
  options.detector = "paper";
  options.fallbackHeartRateBpm = 0;
  EXPECT_THROW(LiveGating(*source, options), std::invalid_argument);
  EXPECT_EQ(source->state(), EcgSourceState::Idle);  // not started by a refused gating
}

}  // namespace
}  // namespace cardio
