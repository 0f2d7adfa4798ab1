// `cardio4d ecg --source SOURCE [--detector paper|pan-tompkins] [--json]`: streams a recorded
// or synthetic ECG through an R-peak detector, one line per beat and a summary, scored
// against the true R peaks (EC57 / bxb, 150 ms match window) when the source knows them.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>

#include "ArgParser.h"
#include "Command.h"
#include "ecg/BeatDetector.h"
#include "ecg/DetectionScore.h"
#include "io/EcgRecordLoader.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d ecg --source SOURCE [--detector paper|pan-tompkins] [--json]\n\n"
    "Detects the R peaks of an ECG as it streams in, sample by sample, and prints one line per\n"
    "beat (R time back-dated to the peak, R-R, heart rate, detection delay) and a summary;\n"
    "with a synthetic source, also Se, +P, F1 and the median timing error against its true R\n"
    "peaks (a detection matches a true beat within 150 ms). The record is read as fast as it\n"
    "can be.\n"
    "  --source    synthetic:hr=72[,hrstd=,pvc=,af=1,noise=,duration=,seed=...] or file:PATH\n"
    "              (WFDB .hea or CSV)\n"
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

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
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

int runEcg(const std::vector<std::string>& argv) {
  const ArgParser args(argv, {"source", "detector"}, {"json"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  const auto source = args.value("source");
  if (!source) throw UsageError(std::string("--source is required\n") + kUsage);
  const bool json = args.has("json");
  const EcgSignal signal = loadEcgRecord(*source);
  const std::unique_ptr<BeatDetector> detector =
      makeBeatDetector(args.value("detector", "paper"), signal.sampleRateHz);

  std::vector<DetectedBeat> beats = detectBeats(*detector, signal);
  for (std::size_t i = 0; i < beats.size(); ++i) printBeat(beats, i, json);

  const RrStats rr = rrStats(beats);
  std::vector<double> delays, times;
  for (const DetectedBeat& b : beats) {
    delays.push_back(b.delayS() * 1000);
    times.push_back(b.rTimeS);
  }
  nlohmann::json summary = {
      {"summary", true},
      {"source", *source},
      {"detector", detector->name()},
      {"duration_s", signal.durationS()},
      {"beats", beats.size()},
      {"mean_hr_bpm", rr.meanMs > 0 ? 60000 / rr.meanMs : 0.0},
      {"rr_mean_ms", rr.meanMs},
      {"rr_cv", rr.cv},
      {"rr_min_ms", rr.minMs},
      {"rr_max_ms", rr.maxMs},
      {"delay_median_ms", median(delays)},
      {"delay_max_ms", delays.empty() ? 0.0 : *std::max_element(delays.begin(), delays.end())}};
  if (!signal.rPeakTimesS.empty()) {
    const DetectionScore s = DetectionScore::compare(signal.rPeakTimesS, times, 0.15, -1e300,
                                                     signal.durationS() - kUndecidedTailS);
    summary["reference_beats"] = s.truePositives + s.falseNegatives;
    summary["false_negatives"] = s.falseNegatives;
    summary["false_positives"] = s.falsePositives;
    summary["se"] = s.sensitivity;
    summary["ppv"] = s.positivePredictivity;
    summary["f1"] = s.f1;
    summary["median_timing_error_ms"] = s.medianTimingErrorS * 1000;
  }
  if (json) {
    std::cout << summary.dump() << "\n";
    return 0;
  }
  std::cout << beats.size() << " beats over " << signal.durationS() << " s (" << detector->name()
            << "): mean HR " << summary["mean_hr_bpm"].get<double>() << " bpm, R-R CV " << rr.cv
            << ", median delay " << median(delays) << " ms";
  if (summary.contains("se"))
    std::cout << "; Se " << summary["se"].get<double>() << ", +P " << summary["ppv"].get<double>()
              << ", median timing error " << summary["median_timing_error_ms"].get<double>()
              << " ms";
  std::cout << "\n";
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("ecg", "R-peak detection on an ECG source, scored against its truth", runEcg);

}  // namespace cardio
