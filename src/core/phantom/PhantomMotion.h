#pragma once
// How the phantom's chambers move over one R-R interval (t in [0, 1), 0 at the R wave, which is
// end-diastole). The LV volume curve has isovolumic contraction (0-5 %), ejection to
// end-systole at 35 %, isovolumic relaxation (35-45 %), rapid filling, diastasis and the atrial
// kick (82-95 %); the atria fill while the ventricles eject and empty while they fill.
namespace cardio {

class PhantomMotion {
 public:
  explicit PhantomMotion(double ejectionFraction);

  double ejectionFraction() const { return ejectionFraction_; }
  // LV volume as a fraction of end-diastolic volume: 1 at end-diastole, 1 - EF at end-systole.
  double ventricularVolume(double t) const;
  // The same shape scaled to another ejection fraction (the RV ejects less than the LV).
  double ventricularVolume(double t, double ejectionFraction) const;
  // Atrial filling between 0 (smallest, after atrial contraction) and 1 (end of systole).
  double atrialFilling(double t) const;

  static constexpr double kEndSystole = 0.35;  // end of ejection; ESV lasts until 0.45

 private:
  double ejectionFraction_;
};

}  // namespace cardio
