// Ventricular function on the phantom against its exact chamber volumes: every phase within
// 3 %, EF within 2 percentage points, for the LV and the RV, with noise on and off, over
// requested EFs of 30-70 % and several heart rates, at isotropic and at anisotropic
// (0.78 x 0.78 x 1.5 mm, twice the paper's 0.39 x 0.39 x 0.75) spacing; automatic seeds land in
// the right chamber; the leak guard holds with the aortic valve open. Small phantoms keep it
// fast; docs/FUNCTION.md has the full-size sweep.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/analysis/ChamberSeedFinder.h"
#include "core/phantom/HeartPhantom.h"
#include "core/analysis/VentricularFunction.h"

namespace {

using namespace cardio;

double truthEf(const std::vector<double>& v) {
  const double hi = *std::max_element(v.begin(), v.end());
  return (hi - *std::min_element(v.begin(), v.end())) / hi;
}

void expectMatchesTruth(const ChamberFunction& f, const std::vector<double>& truth,
                        const std::string& what) {
  ASSERT_EQ(f.volumesMl.size(), truth.size()) << what;
  for (std::size_t k = 0; k < truth.size(); ++k)
    EXPECT_NEAR(f.volumesMl[k], truth[k], 0.03 * truth[k]) << what << " phase " << k;
  EXPECT_NEAR(f.ef, truthEf(truth), 0.02) << what;
  EXPECT_NEAR(f.svMl, f.edvMl - f.esvMl, 1e-9);
  EXPECT_EQ(f.volumesMl[f.phaseEd], f.edvMl);
  EXPECT_EQ(f.volumesMl[f.phaseEs], f.esvMl);
}

TEST(VentricularFunction, PhantomSweepWithAutomaticSeeds) {
  for (const std::string spec : {"size=96,phases=5,ef=30,noise=0", "size=96,phases=5,ef=70,hr=100",
                                 "size=96,phases=5,ef=45,hr=50"}) {
    const HeartPhantom phantom(PhantomOptions::parse(spec));
    const PhaseSeries series = phantom.generate();
    const PhantomTruth truth = phantom.truth();
    const ChamberSeedFinder finder(series.phase(0).volume);
    for (const std::string chamber : {"LV", "RV"}) {
      const auto seed = finder.seed(chamber == "LV" ? "lv" : "rv");
      ASSERT_TRUE(seed) << spec << " " << chamber;
      EXPECT_TRUE(phantom.anatomy(0).chamber(chamber).cavity.contains(*seed))
          << spec << ": the " << chamber << " seed is not in the " << chamber;
      if (chamber == "LV") {  // the LV cavity's widest ball at end-diastole: radius 25 mm
        double widest = 0;
        for (const auto& pool : finder.pools())
          if (!pool.touchesEdge) widest = std::max(widest, pool.radiusMm);
        EXPECT_NEAR(widest, 25, 2.5) << spec;
      }
      const ChamberFunction f = VentricularFunction::measure(series, *seed);
      expectMatchesTruth(f, truth.chamberMl.at(chamber), spec + " " + chamber);
      EXPECT_EQ(f.phaseEd, 0u);
      EXPECT_EQ(f.phaseEs, 2u);  // 40 %, inside the phantom's end-systolic plateau
      EXPECT_NEAR(
          f.thresholdHu,
          0.5 * (phantom.anatomy(0).chamber(chamber).bloodHu + PhantomAnatomy::kMyocardiumHu), 5);
    }
  }
}

TEST(VentricularFunction, AnisotropicSpacingWithSeedsInMillimetres) {
  // The anatomy does not depend on the grid, so seeds found on a coarse phantom serve a fine one.
  const ChamberSeedFinder finder(
      HeartPhantom(PhantomOptions::parse("size=96,phases=1")).generate().phase(0).volume);
  const HeartPhantom phantom(
      PhantomOptions::parse("dims=180x180x100,spacing=0.78x0.78x1.5,phases=5,ef=60"));
  const PhaseSeries series = phantom.generate();
  for (const std::string chamber : {"LV", "RV"}) {
    const ChamberFunction f =
        VentricularFunction::measure(series, *finder.seed(chamber == "LV" ? "lv" : "rv"));
    expectMatchesTruth(f, phantom.truth().chamberMl.at(chamber), "anisotropic " + chamber);
  }
}

TEST(VentricularFunction, LeakGuardHoldsWithTheAorticValveOpen) {
  const HeartPhantom phantom(PhantomOptions::parse("size=96,phases=5,lvot=open"));
  const PhaseSeries series = phantom.generate();
  const auto seed = ChamberSeedFinder(series.phase(0).volume).seed("lv");
  ASSERT_TRUE(seed);
  const ChamberFunction f = VentricularFunction::measure(series, *seed);
  expectMatchesTruth(f, phantom.truth().chamberMl.at("LV"), "open aortic valve");
  // At 20 % of R-R (ejection) the pool ran on into the aorta, and the guard cut it there.
  EXPECT_GT(f.cutOffMl[1], 100);
  EXPECT_EQ(f.cutOffMl[0], 0);  // valve closed at end-diastole
}

TEST(VentricularFunction, PeriodicFitStandsBesideTheSampledEf) {
  const HeartPhantom phantom(PhantomOptions::parse("size=96,phases=10,noise=0"));
  const PhaseSeries series = phantom.generate();
  const ChamberFunction f =
      VentricularFunction::measure(series, *ChamberSeedFinder(series.phase(0).volume).seed("lv"));
  EXPECT_EQ(f.fitHarmonics, 3);
  // Three harmonics through a curve with a flat end-systolic plateau overshoot its extremes
  // a little; the fit's EF stays close to the sampled one.
  EXPECT_NEAR(f.efFit, f.ef, 0.06);
  EXPECT_NEAR(f.ef, 0.60, 0.02);
}

TEST(VentricularFunction, SeedFinderFindsNoChamberWithoutContrast) {
  // The phantom with blood at soft-tissue values: a chest with no contrast-filled pool.
  VolumeGeometry g;
  g.dimensions = {48, 48, 48};
  g.spacing = {2, 2, 2};
  Volume v(g, 40);
  EXPECT_FALSE(ChamberSeedFinder(v).seed("lv"));
  EXPECT_FALSE(ChamberSeedFinder(v).seed("rv"));
  EXPECT_THROW(ChamberSeedFinder(v).seed("la"), std::invalid_argument);
}

}  // namespace
