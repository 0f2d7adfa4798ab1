#include "core/phantom/PhantomMotion.h"

#include <cmath>

namespace cardio {

namespace {

constexpr double kPi = 3.14159265358979323846;

// 0 before `from`, 1 after `to`, a half cosine in between: volume curves with zero flow at
// the valve events.
double ramp(double t, double from, double to) {
  if (t <= from) return 0.0;
  if (t >= to) return 1.0;
  return 0.5 - 0.5 * std::cos(kPi * (t - from) / (to - from));
}

double wrap(double t) { return t - std::floor(t); }

}  // namespace

PhantomMotion::PhantomMotion(double ejectionFraction) : ejectionFraction_(ejectionFraction) {}

double PhantomMotion::ventricularVolume(double t) const {
  return ventricularVolume(t, ejectionFraction_);
}

double PhantomMotion::ventricularVolume(double t, double ejectionFraction) const {
  t = wrap(t);
  const double ejected = ramp(t, 0.05, kEndSystole);
  const double refilled =
      0.75 * ramp(t, 0.45, 0.65) + 0.05 * ramp(t, 0.65, 0.82) + 0.20 * ramp(t, 0.82, 0.95);
  return 1.0 - ejectionFraction * (ejected - refilled);
}

double PhantomMotion::atrialFilling(double t) const {
  t = wrap(t);
  // Reservoir (fills while the AV plane descends), conduit (empties with rapid filling), then
  // the atrial contraction.
  const double filled = ramp(t, 0.02, 0.42);
  const double emptied = 0.6 * ramp(t, 0.45, 0.65) + 0.4 * ramp(t, 0.82, 0.95);
  return filled - emptied;
}

}  // namespace cardio
