#include "core/Volume.h"

#include <algorithm>
#include <cmath>

namespace cardio {

Volume::Volume(const VolumeGeometry& geometry, int16_t fill)
    : geometry_(geometry), voxels_(geometry.voxelCount(), fill) {}

double Volume::sample(double i, double j, double k) const {
  const auto& d = geometry_.dimensions;
  auto split = [](double x, int n, int& lo, double& f) {
    x = std::clamp(x, 0.0, static_cast<double>(n - 1));
    lo = std::min(static_cast<int>(x), std::max(n - 2, 0));
    f = x - lo;
  };
  int i0, j0, k0;
  double fi, fj, fk;
  split(i, d[0], i0, fi);
  split(j, d[1], j0, fj);
  split(k, d[2], k0, fk);
  const int i1 = std::min(i0 + 1, d[0] - 1), j1 = std::min(j0 + 1, d[1] - 1),
            k1 = std::min(k0 + 1, d[2] - 1);
  auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  const double c00 = lerp(at(i0, j0, k0), at(i1, j0, k0), fi);
  const double c10 = lerp(at(i0, j1, k0), at(i1, j1, k0), fi);
  const double c01 = lerp(at(i0, j0, k1), at(i1, j0, k1), fi);
  const double c11 = lerp(at(i0, j1, k1), at(i1, j1, k1), fi);
  return lerp(lerp(c00, c10, fj), lerp(c01, c11, fj), fk);
}

std::pair<int16_t, int16_t> Volume::range() const {
  if (voxels_.empty()) return {0, 0};
  auto [lo, hi] = std::minmax_element(voxels_.begin(), voxels_.end());
  return {*lo, *hi};
}

}  // namespace cardio
