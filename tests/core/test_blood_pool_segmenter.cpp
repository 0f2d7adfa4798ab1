// Blood-pool segmentation on partial-volume voxelised solids of known volume: the histogram
// threshold, the partial-volume sum, the leak guard at a narrow neck (and no cut at a wide one),
// papillary muscles in or out, and seeds near or away from the pool.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/BloodPoolSegmenter.h"
#include "core/phantom/PhantomVoxeliser.h"

namespace {

using namespace cardio;

constexpr double kBlood = 400, kMyocardium = 100, kPi = 3.14159265358979323846;

double ballMl(double r) { return 4.0 / 3 * kPi * r * r * r / 1000; }

// Blood solids in myocardium, voxelised with partial volume on an n^3 grid of 1 mm voxels.
Volume voxelise(std::vector<PhantomSolid> blood, int n) {
  VolumeGeometry g;
  g.dimensions = {n, n, n};
  g.spacing = {1, 1, 1};
  for (int a = 0; a < 3; ++a) g.origin[a] = -0.5 * (n - 1);
  std::vector<PhantomSolid> solids{
      PhantomSolid::ellipsoid({0, 0, 0}, identityMatrix(), {1e3, 1e3, 1e3}, kMyocardium)};
  for (auto& s : blood) solids.push_back(std::move(s));
  Volume v(g);
  std::vector<float> slice(static_cast<std::size_t>(n) * n);
  const PhantomVoxeliser voxeliser(solids, g);
  for (int k = 0; k < n; ++k) {
    voxeliser.slice(k, slice.data());
    for (std::size_t i = 0; i < slice.size(); ++i)
      v.data()[k * slice.size() + i] = static_cast<int16_t>(std::lround(slice[i]));
  }
  return v;
}

PhantomSolid ball(const Vec3& c, double r, double hu = kBlood) {
  return PhantomSolid::ellipsoid(c, identityMatrix(), {r, r, r}, hu);
}

TEST(BloodThreshold, HalfWayBetweenTheBloodAndMyocardiumPeaks) {
  const Volume v = voxelise({ball({0, 0, 0}, 15)}, 64);
  const BloodThreshold t = BloodThreshold::fromNeighbourhood(v, {1, -2, 0});
  EXPECT_NEAR(t.bloodHu(), kBlood, 2);
  EXPECT_NEAR(t.myocardiumHu(), kMyocardium, 2);
  EXPECT_NEAR(t.thresholdHu(), 250, 2);
  EXPECT_DOUBLE_EQ(t.bloodFraction(1000), 1);
  EXPECT_DOUBLE_EQ(t.bloodFraction(-50), 0);
  EXPECT_NEAR(BloodThreshold(400, 100).bloodFraction(175), 0.25, 1e-12);
}

TEST(BloodThreshold, RefusesSeedsOutsideTheVolumeOrOutsideContrast) {
  const Volume v = voxelise({ball({0, 0, 0}, 15)}, 64);
  EXPECT_THROW(BloodThreshold::fromNeighbourhood(v, {0, 0, 40}), std::invalid_argument);
  try {
    BloodThreshold::fromNeighbourhood(v, {0, 0, 25});
    FAIL() << "a seed in myocardium was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not in a contrast-filled chamber"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(BloodThreshold(300, 250), std::invalid_argument);  // no contrast
}

TEST(BloodPoolSegmenter, PartialVolumeSumGivesTheBallsVolume) {
  const Volume v = voxelise({ball({0.3, -0.2, 0.1}, 15)}, 64);
  const BloodPool p = BloodPoolSegmenter(BloodThreshold(kBlood, kMyocardium)).segment(v, {0, 0, 0});
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.volumeMl, ballMl(15), 0.003 * ballMl(15));
  EXPECT_NEAR(p.inscribedRadiusMm, 15, 1.0);
  EXPECT_EQ(p.cutOffMl, 0);
}

TEST(BloodPoolSegmenter, LeakGuardCutsANarrowNeckButNotAWideOne) {
  const Vec3 a{-20, 0, 0}, b{20, 0, 0};
  const BloodPoolSegmenter segmenter(BloodThreshold(kBlood, kMyocardium));
  // Neck radius 3 mm between balls of 15 and 12 mm: 3 < 0.7 * 12, cut.
  const Volume narrow = voxelise(
      {ball(a, 15), ball(b, 12), PhantomSolid::capsule({-8, 0, 0}, {8, 0, 0}, 3, kBlood)}, 96);
  const BloodPool left = segmenter.segment(narrow, a);
  EXPECT_NEAR(left.volumeMl, ballMl(15), 0.025 * ballMl(15));
  EXPECT_NEAR(left.cutOffMl, ballMl(12), 0.1 * ballMl(12));
  const BloodPool right = segmenter.segment(narrow, b);
  EXPECT_NEAR(right.volumeMl, ballMl(12), 0.04 * ballMl(12));
  // Neck radius 10 mm: 10 > 0.7 * 12, one pool.
  const PhantomSolid wide = PhantomSolid::capsule({-8, 0, 0}, {8, 0, 0}, 10, kBlood);
  const BloodPool joined = segmenter.segment(voxelise({ball(a, 15), ball(b, 12), wide}, 96), a);
  EXPECT_GT(joined.volumeMl, ballMl(15) + ballMl(12));
  EXPECT_EQ(joined.cutOffMl, 0);
}

TEST(BloodPoolSegmenter, PapillaryMusclesInOrOutOfThePool) {
  const Volume v = voxelise({ball({0, 0, 0}, 15), ball({0, 2, 3}, 4, kMyocardium)}, 64);
  const BloodThreshold t(kBlood, kMyocardium);
  BloodPoolOptions out;
  out.papillaryInPool = false;
  const double in = BloodPoolSegmenter(t).segment(v, {0, -8, 0}).volumeMl;
  const double excluded = BloodPoolSegmenter(t, out).segment(v, {0, -8, 0}).volumeMl;
  EXPECT_NEAR(in, ballMl(15), 0.003 * ballMl(15));
  EXPECT_NEAR(excluded, ballMl(15) - ballMl(4), 0.003 * ballMl(15));
}

TEST(BloodPoolSegmenter, SeedsNearThePoolMoveIntoItAndFarSeedsFindNothing) {
  const Volume v = voxelise({ball({0, 0, 0}, 12)}, 64);
  const BloodPoolSegmenter segmenter(BloodThreshold(kBlood, kMyocardium));
  EXPECT_TRUE(segmenter.segment(v, {0, 0, 15}).found);   // 3 mm outside the wall
  EXPECT_FALSE(segmenter.segment(v, {0, 0, 25}).found);  // 13 mm outside
  EXPECT_THROW(segmenter.segment(v, {0, 0, 40}), std::invalid_argument);
}

}  // namespace
