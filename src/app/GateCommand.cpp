// `cardio4d gate [--source S] [--mode delayed|predictive] [--clock simulated]
// [--no-interpolation] [--json]`: the sync error of the ECG-gated display, per scenario and
// mode, under the simulated clock (ECG with true R peaks, render times from the calibrated
// model with noise; deterministic).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "Command.h"
#include "ecg/GateScenario.h"
#include "ecg/GateSimulation.h"
#include "ecg/SyncError.h"
#include "io/EcgRecordLoader.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d gate [--source SOURCE] [--mode delayed|predictive] [--clock simulated]\n"
    "                     [--no-interpolation] [--detector paper|pan-tompkins] [--phases N]\n"
    "                     [--json]\n\n"
    "Measures how far the ECG-gated heart is from the ECG: for every presented frame, the shown\n"
    "cardiac time against the true one at its present instant (delayed: against the ECG one\n"
    "cycle earlier), in ms; plus the phases skipped and repeated. Runs every scenario (sinus\n"
    "40/60/72/120/180, step-60-90, pvc-10, af, noisy-72) unless --source names one synthetic\n"
    "source; both modes unless --mode names one.\n"
    "  --clock             simulated (the only one here: the real clock needs the renderer)\n"
    "  --no-interpolation  show whole phases, as the paper does\n"
    "  --detector          paper (default) or pan-tompkins\n"
    "  --phases            phases per R-R (default 10)\n"
    "  --json              one JSON object per scenario and mode\n";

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

nlohmann::json runScenario(const GateScenario& scenario, GatingMode mode, bool interpolated,
                           const std::string& detector, std::size_t phases) {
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
  nlohmann::json j = {{"scenario", scenario.name},
                      {"mode", modeName(mode)},
                      {"clock", "simulated"},
                      {"interpolated", interpolated},
                      {"frames", e.frames},
                      {"mean_ms", e.meanMs},
                      {"p95_ms", e.p95Ms},
                      {"max_ms", e.maxMs},
                      {"skipped", e.skipped},
                      {"repeated", e.repeated},
                      {"max_backward_phases", e.maxBackwardPhases},
                      {"over_budget", e.overBudget},
                      {"mean_step", e.meanStep},
                      {"mean_resolution", e.meanResolution},
                      {"detector", detector},
                      {"source", scenario.source}};
  if (e.pvcDisturbedBeats >= 0) {
    j["pvc_disturbed_beats"] = e.pvcDisturbedBeats;
    j["pvc_disturbed_beats_after_pause"] = e.pvcLaterDisturbedBeats;
  }
  if (e.stepSettleBeats >= 0) j["step_settle_beats"] = e.stepSettleBeats;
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
  const ArgParser args(argv, {"source", "mode", "clock", "detector", "phases"},
                       {"json", "no-interpolation"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  const std::string clock = args.value("clock", "simulated");
  if (clock == "real")
    throw UsageError(
        "--clock real needs the renderer in the loop, which gate does not have yet; "
        "use --clock simulated");
  if (clock != "simulated") throw UsageError("--clock must be simulated, got '" + clock + "'");
  const int phases = args.integer("phases", 10);
  if (phases < 2 || phases > 100) throw UsageError("--phases must be 2..100");
  std::vector<GatingMode> modes{GatingMode::Delayed, GatingMode::Predictive};
  if (const auto mode = args.value("mode")) modes = {parseMode(*mode)};
  std::vector<GateScenario> scenarios = gateScenarios();
  if (const auto source = args.value("source")) scenarios = {{*source, *source}};
  const std::string detector = args.value("detector", "paper");
  const bool interpolated = !args.has("no-interpolation");
  for (const GateScenario& scenario : scenarios)
    for (const GatingMode mode : modes) {
      const nlohmann::json j =
          runScenario(scenario, mode, interpolated, detector, static_cast<std::size_t>(phases));
      if (args.has("json"))
        std::cout << j.dump() << "\n";
      else
        printText(j);
    }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("gate", "sync error of the ECG gating under the simulated clock", runGate);

}  // namespace cardio
