#include "core/raycast/CroppingRegions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cardio {

CroppingRegions::CroppingRegions(const std::array<double, 6>& planes, int flags) : flags_(flags) {
  for (double p : planes)
    if (!std::isfinite(p)) throw std::invalid_argument("cropping: a region plane is not finite");
  if (flags < 0 || flags > kAllRegions)
    throw std::invalid_argument("cropping: region flags " + std::to_string(flags) +
                                " are outside the 27 region bits (0 to 0x7ffffff)");
  for (int a = 0; a < 3; ++a) {
    low_[a] = std::min(planes[2 * a], planes[2 * a + 1]);
    high_[a] = std::max(planes[2 * a], planes[2 * a + 1]);
  }
}

int CroppingRegions::region(const Vec3& data) const {
  int r = 0;
  for (int a = 2; a >= 0; --a)
    r = 3 * r + (data[a] >= low_[a] ? 1 : 0) + (data[a] > high_[a] ? 1 : 0);
  return r;
}

bool CroppingRegions::isBox() const {
  if (flags_ == 0) return true;
  std::array<int, 3> lo{2, 2, 2}, hi{0, 0, 0};
  for (int r = 0; r < 27; ++r)
    if ((flags_ >> r) & 1) {
      const int c[3] = {r % 3, (r / 3) % 3, r / 9};
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x)
        if (!((flags_ >> (x + 3 * y + 9 * z)) & 1)) return false;
  return true;
}

int CroppingRegions::keptIntervals(const Vec3& origin, const Vec3& direction, double enter,
                                   double exit, Intervals& out) const {
  // Cut points: the interval's ends and every plane crossed strictly inside it.
  std::array<double, 8> cuts;
  int n = 0;
  cuts[n++] = enter;
  for (int a = 0; a < 3; ++a) {
    if (direction[a] == 0.0) continue;
    for (double plane : {low_[a], high_[a]}) {
      const double t = (plane - origin[a]) / direction[a];
      if (t > enter && t < exit) cuts[n++] = t;
    }
  }
  cuts[n++] = exit;
  for (int i = 2; i < n - 1; ++i)  // insertion sort of the inner cuts (at most 6)
    for (int k = i; k > 1 && cuts[k - 1] > cuts[k]; --k) std::swap(cuts[k - 1], cuts[k]);
  int count = 0;
  for (int i = 0; i + 1 < n; ++i) {
    if (!(cuts[i + 1] > cuts[i])) continue;
    // The piece's midpoint decides its region: no point of it lies on a plane.
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    const Vec3 p{origin[0] + mid * direction[0], origin[1] + mid * direction[1],
                 origin[2] + mid * direction[2]};
    if (!keeps(p)) continue;
    if (count > 0 && out[count - 1].exit == cuts[i])
      out[count - 1].exit = cuts[i + 1];
    else
      out[count++] = {cuts[i], cuts[i + 1]};
  }
  return count;
}

}  // namespace cardio
