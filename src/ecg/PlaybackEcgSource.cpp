#include "ecg/PlaybackEcgSource.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace cardio {
namespace {

constexpr double kPacingPeriodS = 0.002;  // real-time playback wakes every 2 ms
constexpr std::size_t kBatch = 256;       // samples per round as fast as possible

}  // namespace

PlaybackEcgSource::PlaybackEcgSource(std::string name, EcgSignal signal, PlaybackOptions options)
    : EcgSource(std::move(name), 1 << 16),
      signal_(std::move(signal)),
      options_(std::move(options)),
      startS_(std::nan("")) {
  signal_.validate();
  setSampleRate(signal_.sampleRateHz);
}

PlaybackEcgSource::~PlaybackEcgSource() { stop(); }

std::vector<double> PlaybackEcgSource::trueRTimesS() const {
  const double start = startS_.load();
  if (std::isnan(start)) return {};
  std::vector<double> times = signal_.rPeakTimesS;
  for (double& t : times) t += start;
  return times;
}

void PlaybackEcgSource::acquire() {
  const double startS = nowS();
  startS_.store(startS);
  setState(EcgSourceState::Running);
  const std::size_t total = signal_.millivolts.size();
  std::mt19937_64 random(options_.seed);
  std::normal_distribution<double> noise(0.0, EcgFaultPlan::kBurstRmsMv);
  std::size_t n = 0;
  while (n < total && !stopRequested()) {
    const double now = nowS();
    const std::size_t due =
        options_.realTime
            ? std::min(total, static_cast<std::size_t>((now - startS) * signal_.sampleRateHz) + 1)
            : std::min(total, n + kBatch);
    for (; n < due; ++n) {
      const double t = signal_.timeOf(n);
      const double stamp = startS + t;
      const EcgFaultPlan::Fault fault = options_.faults.at(t);
      if (fault == EcgFaultPlan::Fault::Disconnect) {
        if (state() != EcgSourceState::Disconnected)
          report(EcgSourceState::Disconnected,
                 "injected fault: leads off at " + std::to_string(t) + " s");
        continue;
      }
      if (fault == EcgFaultPlan::Fault::Dropout) {
        checkStall(stamp);
        continue;
      }
      const double burst = fault == EcgFaultPlan::Fault::Burst ? noise(random) : 0.0;
      const EcgReading reading{EcgReading::Kind::Sample, stamp, signal_.millivolts[n] + burst};
      if (options_.realTime) {
        deliver(reading, stamp);
        noteDelay(nowS() - stamp);
      } else if (!deliverWaiting(reading, stamp)) {
        return;
      }
    }
    if (options_.realTime) pause(kPacingPeriodS);
  }
  if (n == total) setState(EcgSourceState::Finished);
}

}  // namespace cardio
