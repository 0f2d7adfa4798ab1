// `cardio4d gate [--source S] [--mode delayed|predictive] [--clock simulated|real]
// [--no-interpolation] [--json]`: the sync error of the ECG-gated display, per scenario and
// mode, under the simulated clock (ECG with true R peaks, render times from the calibrated
// model with noise; deterministic) or the real one (GateRealClock: the renderer in the loop).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "Command.h"
#include "GateRealClock.h"
#include "ecg/BeatDetector.h"
#include "ecg/GateScenario.h"
#include "ecg/GateSimulation.h"
#include "ecg/SyncError.h"
#include "core/Median.h"
#include "io/ecg/EcgRecordLoader.h"
#include "bench/BenchmarkPlot.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d gate [--source SOURCE] [--mode delayed|predictive]\n"
    "                     [--clock simulated|real [--seconds N] [--size WxH]]\n"
    "                     [--no-interpolation] [--detector paper|pan-tompkins] [--phases N]\n"
    "                     [--json]\n\n"
    "Measures how far the ECG-gated heart is from the ECG: for every presented frame, the shown\n"
    "cardiac time against the true one at its present instant (delayed: against the ECG one\n"
    "cycle earlier), in ms; plus the phases skipped and repeated. Runs every scenario (sinus\n"
    "40/60/72/120/180, step-60-90, pvc-10, af, noisy-72) unless --source names one synthetic\n"
    "source; both modes unless --mode names one.\n"
    "  --clock             simulated (default) or real: HWRC renders a 64^3 phantom offscreen\n"
    "                      (needs an X display) while the source plays in real time; each\n"
    "                      frame's shown cardiac time against the truth at its glFinish\n"
    "  --seconds N         real clock: run N seconds per scenario and mode (default 10)\n"
    "  --size WxH          real clock: the offscreen window (default 256x256)\n"
    "  --no-interpolation  show whole phases, as the paper does\n"
    "  --detector          paper (default) or pan-tompkins\n"
    "  --phases            phases per R-R (default 10)\n"
    "  --plot FILE.png     the first run's ECG, detected R marks, and the shown against the\n"
    "                      true cardiac time, over 6 s (needs an X display)\n"
    "  --json              one JSON object per scenario and mode\n";

constexpr double kPlotFromS = 20, kPlotSpanS = 6;

// Scoring starts this long after the clock first gates (the detector's learning and the
// first R-R are behind it).
constexpr double kSettleS = 3.0;

GatingMode parseMode(const std::string& text) {
  if (text == "delayed") return GatingMode::Delayed;
  if (text == "predictive") return GatingMode::Predictive;
  throw UsageError("--mode must be delayed or predictive, got '" + text + "'");
}

const char* modeName(GatingMode mode) {
  return mode == GatingMode::Delayed ? "delayed" : "predictive";
}

// The ECG (mV), a spike at each detected R, and below it the R-R share shown by each frame at
// its present instant against the true one (delayed: one cycle earlier), as 0..1 mapped under
// the trace.
void writePlot(const EcgSignal& ecg, const std::vector<GateFrame>& frames, GatingMode mode,
               const std::string& detector, const std::string& title, const std::string& png) {
  const double from = std::min(kPlotFromS, std::max(0.0, ecg.durationS() - kPlotSpanS));
  const double to = from + kPlotSpanS;
  PlotSeries trace{"ECG (mV)", {}, {}}, marks{"detected R", {}, {}};
  PlotSeries shown{"shown R-R share (0..1 at -2.5..-1.5)", {}, {}};
  PlotSeries truth{"true R-R share", {}, {}};
  for (std::size_t n = 0; n < ecg.millivolts.size(); ++n)
    if (ecg.timeOf(n) >= from && ecg.timeOf(n) <= to) {
      trace.x.push_back(ecg.timeOf(n));
      trace.y.push_back(ecg.millivolts[n]);
    }
  const auto beatDetector = makeBeatDetector(detector, ecg.sampleRateHz);
  marks.x.push_back(from);
  marks.y.push_back(-1.2);
  for (const DetectedBeat& b : detectBeats(*beatDetector, ecg))
    if (b.rTimeS >= from && b.rTimeS <= to) {
      marks.x.insert(marks.x.end(), {b.rTimeS - 0.002, b.rTimeS, b.rTimeS + 0.002});
      marks.y.insert(marks.y.end(), {-1.2, -0.6, -1.2});
    }
  for (const GateFrame& f : frames) {
    double error = 0;
    std::size_t cycle = 0;
    if (f.presentS < from || f.presentS > to) continue;
    if (!SyncError::frameError(f, ecg.rPeakTimesS, mode, error, cycle)) continue;
    shown.x.push_back(f.presentS);
    shown.y.push_back(f.shown.fraction - 2.5);
    truth.x.push_back(f.presentS);
    const double t =
        f.shown.fraction - error / 1000 / (ecg.rPeakTimesS[cycle + 1] - ecg.rPeakTimesS[cycle]);
    truth.y.push_back(t - std::floor(t) - 2.5);
  }
  PlotSpec spec;
  spec.title = title;
  spec.xLabel = "time (s)";
  spec.yLabel = "mV; R-R share";
  spec.logX = spec.logY = false;
  spec.width = 1200;
  spec.height = 500;
  writeBenchmarkPlot({trace, marks, shown, truth}, spec, png);
}

// The R-R predictor's own error over the scored beats: median and p95 of |predicted - true|.
nlohmann::json rrPredictionJson(const std::vector<GateSimulation::RrPrediction>& predictions,
                                double fromS) {
  std::vector<double> errors;
  for (const GateSimulation::RrPrediction& p : predictions)
    if (p.rTimeS >= fromS) errors.push_back(std::abs(p.errorMs));
  if (errors.empty()) return nlohmann::json::object();
  std::sort(errors.begin(), errors.end());
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * errors.size()));
  return {{"rr_prediction_median_ms", median(errors)},
          {"rr_prediction_p95_ms", errors[std::max<std::size_t>(rank, 1) - 1]}};
}

nlohmann::json runScenario(const GateScenario& scenario, GatingMode mode, bool interpolated,
                           const std::string& detector, std::size_t phases,
                           const std::string& plot) {
  const EcgSignal ecg = loadEcgRecord(scenario.source);
  if (ecg.rPeakTimesS.size() < 3)
    throw std::invalid_argument("gate: " + scenario.source +
                                " has no true R peaks to measure the sync error against "
                                "(use a synthetic: source)");
  GateSimulationOptions o;
  o.clock.mode = mode;
  o.clock.interpolation = interpolated;
  o.clock.phases = phases;
  o.detector = detector;
  GateSimulation simulation(ecg, o);
  const std::vector<GateFrame> frames = simulation.run();
  const SyncError e =
      SyncError::measure(frames, ecg, o.clock, simulation.gatedAtS() + kSettleS, scenario.stepAtS);
  nlohmann::json j = {{"scenario", scenario.name}, {"mode", modeName(mode)},
                      {"clock", "simulated"},      {"interpolated", interpolated},
                      {"detector", detector},      {"render_mode", renderModeName(o.renderMode)},
                      {"source", scenario.source}};
  j.update(e.toJson());
  j.update(rrPredictionJson(simulation.rrPredictions(), simulation.gatedAtS() + kSettleS));
  if (e.pvcDisturbedBeats >= 0) {
    j["pvc_disturbed_beats"] = e.pvcDisturbedBeats;
    j["pvc_disturbed_beats_after_pause"] = e.pvcLaterDisturbedBeats;
  }
  if (e.stepSettleBeats >= 0) j["step_settle_beats"] = e.stepSettleBeats;
  if (!plot.empty())
    writePlot(
        ecg, frames, mode, detector,
        scenario.name + ", " + modeName(mode) + (interpolated ? ", blended" : ", whole phases"),
        plot);
  return j;
}

void printText(const nlohmann::json& j) {
  std::cout << std::left << std::setw(11) << j["scenario"].get<std::string>() << std::setw(11)
            << j["mode"].get<std::string>()
            << (j["interpolated"].get<bool>() ? "blend  " : "whole  ") << std::right << std::fixed
            << std::setprecision(1) << "mean " << std::setw(6) << j["mean_ms"].get<double>()
            << " ms  p95 " << std::setw(6) << j["p95_ms"].get<double>() << " ms  max "
            << std::setw(6) << j["max_ms"].get<double>() << " ms  skipped " << j["skipped"]
            << "  repeated " << j["repeated"] << "  frames " << j["frames"];
  if (j.contains("pvc_disturbed_beats")) std::cout << "  PVC disturbs " << j["pvc_disturbed_beats"];
  if (j.contains("step_settle_beats")) std::cout << "  settles in " << j["step_settle_beats"];
  std::cout << "\n" << std::defaultfloat;
}

int runGate(const std::vector<std::string>& argv) {
  const ArgParser args(argv,
                       {"source", "mode", "clock", "detector", "phases", "plot", "seconds", "size"},
                       {"json", "no-interpolation"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  const std::string clock = args.value("clock", "simulated");
  if (clock != "simulated" && clock != "real")
    throw UsageError("--clock must be simulated or real, got '" + clock + "'");
  const bool real = clock == "real";
  if (!real && (args.has("seconds") || args.has("size")))
    throw UsageError("--seconds and --size go with --clock real");
  if (real && args.has("plot")) throw UsageError("--plot goes with --clock simulated");
  const int phases = args.integer("phases", 10);
  if (phases < 2 || phases > 100) throw UsageError("--phases must be 2..100");
  std::vector<GatingMode> modes{GatingMode::Delayed, GatingMode::Predictive};
  if (const auto mode = args.value("mode")) modes = {parseMode(*mode)};
  std::vector<GateScenario> scenarios = gateScenarios();
  if (const auto source = args.value("source")) scenarios = {{*source, *source}};
  const std::string detector = args.value("detector", "paper");
  const bool interpolated = !args.has("no-interpolation");
  std::string plot = args.value("plot", "");
  RealClockRun realRun;
  realRun.detector = detector;
  realRun.clock.interpolation = interpolated;
  realRun.clock.phases = static_cast<std::size_t>(phases);
  realRun.seconds = args.number("seconds", realRun.seconds);
  if (!(realRun.seconds > 0)) throw UsageError("--seconds must be positive");
  if (const auto size = args.value("size")) realRun.size = parseSize(*size);
  for (const GateScenario& scenario : scenarios)
    for (const GatingMode mode : modes) {
      realRun.scenario = scenario.name;
      realRun.source = scenario.source;
      realRun.stepAtS = scenario.stepAtS;
      realRun.clock.mode = mode;
      const nlohmann::json j = real ? runRealClock(realRun)
                                    : runScenario(scenario, mode, interpolated, detector,
                                                  static_cast<std::size_t>(phases), plot);
      plot.clear();  // the first run only
      if (args.has("json"))
        std::cout << j.dump() << "\n";
      else
        printText(j);
    }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("gate", "sync error of the ECG gating, simulated or with the renderer", runGate);

}  // namespace cardio
