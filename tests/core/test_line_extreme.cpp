// The exact extreme along a line against brute force: the maximum (minimum) of Volume::sample
// (the trilinear field, clamped at the edges) over 1000 samples per voxel of the same segment.
// The brute force can only be below the true maximum, by at most the field's Lipschitz bound
// times half a sample step: |grad f| <= sqrt(3) G (G the largest HU step between neighbouring
// voxels), so  0 <= exact - brute <= sqrt(3) G h / 2  (h the sample step in voxels).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/Volume.h"
#include "core/mpr/LineExtreme.h"

namespace cardio {
namespace {

Volume randomVolume(std::uint32_t seed) {
  VolumeGeometry g;
  g.dimensions = {9, 8, 7};
  g.spacing = {1.7, 1.7, 2.5};
  Volume v(g);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> hu(-1000, 1500);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(hu(rng));
  return v;
}

double largestStep(const Volume& v) {
  const auto& n = v.dimensions();
  double g = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (i + 1 < n[0]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i + 1, j, k)));
        if (j + 1 < n[1]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i, j + 1, k)));
        if (k + 1 < n[2]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i, j, k + 1)));
      }
  return g;
}

struct Brute {
  double max = -1e300, min = 1e300, step = 0;
};

// 1000 samples per voxel of index-space length (and both ends).
template <typename Sample>
Brute brute(const double p0[3], const double d[3], double t0, double t1, Sample sample) {
  const double length = (t1 - t0) * std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const long count = std::max(1L, static_cast<long>(std::ceil(length * 1000)));
  Brute b;
  b.step = length / count;
  for (long s = 0; s <= count; ++s) {
    const double t = t0 + (t1 - t0) * s / count;
    const double v = sample(p0[0] + t * d[0], p0[1] + t * d[1], p0[2] + t * d[2]);
    b.max = std::max(b.max, v);
    b.min = std::min(b.min, v);
  }
  return b;
}

double exact(const Volume& v, const double p0[3], const double d[3], double t0, double t1,
             bool maximum, bool nearest) {
  const int n[3] = {v.dimensions()[0], v.dimensions()[1], v.dimensions()[2]};
  const std::ptrdiff_t stride[3] = {1, n[0], std::ptrdiff_t(n[0]) * n[1]};
  const auto voxel = [&](std::ptrdiff_t o) { return double(v.data()[o]); };
  if (nearest)
    return maximum ? lineExtreme<double, true, true>(n, stride, p0, d, t0, t1, voxel)
                   : lineExtreme<double, false, true>(n, stride, p0, d, t0, t1, voxel);
  return maximum ? lineExtreme<double, true, false>(n, stride, p0, d, t0, t1, voxel)
                 : lineExtreme<double, false, false>(n, stride, p0, d, t0, t1, voxel);
}

// Random segments, oblique, axis-aligned and along one axis, some leaving the voxel-centre box
// (the clamped border), some of zero length.
TEST(LineExtreme, TrilinearMatchesAFineSamplingOfTheSameLine) {
  const Volume v = randomVolume(3);
  const double bound = std::sqrt(3.0) * largestStep(v);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> inside(-0.5, 6.5), dir(-1, 1);
  auto sample = [&](double x, double y, double z) { return v.sample(x, y, z); };
  int interior = 0;
  for (int c = 0; c < 400; ++c) {
    double p0[3] = {inside(rng) * 8.5 / 7, inside(rng) * 7.5 / 7, inside(rng)};
    double d[3] = {dir(rng), dir(rng), dir(rng)};
    if (c % 4 == 1) d[0] = d[1] = 0;  // along k, like an axial slab's normal
    if (c % 4 == 2) d[1] = 0;         // in one voxel plane
    const double t1 = c % 50 == 0 ? 0.0 : 2.0 + 3.0 * (c % 3);
    for (bool maximum : {true, false}) {
      const Brute b = brute(p0, d, 0.0, t1, sample);
      const double e = exact(v, p0, d, 0.0, t1, maximum, false);
      const double fine = maximum ? b.max : b.min;
      const double over = maximum ? e - fine : fine - e;
      EXPECT_GE(over, -1e-9) << "case " << c;  // never below what the samples saw
      EXPECT_LE(over, bound * b.step / 2 + 1e-9) << "case " << c;
      interior += over > 1e-6;
    }
  }
  EXPECT_GT(interior, 0);  // extremes between samples do occur, and are found
}

TEST(LineExtreme, NearestTakesEveryVoxelThePathCrosses) {
  const Volume v = randomVolume(4);
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> inside(-0.5, 6.5), dir(-1, 1);
  auto sample = [&](double x, double y, double z) {
    const auto& n = v.dimensions();
    auto at = [](double c, int size) {
      return std::clamp(static_cast<int>(std::floor(c + 0.5)), 0, size - 1);
    };
    return double(v.at(at(x, n[0]), at(y, n[1]), at(z, n[2])));
  };
  for (int c = 0; c < 200; ++c) {
    double p0[3] = {inside(rng), inside(rng), inside(rng)};
    double d[3] = {dir(rng), dir(rng), c % 3 ? dir(rng) : 0};
    const Brute b = brute(p0, d, 0.0, 4.0, sample);
    // Piecewise constant: the fine sampling sees each voxel unless the path clips a corner of
    // its region by less than a sample step, so equality, or the exact one further out.
    EXPECT_GE(exact(v, p0, d, 0.0, 4.0, true, true), b.max);
    EXPECT_LE(exact(v, p0, d, 0.0, 4.0, false, true), b.min);
  }
}

// A cell whose field along its long diagonal peaks inside the cell: the cubic's stationary
// point, not a face, holds the maximum. Corners 0 except c110 = c101 = c011 = 1000: along
// (t, t, t), f = 1000 * 3 t^2 (1 - t), largest at t = 2/3: 1000 * 4/9 = 444.44.
TEST(LineExtreme, FindsTheCubicsPeakInsideACell) {
  VolumeGeometry g;
  g.dimensions = {2, 2, 2};
  Volume v(g, 0);
  v.at(1, 1, 0) = v.at(1, 0, 1) = v.at(0, 1, 1) = 1000;
  const double p0[3] = {0, 0, 0}, d[3] = {1, 1, 1};
  EXPECT_NEAR(exact(v, p0, d, 0, 1, true, false), 4000.0 / 9, 1e-9);
  // The samples of a half-voxel lattice (t = 0, 0.29, 0.58, 0.87: the diagonal is 1.73 voxels)
  // see at most 3 t^2 (1 - t) at t = 0.58, 0.4233, below the peak.
  EXPECT_LT(1000 * 3 * 0.58 * 0.58 * 0.42, 4000.0 / 9 - 20);
  const float pf[3] = {0, 0, 0}, df[3] = {1, 1, 1};
  const int n[3] = {2, 2, 2};
  const std::ptrdiff_t stride[3] = {1, 2, 4};
  EXPECT_NEAR(
      (lineExtreme<float, true, false>(n, stride, pf, df, 0.f, 1.f,
                                       [&](std::ptrdiff_t o) { return float(v.data()[o]); })),
      4000.0 / 9, 1e-3);
}

}  // namespace
}  // namespace cardio
