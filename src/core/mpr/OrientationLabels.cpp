#include "core/mpr/OrientationLabels.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace cardio {

std::string OrientationLabels::letters(const Vec3& d) {
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(norm > 0)) return "";
  // LPS: +x is the patient's left, +y posterior, +z superior.
  constexpr std::array<char, 3> positive{'L', 'P', 'S'}, negative{'R', 'A', 'I'};
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(d[a]) > std::abs(d[b]); });
  std::string text;
  for (int rank = 0; rank < 2; ++rank) {
    const int a = order[rank];
    if (rank > 0 && std::abs(d[a]) / norm < 0.3) break;
    text += d[a] > 0 ? positive[a] : negative[a];
  }
  return text;
}

OrientationLabels OrientationLabels::of(const ReslicePlane& plane) {
  const Vec3& r = plane.right();
  const Vec3& u = plane.up();
  return {letters({-r[0], -r[1], -r[2]}), letters(r), letters(u), letters({-u[0], -u[1], -u[2]})};
}

}  // namespace cardio
