#pragma once
// The built-in analytic beating heart: the 4D data set with exact ground truth (no real 4D
// cardiac CT is reachable here). Chambers, myocardium, great vessels, coronaries, fat, lungs,
// spine and ribs, moving over the R-R interval; voxelised with supersampling and seeded noise.
// The volume is centred on the patient-space origin (origin = -(n - 1) / 2 * spacing per axis,
// identity direction), so the heart keeps its physical size and place whatever the spacing.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/phantom/PhantomAnatomy.h"
#include "core/PhaseSeries.h"

namespace cardio {

struct PhantomOptions {
  std::array<int, 3> dimensions{192, 192, 192};
  Vec3 spacing{200.0 / 192, 200.0 / 192, 200.0 / 192};  // 200 mm field of view by default
  int phases = 10;
  double heartRateBpm = 72.0;
  double ejectionFraction = 0.60;
  double noiseSigmaHu = 15.0;
  std::uint32_t seed = 1;
  bool aorticValveOpen = false;  // lvot=open: the LV outflow joins the aorta during ejection

  // Parses `phantom:` options (the "phantom:" prefix is optional): size=N (N^3 at 200 mm field
  // of view), dims=XxYxZ (200 mm field of view unless spacing is given), spacing=AxBxC or A
  // (mm), phases=N, hr=BPM, ef=FRACTION (0.6) or PERCENT (60), noise=SIGMA_HU, seed=N,
  // lvot=open|closed (closed).
  // Throws std::invalid_argument naming the bad key.
  static PhantomOptions parse(const std::string& keyValues);
};

struct PhantomTruth {
  std::vector<double> phasePercent;                      // R-R position of each phase
  std::map<std::string, std::vector<double>> chamberMl;  // "LV", "RV", "LA", "RA" per phase
  double ejectionFraction = 0.0;                         // LV, from the closed-form volumes
  double rrIntervalMs = 0.0;
  double heartRateBpm = 0.0;
  std::array<int, 3> dimensions{0, 0, 0};
  Vec3 spacing{0, 0, 0};
  Vec3 origin{0, 0, 0};
  double noiseSigmaHu = 0.0;
  std::uint32_t seed = 0;
  std::string toJson() const;
};

class HeartPhantom {
 public:
  explicit HeartPhantom(const PhantomOptions& options);
  PhaseSeries generate() const;  // multithreaded; identical output for the same seed
  PhantomTruth truth() const;
  const PhantomOptions& options() const { return options_; }

  VolumeGeometry geometry() const;
  double phasePercent(int phase) const;  // 100 k / N
  PhantomAnatomy anatomy(int phase) const;

 private:
  PhantomOptions options_;
};

}  // namespace cardio
