#pragma once
// Finds seeds for the left and right ventricles on a contrast-enhanced cardiac CT from image
// evidence only. In the first phase (0 % of R-R, end-diastole by the ECG-gating convention),
// on a grid coarsened to about kCoarseMm: the blood pools are the 6-connected parts of
// HU >= kContrastHu; each pool's largest inscribed ball (distance-map maximum) gives its size
// and centre. Pools touching the edge of the volume (aorta, venae cavae, vessels leaving the
// field) and pools thinner than kMinRadiusMm are not chambers. The LV is the remaining pool
// with the largest inscribed ball (the thick-walled ventricle is the roundest, widest pool at
// end-diastole); the RV is the most anterior pool whose centre lies to the patient's right of
// and anterior to the LV's. The seed is the ball's centre.
#include <optional>
#include <string>
#include <vector>

#include "core/Volume.h"

namespace cardio {

struct BloodPoolCandidate {
  Vec3 centreMm{0, 0, 0};
  double radiusMm = 0;  // largest inscribed ball
  bool touchesEdge = false;
};

class ChamberSeedFinder {
 public:
  static constexpr double kContrastHu = 200, kMinRadiusMm = 8, kCoarseMm = 1.5;

  explicit ChamberSeedFinder(const Volume& volume);
  const std::vector<BloodPoolCandidate>& pools() const { return pools_; }
  // "lv" or "rv"; nothing when the image shows no such pool (e.g. a head CT).
  std::optional<Vec3> seed(const std::string& chamber) const;

 private:
  std::vector<BloodPoolCandidate> pools_;
};

}  // namespace cardio
