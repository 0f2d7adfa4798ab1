#pragma once
// Chamber volumes over the cardiac cycle from a 4D series, and the function derived from them:
// end-diastole (ED) and end-systole (ES) are the phases of largest and smallest volume, stroke
// volume SV = EDV - ESV, ejection fraction EF = SV / EDV; the periodic fit's EF,
// (max - min) / max of the fitted curve, stands beside the sampled one (with few phases the
// samples can miss the true extremes).
//
// The threshold is chosen once per study, from the first phase around the seed
// (BloodThreshold). The first phase is segmented from the seed; every other phase from the
// centre of the first phase's chamber (its largest inscribed ball, deep inside the cavity
// whatever the phase), the phases in parallel on all cores.
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/analysis/BloodPoolSegmenter.h"
#include "core/PhaseSeries.h"

namespace cardio {

struct ChamberFunction {
  std::vector<double> phasePercent, volumesMl, cutOffMl;
  std::size_t phaseEd = 0, phaseEs = 0;
  double edvMl = 0, esvMl = 0, svMl = 0, ef = 0, efFit = 0;
  double bloodHu = 0, myocardiumHu = 0, thresholdHu = 0;
  Vec3 seedMm{0, 0, 0};
  int fitHarmonics = 0;              // 0: too few phases for a fit (efFit = ef)
  std::vector<BloodPoolMask> masks;  // per phase, with BloodPoolOptions::keepMask only
};

// A measurement running on another thread (the viewer's): the phases segmented so far, and a
// request to stop, which measure() honours between phases by throwing FunctionCancelled.
struct FunctionProgress {
  std::atomic<std::size_t> phasesDone{0};
  std::atomic<bool> cancel{false};
};

struct FunctionCancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class VentricularFunction {
 public:
  // Throws std::invalid_argument naming the phase when the chamber is not found in it, or the
  // seed is unusable (BloodThreshold).
  static ChamberFunction measure(const PhaseSeries& series, const Vec3& seedMm,
                                 const BloodPoolOptions& options = {},
                                 FunctionProgress* progress = nullptr);
};

}  // namespace cardio
