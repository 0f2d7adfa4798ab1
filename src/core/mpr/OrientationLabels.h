#pragma once
// The patient-direction letters shown on the four sides of an MPR view (radiological
// convention): a direction in LPS gets the letters of its one or two dominant components, the
// larger first (x: R/L, y: A/P, z: I/S); a second letter is shown when its component is at least
// 0.3 of the unit vector (a tilt of about 17.5 degrees). Axial: left of screen "R", right "L",
// top "A", bottom "P"; a plane tilted 45 degrees between left and anterior shows "LA".
#include <string>

#include "core/mpr/ReslicePlane.h"

namespace cardio {

struct OrientationLabels {
  std::string left, right, top, bottom;

  static OrientationLabels of(const ReslicePlane& plane);
  // The letters of one direction (need not be unit); "" for a zero vector.
  static std::string letters(const Vec3& direction);
};

}  // namespace cardio
