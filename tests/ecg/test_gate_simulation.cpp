// The gating loop under the simulated clock, every scenario of `cardio4d gate`, both modes,
// against the targets (blended phases) and the paper's whole phases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "ecg/GateScenario.h"
#include "ecg/GateSimulation.h"
#include "ecg/SyncError.h"
#include "ecg/SyntheticEcg.h"

using namespace cardio;

namespace {

struct GateRun {
  SyncError error;
  std::vector<GateFrame> frames;
};

const GateScenario& scenario(const std::string& name) {
  for (const GateScenario& s : gateScenarios())
    if (s.name == name) return s;
  throw std::invalid_argument(name);
}

const EcgSignal& ecgOf(const std::string& name) {
  static std::map<std::string, EcgSignal> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache
             .emplace(name,
                      SyntheticEcg(SyntheticEcgOptions::parse(scenario(name).source)).generate())
             .first;
  return it->second;
}

GateRun run(const std::string& name, GatingMode mode, bool interpolation = true) {
  GateSimulationOptions o;
  o.clock.mode = mode;
  o.clock.interpolation = interpolation;
  GateSimulation simulation(ecgOf(name), o);
  GateRun r;
  r.frames = simulation.run();
  r.error = SyncError::measure(r.frames, ecgOf(name), o.clock, simulation.gatedAtS() + 3,
                               scenario(name).stepAtS);
  return r;
}

// The median error of predicting each true R-R by the mean of the 8 before: what no clock
// that waits for the R can beat.
double medianPredictionErrorMs(const EcgSignal& ecg) {
  const std::vector<double>& r = ecg.rPeakTimesS;
  std::vector<double> errors;
  for (std::size_t k = 9; k < r.size(); ++k)
    errors.push_back(std::abs((r[k] - r[k - 1]) - (r[k - 1] - r[k - 9]) / 8) * 1000);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return errors[errors.size() / 2];
}

const std::vector<std::string> kSinus{"sinus-40", "sinus-60", "sinus-72", "sinus-120", "sinus-180"};

}  // namespace

TEST(GateSimulation, SinusDelayedMeetsTheTargets) {
  for (const std::string& name : kSinus) {
    const GateRun r = run(name, GatingMode::Delayed);
    EXPECT_GT(r.error.frames, 1000u) << name;
    EXPECT_LE(r.error.meanMs, 5.0) << name;
    EXPECT_LE(r.error.p95Ms, 10.0) << name;
    EXPECT_EQ(r.error.overBudget, 0u) << name;
    EXPECT_LE(r.error.skipped, 3u) << name;
    EXPECT_EQ(r.error.repeated, 0u) << name;
  }
}

TEST(GateSimulation, SinusPredictiveMeetsTheTargetsFrom60AndBeatsTheMeanPredictor) {
  for (const std::string& name : kSinus) {
    const GateRun r = run(name, GatingMode::Predictive);
    EXPECT_EQ(r.error.overBudget, 0u) << name;
    EXPECT_EQ(r.error.skipped, 0u) << name;
    EXPECT_LE(r.error.maxBackwardPhases, 1.0 + 1e-9) << name;
    // The sync error stays under what predicting each R-R by the mean of the 8 before errs by
    // (35 ms median at 40 bpm, 15 at 60): the respiratory swing is followed.
    EXPECT_LT(r.error.meanMs, 0.5 * medianPredictionErrorMs(ecgOf(name))) << name;
    EXPECT_LE(r.error.meanMs, 10.0) << name;
    // At 40 bpm a beat spans most of a breath and the p95 target is not met (30 ms).
    if (name == "sinus-40") continue;
    EXPECT_LE(r.error.p95Ms, 25.0) << name;
  }
}

TEST(GateSimulation, RateStepIsFollowedWithinTwoBeats) {
  const GateRun delayed = run("step-60-90", GatingMode::Delayed);
  EXPECT_GE(delayed.error.stepSettleBeats, 0);
  EXPECT_LE(delayed.error.stepSettleBeats, 2);
  // Predictive: the R-R estimate follows by the step's second beat (the frames' cardiac
  // times run at the new rate), and no frame runs backwards over a phase.
  const GateRun predictive = run("step-60-90", GatingMode::Predictive);
  EXPECT_GE(predictive.error.stepSettleBeats, 0);
  EXPECT_LE(predictive.error.stepSettleBeats, 2) << "only the step's first short beat";
  EXPECT_LE(predictive.error.maxBackwardPhases, 1.0 + 1e-9);
  const std::vector<double>& r = ecgOf("step-60-90").rPeakTimesS;
  const std::size_t first = std::upper_bound(r.begin(), r.end(), 60.0) - r.begin();
  // Frames in the third cycle of the new rate advance at its pace: the shown R-R share grows
  // by (frame interval) / (new R-R) within 15 %.
  std::vector<const GateFrame*> third;
  for (const GateFrame& f : predictive.frames)
    if (f.presentS > r[first + 2] + 0.1 && f.presentS < r[first + 3] - 0.1) third.push_back(&f);
  ASSERT_GT(third.size(), 5u);
  const double rate = (third.back()->shown.position - third.front()->shown.position) /
                      (third.back()->presentS - third.front()->presentS);
  EXPECT_NEAR(1 / rate, r[first + 3] - r[first + 2], 0.15 * (r[first + 3] - r[first + 2]));
}

TEST(GateSimulation, PvcDisturbsOnlyTheBeatItCutsShort) {
  for (const GatingMode mode : {GatingMode::Delayed, GatingMode::Predictive}) {
    const GateRun r = run("pvc-10", mode);
    ASSERT_GE(r.error.pvcDisturbedBeats, 0) << "the scenario has isolated PVCs";
    // Delayed replays the cycle the PVC cut short; predictive cannot foresee it; the pause is
    // expected from the wide QRS (2 sinus cycles less the coupling interval).
    EXPECT_LE(r.error.pvcDisturbedBeats, 1) << "the beat it cuts short at most";
    EXPECT_EQ(r.error.pvcLaterDisturbedBeats, 0) << "the next R-R is not rescaled";
    EXPECT_LE(r.error.maxBackwardPhases, 1.0 + 1e-9);
  }
}

TEST(GateSimulation, AtrialFibrillationIsReportedWithoutBackwardJumps) {
  for (const GatingMode mode : {GatingMode::Delayed, GatingMode::Predictive}) {
    const GateRun r = run("af", mode);
    EXPECT_LE(r.error.maxBackwardPhases, 1.0 + 1e-9);
    // Nobody knows the next R: the error is large and said so, bounded by the R-R spread.
    EXPECT_GT(r.error.meanMs, 10.0);
    EXPECT_LT(r.error.meanMs, 150.0);
  }
}

TEST(GateSimulation, NoisyEcgKeepsTheSinusPerformance) {
  const GateRun delayed = run("noisy-72", GatingMode::Delayed);
  EXPECT_LE(delayed.error.meanMs, 5.0);
  EXPECT_LE(delayed.error.p95Ms, 12.0);
  const GateRun predictive = run("noisy-72", GatingMode::Predictive);
  EXPECT_LE(predictive.error.meanMs, 10.0);
  EXPECT_LE(predictive.error.p95Ms, 25.0);
}

TEST(GateSimulation, WholePhasesCostAboutAQuarterPhaseInPredictiveMode) {
  // The paper shows whole phases: the nearest one errs by up to half a phase, dT / (4N) on
  // average, on top of the blended error.
  for (const std::string& name : {std::string("sinus-72"), std::string("sinus-120")}) {
    const GateRun blended = run(name, GatingMode::Predictive, true);
    const GateRun whole = run(name, GatingMode::Predictive, false);
    const double quarterPhaseMs = 60000.0 / (name == "sinus-72" ? 72 : 120) / 40;
    EXPECT_NEAR(whole.error.meanMs - blended.error.meanMs, quarterPhaseMs, 0.35 * quarterPhaseMs)
        << name;
    // Delayed whole phases: one frame per phase, at its phase instant.
    const GateRun delayed = run(name, GatingMode::Delayed, false);
    EXPECT_LE(delayed.error.meanMs, 5.0) << name;
    EXPECT_EQ(delayed.error.overBudget, 0u) << name;
  }
}

TEST(GateSimulation, SameSeedSameFrames) {
  const GateRun a = run("sinus-72", GatingMode::Predictive),
                b = run("sinus-72", GatingMode::Predictive);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); i += 97)
    EXPECT_EQ(a.frames[i].presentS, b.frames[i].presentS);
  EXPECT_EQ(a.error.meanMs, b.error.meanMs);
}

TEST(GateSimulation, EveryFrameOfEveryScenarioStaysInsideItsBudget) {
  // The step table, the kappa rule and the resolution control, on the llvmpipe render model
  // with +-5 % noise, through every rate change the scenarios hold.
  for (const GateScenario& s : gateScenarios())
    for (const GatingMode mode : {GatingMode::Delayed, GatingMode::Predictive})
      for (const bool blended : {true, false}) {
        const GateRun r = run(s.name, mode, blended);
        EXPECT_EQ(r.error.overBudget, 0u) << s.name << " " << static_cast<int>(mode) << blended;
        for (const GateFrame& f : r.frames) {
          ASSERT_GE(f.resolution, 0.25);
          ASSERT_LE(f.resolution, 1.0);
          ASSERT_GE(f.step, 0.125);
          ASSERT_LE(f.step, 2.0);
        }
      }
}
