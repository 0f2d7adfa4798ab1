// The separable distance transform against brute force on an anisotropic grid, and the
// periodic fit against curves it must reproduce exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/analysis/DistanceTransform.h"
#include "core/analysis/PeriodicFit.h"

namespace {

using namespace cardio;

TEST(DistanceTransform, MatchesBruteForceOnAnAnisotropicGrid) {
  const std::array<int, 3> dims{13, 9, 7};
  const Vec3 spacing{0.4, 0.7, 1.3};
  std::mt19937 random(7);
  std::vector<std::uint8_t> mask(13 * 9 * 7);
  for (auto& m : mask) m = random() % 5 != 0;  // mostly inside, scattered outside voxels
  const std::vector<float> D = DistanceTransform::compute(mask, dims, spacing);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (int c = 0; c < dims[2]; ++c)
          for (int b = 0; b < dims[1]; ++b)
            for (int a = 0; a < dims[0]; ++a)
              if (!mask[(c * dims[1] + b) * dims[0] + a])
                best = std::min(best, std::hypot((a - i) * spacing[0], (b - j) * spacing[1],
                                                 (c - k) * spacing[2]));
        const std::size_t n = (k * dims[1] + j) * dims[0] + i;
        if (!mask[n]) best = 0;
        ASSERT_NEAR(D[n], best, 1e-4) << i << " " << j << " " << k;
      }
}

TEST(DistanceTransform, AllInsideIsInfinitelyFar) {
  const std::vector<float> D =
      DistanceTransform::compute(std::vector<std::uint8_t>(8, 1), {2, 2, 2}, {1, 1, 1});
  for (float d : D) EXPECT_TRUE(std::isinf(d));
}

TEST(PeriodicFit, ReproducesALowOrderCurveAndItsExtremes) {
  auto curve = [](double t) {
    return 100 + 30 * std::cos(2 * M_PI * t) - 10 * std::sin(4 * M_PI * t);
  };
  std::vector<double> t, v;
  for (int k = 0; k < 10; ++k) {
    t.push_back(k / 10.0);
    v.push_back(curve(k / 10.0));
  }
  const PeriodicFit fit(t, v);
  EXPECT_EQ(fit.harmonics(), 3);
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 1000; ++k) {
    const double x = k / 1000.0;
    EXPECT_NEAR(fit(x), curve(x), 1e-9);
    lo = std::min(lo, curve(x));
    hi = std::max(hi, curve(x));
  }
  EXPECT_NEAR(fit.minimum(), lo, 1e-3);
  EXPECT_NEAR(fit.maximum(), hi, 1e-3);
}

TEST(PeriodicFit, FewSamplesInterpolateAndTooFewAreRefused) {
  const PeriodicFit fit({0, 0.2, 0.4, 0.6, 0.8}, {5, 3, 1, 2, 4});
  EXPECT_EQ(fit.harmonics(), 2);  // 5 coefficients through 5 samples
  EXPECT_NEAR(fit(0.4), 1, 1e-9);
  EXPECT_NEAR(fit(0.8), 4, 1e-9);
  EXPECT_THROW(PeriodicFit({0, 0.5}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(PeriodicFit({0, 0.3, 0.6}, {1, 2}), std::invalid_argument);
}

}  // namespace
