#include "ecg/SyncError.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace cardio {
namespace {

constexpr double kDelayedTargetMs = 10, kPredictiveTargetMs = 25;  // the p95 targets
constexpr std::size_t kSettleSpan = 10;  // cycles looked at after a rate step

// Index of the last R at or before t (R peaks ascending); false outside [R_0, R_last).
bool cycleAt(const std::vector<double>& r, double t, std::size_t& k) {
  const auto after = std::upper_bound(r.begin(), r.end(), t);
  if (after == r.begin() || after == r.end()) return false;
  k = static_cast<std::size_t>(after - r.begin()) - 1;
  return true;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t rank = static_cast<std::size_t>(std::ceil(p * v.size()));
  return v[std::max<std::size_t>(rank, 1) - 1];
}

}  // namespace

bool SyncError::frameError(const GateFrame& frame, const std::vector<double>& r, GatingMode mode,
                           double& errorMs, std::size_t& cycle) {
  std::size_t k = 0;
  if (!cycleAt(r, frame.presentS, k)) return false;
  double reference = frame.presentS;
  if (mode == GatingMode::Delayed) {
    if (k == 0) return false;
    reference -= r[k] - r[k - 1];  // the ECG one cycle earlier
    if (!cycleAt(r, reference, k)) return false;
  }
  const double rr = r[k + 1] - r[k];
  double d = frame.shown.fraction - (reference - r[k]) / rr;
  d -= std::round(d);  // the shorter way round the cycle
  errorMs = d * rr * 1000;
  cycle = k;
  return true;
}

SyncError SyncError::measure(const std::vector<GateFrame>& frames, const EcgSignal& ecg,
                             const GatingClockOptions& clock, double fromS, double stepAtS) {
  const std::vector<double>& r = ecg.rPeakTimesS;
  if (r.size() < 3)
    throw std::invalid_argument("sync error: " + ecg.source +
                                " has no true R peaks to measure against");
  const double n = static_cast<double>(clock.phases);
  SyncError s;
  std::vector<double> errors;
  std::map<std::size_t, std::vector<double>> perCycle;     // |error| of each frame
  std::map<long long, std::set<long long>> shownPerCycle;  // display cycle -> phases shown
  long long previousPhase = 0;
  double previousPosition = 0, stepSum = 0, resolutionSum = 0;
  for (const GateFrame& f : frames) {
    double e = 0;
    std::size_t cycle = 0;
    if (f.presentS < fromS || !frameError(f, r, clock.mode, e, cycle)) continue;
    errors.push_back(std::abs(e));
    perCycle[cycle].push_back(std::abs(e));
    if (f.renderS > f.budgetS) ++s.overBudget;
    stepSum += f.step;
    resolutionSum += f.resolution;
    const long long phase = std::llround(f.shown.position * n);
    const long long displayCycle = static_cast<long long>(std::floor(phase / n));
    std::set<long long>& shown = shownPerCycle[displayCycle];
    if (!errors.empty() && errors.size() > 1) {
      if (shown.count(phase) && phase != previousPhase) ++s.repeated;
      s.maxBackwardPhases =
          std::max(s.maxBackwardPhases, (previousPosition - f.shown.position) * n);
    }
    shown.insert(phase);
    previousPhase = phase;
    previousPosition = f.shown.position;
  }
  s.frames = errors.size();
  if (errors.empty()) return s;
  double sum = 0;
  for (double e : errors) sum += e;
  s.meanMs = sum / errors.size();
  s.p95Ms = percentile(errors, 0.95);
  s.maxMs = *std::max_element(errors.begin(), errors.end());
  s.meanStep = stepSum / errors.size();
  s.meanResolution = resolutionSum / errors.size();
  // Skipped phases: in every display cycle but the first and last (partly scored).
  if (shownPerCycle.size() > 2)
    for (auto it = std::next(shownPerCycle.begin()); it != std::prev(shownPerCycle.end()); ++it)
      s.skipped += clock.phases - it->second.size();

  // Disturbed cycles.
  std::map<std::size_t, double> cycleMean;
  std::vector<double> means;
  for (const auto& [cycle, cycleErrors] : perCycle) {
    cycleMean[cycle] = percentile(cycleErrors, 0.5);
    means.push_back(cycleMean[cycle]);
  }
  const double target = clock.mode == GatingMode::Delayed ? kDelayedTargetMs : kPredictiveTargetMs;
  s.disturbedAboveMs = std::max(target, 2 * percentile(means, 0.5));
  const auto disturbed = [&](std::size_t cycle) {
    const auto it = cycleMean.find(cycle);
    return it != cycleMean.end() && it->second > s.disturbedAboveMs;
  };
  const std::size_t firstScored = cycleMean.begin()->first, lastScored = cycleMean.rbegin()->first;
  const auto isolatedPvc = [&](std::size_t i) {
    if (!ecg.rPeakIsPvc[i]) return false;
    for (std::size_t j = i - 2; j <= i + 3; ++j)
      if (j != i && ecg.rPeakIsPvc[j]) return false;
    return true;
  };
  for (std::size_t i = 0; i < r.size() && i < ecg.rPeakIsPvc.size(); ++i) {
    if (i < firstScored + 2 || i + 3 > lastScored || !isolatedPvc(i)) continue;
    int count = 0, later = 0;
    for (std::size_t c = i - 1; c <= i + 2; ++c) count += disturbed(c);
    for (std::size_t c = i + 1; c <= i + 2; ++c) later += disturbed(c);
    s.pvcDisturbedBeats = std::max(s.pvcDisturbedBeats, count);
    s.pvcLaterDisturbedBeats = std::max(s.pvcLaterDisturbedBeats, later);
  }
  if (stepAtS >= 0) {
    std::size_t first = 0;
    if (cycleAt(r, stepAtS, first)) {
      s.stepSettleBeats = 0;
      for (std::size_t c = first; c <= first + kSettleSpan; ++c)
        if (disturbed(c)) s.stepSettleBeats = static_cast<int>(c - first + 1);
    }
  }
  return s;
}

nlohmann::json SyncError::toJson() const {
  return {{"frames", frames},
          {"mean_ms", meanMs},
          {"p95_ms", p95Ms},
          {"max_ms", maxMs},
          {"skipped", skipped},
          {"repeated", repeated},
          {"max_backward_phases", maxBackwardPhases},
          {"over_budget", overBudget},
          {"mean_step", meanStep},
          {"mean_resolution", meanResolution}};
}

}  // namespace cardio
