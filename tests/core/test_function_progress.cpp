// What the viewer's function panel takes from VentricularFunction: the per-phase masks (whose
// fractions sum to the reported volume), the phases counted as they finish, and a cancel.
#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>

#include "core/analysis/ChamberSeedFinder.h"
#include "core/phantom/HeartPhantom.h"
#include "core/analysis/VentricularFunction.h"

namespace cardio {
namespace {

struct Study {
  PhaseSeries series;
  Vec3 seed;
};

const Study& study() {
  static const Study s = [] {
    PhaseSeries series = HeartPhantom(PhantomOptions::parse("size=96,phases=4")).generate();
    const auto seed = ChamberSeedFinder(series.phase(0).volume).seed("lv");
    if (!seed) throw std::logic_error("the phantom's LV is not found");
    return Study{std::move(series), *seed};
  }();
  return s;
}

TEST(FunctionProgress, MasksSumToTheVolumesAndPhasesAreCounted) {
  BloodPoolOptions options;
  options.keepMask = true;
  FunctionProgress progress;
  const ChamberFunction f =
      VentricularFunction::measure(study().series, study().seed, options, &progress);
  EXPECT_EQ(progress.phasesDone.load(), 4u);
  ASSERT_EQ(f.masks.size(), 4u);
  const Vec3& s = study().series.geometry().spacing;
  const double voxelMl = s[0] * s[1] * s[2] / 1000;
  for (std::size_t k = 0; k < 4; ++k) {
    const BloodPoolMask& m = f.masks[k];
    ASSERT_EQ(m.fraction.size(), static_cast<std::size_t>(m.dims[0]) * m.dims[1] * m.dims[2]);
    const double sum = std::accumulate(m.fraction.begin(), m.fraction.end(), 0.0);
    EXPECT_NEAR(sum * voxelMl, f.volumesMl[k], 1e-6 * f.volumesMl[k]) << k;
    for (float v : m.fraction) ASSERT_TRUE(v >= 0 && v <= 1);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(m.lo[a], 0);
      EXPECT_LE(m.lo[a] + m.dims[a], study().series.geometry().dimensions[a]);
    }
  }
  // Without keepMask: the same numbers, no masks.
  const ChamberFunction plain = VentricularFunction::measure(study().series, study().seed);
  EXPECT_TRUE(plain.masks.empty());
  EXPECT_EQ(plain.volumesMl, f.volumesMl);
}

TEST(FunctionProgress, ACancelStopsTheMeasurement) {
  FunctionProgress progress;
  progress.cancel = true;
  EXPECT_THROW(VentricularFunction::measure(study().series, study().seed, {}, &progress),
               FunctionCancelled);
  EXPECT_LT(progress.phasesDone.load(), 4u);
}

}  // namespace
}  // namespace cardio
