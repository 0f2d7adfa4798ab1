#pragma once
// The per-study threshold between contrast-filled blood and myocardium, from the HU histogram of
// a sphere around the seed: the blood-pool peak is the histogram peak nearest the seed's own
// value, the myocardium peak the highest peak between kSoftTissueHu and kMinContrastHu below
// the blood peak, and the threshold lies half-way between the two. Partial-volume voxels then
// count as the blood fraction (HU - myocardium) / (blood - myocardium), clamped to [0, 1].
#include <string>

#include "core/Volume.h"

namespace cardio {

class BloodThreshold {
 public:
  static constexpr double kNeighbourhoodMm = 30;  // sphere radius around the seed
  static constexpr double kSoftTissueHu = 0;      // fat (about -100 HU) lies below
  static constexpr double kMinContrastHu = 100;   // blood at least this far above myocardium
  static constexpr double kMinBloodHu = 150;      // a seed darker than this is not in contrast

  BloodThreshold(double bloodHu, double myocardiumHu);
  // Throws std::invalid_argument saying why when the seed lies outside the volume, is not in a
  // contrast-filled pool, or the neighbourhood shows no myocardium peak.
  static BloodThreshold fromNeighbourhood(const Volume& volume, const Vec3& seedMm,
                                          double radiusMm = kNeighbourhoodMm);

  double bloodHu() const { return bloodHu_; }
  double myocardiumHu() const { return myocardiumHu_; }
  double thresholdHu() const { return 0.5 * (bloodHu_ + myocardiumHu_); }
  double bloodFraction(double hu) const;

 private:
  double bloodHu_, myocardiumHu_;
};

}  // namespace cardio
