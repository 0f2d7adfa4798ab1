#include "ecg/GateSimulation.h"

#include <algorithm>
#include <deque>
#include <memory>
#include <optional>

#include "ecg/BeatDetector.h"
#include "ecg/RenderTimeModel.h"
#include "ecg/StepController.h"

namespace cardio {
namespace {

constexpr double kLatencySmoothing = 0.3;  // weight of the newest frame in the latency estimate

// Delivers the ECG to the detector and the detected beats to the clock up to a time.
class BeatFeed {
 public:
  BeatFeed(const EcgSignal& ecg, const std::string& detector, double latencyS)
      : ecg_(ecg), detector_(makeBeatDetector(detector, ecg.sampleRateHz)), latencyS_(latencyS) {}

  void advanceTo(double t, GatingClock& clock,
                 std::vector<GateSimulation::RrPrediction>& predictions) {
    std::vector<DetectedBeat> beats;
    for (; next_ < ecg_.millivolts.size() && ecg_.timeOf(next_) <= t; ++next_)
      detector_->push(ecg_.timeOf(next_), ecg_.millivolts[next_], beats);
    queue_.insert(queue_.end(), beats.begin(), beats.end());
    while (!queue_.empty() && queue_.front().detectedAtS + latencyS_ <= t) {
      const DetectedBeat& beat = queue_.front();
      if (clock.gated() && beat.rTimeS > clock.lastRS())
        predictions.push_back(
            {beat.rTimeS, (clock.predictedIntervalS() - (beat.rTimeS - clock.lastRS())) * 1000});
      clock.onBeat(beat);
      queue_.pop_front();
    }
  }
  // The next time at which something can reach the clock.
  double nextEventS() const {
    const double sample = next_ < ecg_.millivolts.size() ? ecg_.timeOf(next_) : 1e300;
    return queue_.empty() ? sample : std::min(sample, queue_.front().detectedAtS + latencyS_);
  }

 private:
  const EcgSignal& ecg_;
  std::unique_ptr<BeatDetector> detector_;
  double latencyS_;
  std::size_t next_ = 0;
  std::deque<DetectedBeat> queue_;
};

}  // namespace

GateSimulation::GateSimulation(const EcgSignal& ecg, const GateSimulationOptions& options)
    : ecg_(ecg), options_(options) {
  ecg_.validate();
}

std::vector<GateFrame> GateSimulation::run() {
  const bool delayed = options_.clock.mode == GatingMode::Delayed;
  // Whole phases (the paper) are shown once each; blended ones as often as asked.
  const int framesPerPhase = delayed && !options_.clock.interpolation ? 1 : options_.framesPerPhase;
  GatingClock clock(options_.clock);
  BeatFeed feed(ecg_, options_.detector, options_.sourceLatencyS);
  RenderTimeModel model(0.0297, 0.0492, options_.renderNoise, options_.seed);
  std::optional<StepController> control;
  std::vector<GateFrame> frames;
  rrPredictions_.clear();
  double now = 0, latencyS = 0, lastPresentS = -1e300;
  const double end = ecg_.durationS();
  while (now < end) {
    feed.advanceTo(now, clock, rrPredictions_);
    if (!clock.gated()) {
      now = feed.nextEventS();
      continue;
    }
    const double budget = clock.phaseBudgetS() / framesPerPhase;
    if (!control) {  // the short calibration, once the first budget is known
      gatedAtS_ = now;
      const auto calibration = [&model](RenderMode, double step) { return model.expectedS(step); };
      control.emplace(StepLookupTable::calibrate(calibration, budget), options_.renderMode);
    }
    const StepSetting setting = control->next(budget);
    const double expected =
        latencyS > 0 ? latencyS : model.expectedS(setting.step, setting.resolution);
    double presentAt = now + expected;
    if (delayed) {
      presentAt =
          clock.nextPhaseInstant(std::max(presentAt, lastPresentS + budget / 2), framesPerPhase);
      if (presentAt - expected > now + 1e-9) {  // wait for the start, unless a beat comes first
        now = std::min(presentAt - expected, feed.nextEventS());
        continue;
      }
    }
    GateFrame frame;
    frame.shown = clock.present(presentAt, now);
    frame.startS = now;
    frame.budgetS = budget;
    frame.step = setting.step;
    frame.resolution = setting.resolution;
    frame.renderS = model.drawS(setting.step, setting.resolution);
    frame.presentS = now + frame.renderS;
    control->measured(frame.renderS);
    latencyS =
        latencyS > 0 ? latencyS + kLatencySmoothing * (frame.renderS - latencyS) : frame.renderS;
    frames.push_back(frame);
    lastPresentS = frame.presentS;
    now = frame.presentS;
  }
  return frames;
}

}  // namespace cardio
