// `cardio4d ecg --source SOURCE [--detector paper|pan-tompkins] [--seconds N] [--json]`:
// streams an ECG through an R-peak detector, one line per beat and a summary, scored against
// the true R peaks (EC57 / bxb, 150 ms match window) when the source knows them. Records
// (synthetic:, file:PATH) are read whole and fed as fast as possible; live sources (serial:,
// usb:, and any source with a speed= key) run on their acquisition thread for N seconds.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <thread>

#include "ArgParser.h"
#include "Command.h"
#include "core/Median.h"
#include "ecg/BeatDetector.h"
#include "ecg/DetectionScore.h"
#include "io/ecg/EcgRecordLoader.h"
#include "io/ecg/OpenEcgSource.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d ecg --source SOURCE [--detector paper|pan-tompkins] [--seconds N]\n"
    "                    [--json]\n\n"
    "Detects the R peaks of an ECG as it streams in, sample by sample, and prints one line per\n"
    "beat (R time back-dated to the peak, R-R, heart rate, detection delay) and a summary;\n"
    "with a synthetic source, also Se, +P, F1 and the median timing error against its true R\n"
    "peaks (a detection matches a true beat within 150 ms). A record is read as fast as it\n"
    "can be; a live source streams for --seconds, its R times counted from its first sample.\n"
    "  --source    synthetic:hr=72[,hrstd=,pvc=,af=1,noise=,duration=,seed=...] or file:PATH\n"
    "              (WFDB .hea or CSV), read whole; live: serial:DEVICE[,...], usb:VID:PID,\n"
    "              or synthetic:/file: with speed=1 (real time) or speed=max\n"
    "  --seconds   how long a live source streams (default 10; less if it ends)\n"
    "  --detector  paper (the paper's threshold trigger, default) or pan-tompkins\n"
    "  --json      one JSON object per line\n";

// A beat not yet decided this long before the end of the record is not scored.
constexpr double kUndecidedTailS = 0.5;

struct RrStats {
  double meanMs = 0, cv = 0, minMs = 0, maxMs = 0;
};

RrStats rrStats(const std::vector<DetectedBeat>& beats) {
  std::vector<double> rr;
  for (std::size_t i = 1; i < beats.size(); ++i)
    rr.push_back((beats[i].rTimeS - beats[i - 1].rTimeS) * 1000);
  RrStats s;
  if (rr.empty()) return s;
  s.meanMs = std::accumulate(rr.begin(), rr.end(), 0.0) / rr.size();
  double var = 0;
  for (double v : rr) var += (v - s.meanMs) * (v - s.meanMs);
  s.cv = std::sqrt(var / rr.size()) / s.meanMs;
  s.minMs = *std::min_element(rr.begin(), rr.end());
  s.maxMs = *std::max_element(rr.begin(), rr.end());
  return s;
}

void printBeat(const std::vector<DetectedBeat>& beats, std::size_t i, bool json) {
  const DetectedBeat& b = beats[i];
  const double rrMs = i > 0 ? (b.rTimeS - beats[i - 1].rTimeS) * 1000 : 0;
  if (json) {
    nlohmann::json j = {{"r_time_s", b.rTimeS}, {"delay_ms", b.delayS() * 1000}};
    j["rr_ms"] = i > 0 ? nlohmann::json(rrMs) : nlohmann::json(nullptr);
    j["hr_bpm"] = i > 0 ? nlohmann::json(60000 / rrMs) : nlohmann::json(nullptr);
    std::cout << j.dump() << "\n";
    return;
  }
  std::cout << "R " << b.rTimeS << " s";
  if (i > 0) std::cout << "  RR " << rrMs << " ms  HR " << 60000 / rrMs << " bpm";
  std::cout << "  delay " << b.delayS() * 1000 << " ms\n";
}

// The summary of the beats detected, scored against `truth` (empty: unknown) up to `scoreToS`.
nlohmann::json summarise(const std::string& source, const std::string& detector, double durationS,
                         const std::vector<DetectedBeat>& beats, const std::vector<double>& truth,
                         double scoreToS) {
  const RrStats rr = rrStats(beats);
  std::vector<double> delays, times;
  for (const DetectedBeat& b : beats) {
    delays.push_back(b.delayS() * 1000);
    times.push_back(b.rTimeS);
  }
  nlohmann::json summary = {
      {"summary", true},
      {"source", source},
      {"detector", detector},
      {"duration_s", durationS},
      {"beats", beats.size()},
      {"mean_hr_bpm", rr.meanMs > 0 ? 60000 / rr.meanMs : 0.0},
      {"rr_mean_ms", rr.meanMs},
      {"rr_cv", rr.cv},
      {"rr_min_ms", rr.minMs},
      {"rr_max_ms", rr.maxMs},
      {"delay_median_ms", delays.empty() ? 0.0 : median(delays)},
      {"delay_max_ms", delays.empty() ? 0.0 : *std::max_element(delays.begin(), delays.end())}};
  if (!truth.empty()) {
    const DetectionScore s = DetectionScore::compare(truth, times, 0.15, -1e300, scoreToS);
    summary["reference_beats"] = s.truePositives + s.falseNegatives;
    summary["false_negatives"] = s.falseNegatives;
    summary["false_positives"] = s.falsePositives;
    summary["se"] = s.sensitivity;
    summary["ppv"] = s.positivePredictivity;
    summary["f1"] = s.f1;
    summary["median_timing_error_ms"] = s.medianTimingErrorS * 1000;
  }
  return summary;
}

void printSummary(const nlohmann::json& summary, bool json) {
  if (json) {
    std::cout << summary.dump() << "\n";
    return;
  }
  std::cout << summary["beats"] << " beats over " << summary["duration_s"].get<double>() << " s ("
            << summary["detector"].get<std::string>() << "): mean HR "
            << summary["mean_hr_bpm"].get<double>() << " bpm, R-R CV "
            << summary["rr_cv"].get<double>() << ", median delay "
            << summary["delay_median_ms"].get<double>() << " ms";
  if (summary.contains("se"))
    std::cout << "; Se " << summary["se"].get<double>() << ", +P " << summary["ppv"].get<double>()
              << ", median timing error " << summary["median_timing_error_ms"].get<double>()
              << " ms";
  if (summary.contains("source_state"))
    std::cout << "; source " << summary["source_state"].get<std::string>();
  std::cout << "\n";
}

bool isLive(const std::string& source) {
  return source.rfind("serial:", 0) == 0 || source.rfind("usb:", 0) == 0 ||
         source.find(",speed=") != std::string::npos;
}

// Streams a live source for `seconds`: readings drained as they arrive (a trigger reading is a
// beat), beats printed as they are decided, state changes on stderr, then the summary.
int streamEcg(const std::string& spec, const std::string& detectorName, double seconds, bool json) {
  makeBeatDetector(detectorName, 360);  // a bad name fails before the source opens
  const std::unique_ptr<EcgSource> source = openEcgSource(spec);
  source->start();
  std::unique_ptr<BeatDetector> detector;
  std::vector<DetectedBeat> beats, found;
  EcgSourceState reported = EcgSourceState::Idle;
  double firstS = -1, lastS = 0;
  const double endS = EcgSource::nowS() + seconds;
  for (bool more = true; more;) {
    const EcgSourceState state = source->state();
    more = EcgSource::nowS() < endS && state != EcgSourceState::Finished &&
           state != EcgSourceState::Failed;
    if (state != reported) {
      std::cerr << "ecg: " << spec << " is " << toString(state)
                << (source->lastError().empty() ? "" : " (" + source->lastError() + ")") << "\n";
      reported = state;
    }
    EcgReading r;
    while (source->queue().pop(r)) {
      if (firstS < 0) firstS = r.timeS;
      lastS = r.timeS;
      if (r.kind == EcgReading::Kind::Trigger) {
        found.push_back({r.timeS, r.timeS});
      } else if (source->sampleRateHz() > 0) {
        if (!detector) detector = makeBeatDetector(detectorName, source->sampleRateHz());
        detector->push(r.timeS, r.millivolts, found);
      }
    }
    for (DetectedBeat& b : found) {
      b.rTimeS -= firstS;
      b.detectedAtS -= firstS;
      beats.push_back(b);
      printBeat(beats, beats.size() - 1, json);
    }
    found.clear();
    std::cout.flush();
    if (more) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  source->stop();
  if (firstS < 0 && !source->lastError().empty())
    throw std::runtime_error("no readings from " + spec + " in " + nlohmann::json(seconds).dump() +
                             " s: " + source->lastError());
  std::vector<double> truth = source->trueRTimesS();
  for (double& t : truth) t -= firstS;
  const double duration = firstS < 0 ? 0.0 : lastS - firstS;
  nlohmann::json summary =
      summarise(spec, detectorName, duration, beats, truth, duration - kUndecidedTailS);
  const EcgSourceStats stats = source->stats();
  summary["source_state"] = toString(source->state());
  summary["samples"] = stats.samples;
  summary["triggers"] = stats.triggers;
  summary["lost"] = stats.lost;
  summary["bad_bytes"] = stats.badBytes;
  summary["source_delay_ms"] = std::isnan(source->delayS())
                                   ? nlohmann::json(nullptr)
                                   : nlohmann::json(1000 * source->delayS());
  printSummary(summary, json);
  return 0;
}

int runEcg(const std::vector<std::string>& argv) {
  const ArgParser args(argv, {"source", "detector", "seconds"}, {"json"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  const auto source = args.value("source");
  if (!source) throw UsageError(std::string("--source is required\n") + kUsage);
  const bool json = args.has("json");
  const std::string detectorName = args.value("detector", "paper");
  if (isLive(*source)) {
    const double seconds = args.number("seconds", 10);
    if (!(seconds > 0)) throw UsageError("--seconds must be positive");
    return streamEcg(*source, detectorName, seconds, json);
  }
  if (args.has("seconds"))
    throw UsageError("--seconds is for live sources; " + *source + " is read whole");
  const EcgSignal signal = loadEcgRecord(*source);
  const std::unique_ptr<BeatDetector> detector =
      makeBeatDetector(detectorName, signal.sampleRateHz);
  const std::vector<DetectedBeat> beats = detectBeats(*detector, signal);
  for (std::size_t i = 0; i < beats.size(); ++i) printBeat(beats, i, json);
  printSummary(summarise(*source, detector->name(), signal.durationS(), beats, signal.rPeakTimesS,
                         signal.durationS() - kUndecidedTailS),
               json);
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("ecg", "R-peak detection on an ECG source, scored against its truth", runEcg);

}  // namespace cardio
