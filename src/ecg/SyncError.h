#pragma once
// The sync error of a gated display against the true ECG: for every presented frame, the shown
// cardiac time against the true cardiac time at its present instant, in ms of that R-R (for the
// delayed mode, against the ECG one cycle earlier, the paper's definition: the display replays
// the cycle before). Also the phases the display skipped (never shown in a cycle of the
// display) and repeated (shown again after another phase in the same cycle), its largest
// backward step, the frames over their budget, and how many beats an isolated PVC or a rate
// step disturbed: cycles whose median frame error exceeds the mode's p95 target (10 ms
// delayed, 25 ms predictive) or twice that of the median cycle, among the cycle the PVC cuts
// short, its compensatory pause and the two after; after a step, the last such cycle within
// ten beats.
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "ecg/EcgSignal.h"
#include "ecg/GateSimulation.h"

namespace cardio {

struct SyncError {
  std::size_t frames = 0;                   // scored
  double meanMs = 0, p95Ms = 0, maxMs = 0;  // of |error|
  std::size_t skipped = 0, repeated = 0;
  double maxBackwardPhases = 0;
  std::size_t overBudget = 0;  // frames whose render time exceeded their budget
  double meanStep = 0, meanResolution = 0;
  int pvcDisturbedBeats = -1;       // most cycles one PVC disturbed; -1 without PVCs
  int pvcLaterDisturbedBeats = -1;  // of those, after its compensatory pause
  int stepSettleBeats = -1;         // beats after a rate step until undisturbed; -1 without a step
  double disturbedAboveMs = 0;      // the cycle error that counts as disturbed

  // `ecg` must carry its true R peaks. Frames presented before `fromS`, or outside the true
  // beats, are not scored. `stepAtS` < 0: no rate step. Throws std::invalid_argument for an
  // ECG without true R peaks.
  static SyncError measure(const std::vector<GateFrame>& frames, const EcgSignal& ecg,
                           const GatingClockOptions& clock, double fromS, double stepAtS = -1);
  // The signed error of one frame (ms) and the true cycle it falls in; false when unscorable.
  static bool frameError(const GateFrame& frame, const std::vector<double>& rPeaksS,
                         GatingMode mode, double& errorMs, std::size_t& cycle);
  // frames, mean/p95/max_ms, skipped, repeated, max_backward_phases, over_budget, mean_step and
  // mean_resolution: the fields of `gate --json` both clocks share.
  nlohmann::json toJson() const;
};

}  // namespace cardio
