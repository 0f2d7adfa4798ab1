#include "core/analysis/DistanceTransform.h"

#include <cmath>
#include <limits>

#include "core/ParallelFor.h"

namespace cardio {

namespace {

constexpr double kFar = 1e20;  // "no outside voxel on this line yet"

// Squared distances along one line of n samples `step` apart in memory: d(p) = min_q f(q) +
// (s (p - q))^2, the lower envelope of parabolas rooted at every q.
void envelope(float* line, long stride, int n, double s, std::vector<double>& f,
              std::vector<int>& v, std::vector<double>& z) {
  f.resize(n);
  v.resize(n);
  z.resize(n + 1);
  for (int q = 0; q < n; ++q) f[q] = line[q * stride];
  const double s2 = s * s;
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    double cut = -std::numeric_limits<double>::infinity();
    while (k >= 0) {
      const int p = v[k];
      cut = ((f[q] + s2 * q * q) - (f[p] + s2 * p * p)) / (2 * s2 * (q - p));
      if (cut > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity() : cut;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) return;  // nothing outside on this line: leave it far
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double d = q - v[j];
    line[q * stride] = static_cast<float>(f[v[j]] + s2 * d * d);
  }
}

}  // namespace

std::vector<float> DistanceTransform::compute(const std::vector<std::uint8_t>& mask,
                                              const std::array<int, 3>& dims, const Vec3& spacing) {
  const long nx = dims[0], ny = dims[1];
  std::vector<float> d(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) d[i] = mask[i] ? static_cast<float>(kFar) : 0.f;
  // Along x, then y, then z: each pass needs the previous one's squared distances.
  const long strides[3] = {1, nx, nx * ny};
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const long na = dims[a], nb = dims[b];
    parallelFor(nb, [&](long jb) {
      std::vector<double> f, z;
      std::vector<int> v;
      for (long ja = 0; ja < na; ++ja)
        envelope(d.data() + ja * strides[a] + jb * strides[b], strides[axis], dims[axis],
                 spacing[axis], f, v, z);
    });
  }
  for (float& x : d) x = x >= 0.5 * kFar ? std::numeric_limits<float>::infinity() : std::sqrt(x);
  return d;
}

}  // namespace cardio
