// The dynamic multiresolution rule (core/raycast/VoiStepPolicy, paper 3.4): sample schedules along
// a ray against hand-computed ones, the context adjustments' length factors, the VOI span against a
// point-by-point box test, the fraction presets and the errors on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/raycast/VoiStepPolicy.h"

namespace cardio {
namespace {

struct Sample {
  double t;
  double lengthFactor;  // of the segment ending here (1 for the first point)
};

// RENDERING.md's schedule (p0 = 0, p_i = (i − 1 + j)·step, the last point the exit) walked with
// the policy's steps, as SOFTRC and HWRC walk it (without empty-space leaps).
std::vector<Sample> schedule(const VoiStepPolicy& policy, const Vec3& origin, const Vec3& dir,
                             double length, double step, double jitter) {
  const RayInterval voi = policy.span(origin, dir);
  auto pointAt = [&](long i) { return std::min(i == 0 ? 0.0 : (i - 1 + jitter) * step, length); };
  std::vector<Sample> out{{0.0, 1.0}};
  for (long i = 0; out.back().t < length;) {
    const int points = policy.advance(VoiStepPolicy::inside(voi, pointAt(i)),
                                      VoiStepPolicy::inside(voi, pointAt(i + policy.n())));
    i += points;
    out.push_back({pointAt(i), policy.lengthFactor(points)});
  }
  return out;
}

// A VOI covering x in [8, 12] around the x axis.
VoiStepPolicy slab(int n, MultiresAdjust adjust = MultiresAdjust::Exact, double lambda = 1.9) {
  return VoiStepPolicy({8, -1, -1}, {12, 1, 1}, n, adjust, lambda);
}

TEST(VoiStepPolicy, ScheduleAlongARayThroughTheVoiMatchesTheHandComputedOne) {
  // step 1 mm, jitter 0.5: points at 0, 0.5, 1.5, 2.5, ..., the exit at 20. n = 3: large steps
  // of 3 points until the point 3 ahead (8.5) is in the VOI, small steps while the point or the
  // one 3 ahead is in it (up to 11.5 -> 12.5), then large steps again, the last cut at the exit.
  const auto s = schedule(slab(3), {0, 0, 0}, {1, 0, 0}, 20.0, 1.0, 0.5);
  const std::vector<double> t{0, 2.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5, 12.5, 15.5, 18.5, 20};
  const std::vector<bool> large{false, true,  true,  false, false, false, false,
                                false, false, false, true,  true,  true};
  ASSERT_EQ(s.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_DOUBLE_EQ(s[k].t, t[k]) << "point " << k;
    EXPECT_EQ(s[k].lengthFactor != 1.0 || large[k], large[k]) << "point " << k;
  }
}

TEST(VoiStepPolicy, ScheduleWithNTwoAndNoJitterStaysOnTheSmallStepGrid) {
  // step 0.5, no jitter: p1 = p0 = 0, p2 = 0.5, p3 = 1.0, ...; n = 2 over a 10 mm ray with the
  // VOI at [8, 12]: large steps p0 -> p2 -> p4 ... up to 7.5 (its point 2 ahead, 8.5, is in the
  // VOI), small steps from there. The first large step spans p1 = p0, so it is 0.5 mm long.
  const auto s = schedule(slab(2, MultiresAdjust::None), {0, 0, 0}, {1, 0, 0}, 10.0, 0.5, 0.0);
  std::vector<double> t;
  for (const Sample& x : s) t.push_back(x.t);
  const std::vector<double> expected{0,   0.5, 1.5, 2.5, 3.5, 4.5, 5.5,
                                     6.5, 7.5, 8.0, 8.5, 9.0, 9.5, 10.0};
  EXPECT_EQ(t, expected);
  for (std::size_t k = 1; k < s.size(); ++k)
    EXPECT_DOUBLE_EQ(s[k].lengthFactor, k <= 8 ? 0.5 : 1.0) << "point " << k;
}

TEST(VoiStepPolicy, RayMissingTheVoiTakesOnlyLargeSteps) {
  const auto s = schedule(slab(4), {0, 5, 0}, {1, 0, 0}, 20.0, 1.0, 0.0);
  const std::vector<double> t{0, 3, 7, 11, 15, 19, 20};
  ASSERT_EQ(s.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_DOUBLE_EQ(s[k].t, t[k]);
}

TEST(VoiStepPolicy, LengthFactorsOfTheThreeAdjustments) {
  EXPECT_DOUBLE_EQ(slab(3, MultiresAdjust::Exact).lengthFactor(3), 1.0);
  EXPECT_DOUBLE_EQ(slab(3, MultiresAdjust::None).lengthFactor(3), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(slab(3, MultiresAdjust::Lambda, 1.9).lengthFactor(3), 1.9 / 3.0);
  // lambda = 1 is none, lambda = n is exact; a small step is never adjusted.
  EXPECT_DOUBLE_EQ(slab(4, MultiresAdjust::Lambda, 1.0).lengthFactor(4),
                   slab(4, MultiresAdjust::None).lengthFactor(4));
  EXPECT_DOUBLE_EQ(slab(4, MultiresAdjust::Lambda, 4.0).lengthFactor(4), 1.0);
  for (auto a : {MultiresAdjust::Exact, MultiresAdjust::Lambda, MultiresAdjust::None})
    EXPECT_DOUBLE_EQ(slab(3, a).lengthFactor(1), 1.0);
}

TEST(VoiStepPolicy, SpanAgreesWithAPointByPointBoxTest) {
  const VoiStepPolicy p({-3, 2, 5}, {4, 6, 9}, 3, MultiresAdjust::Exact);
  const Vec3 origin{-10, -4, 1};
  const Vec3 dir{0.7, 0.5, 0.51};
  const RayInterval span = p.span(origin, dir);
  ASSERT_LT(span.enter, span.exit);
  int insideCount = 0;
  for (double t = -5; t < 40; t += 0.01) {
    const Vec3 q{origin[0] + t * dir[0], origin[1] + t * dir[1], origin[2] + t * dir[2]};
    bool in = true;
    for (int a = 0; a < 3; ++a) in = in && q[a] >= p.low()[a] && q[a] <= p.high()[a];
    if (std::abs(t - span.enter) > 1e-9 && std::abs(t - span.exit) > 1e-9) {
      EXPECT_EQ(VoiStepPolicy::inside(span, t), in) << "t = " << t;
    }
    insideCount += in;
  }
  EXPECT_GT(insideCount, 100);
  // Parallel to a face and outside its slab: never inside.
  const RayInterval miss = p.span({0, 0, 7}, {1, 0, 0});
  EXPECT_FALSE(VoiStepPolicy::inside(miss, 0.0));
  EXPECT_FALSE(VoiStepPolicy::inside(miss, 3.0));
}

TEST(VoiStepPolicy, CentredBoxHoldsTheFractionOfTheVolume) {
  VolumeGeometry g;
  g.dimensions = {101, 51, 26};
  g.spacing = {0.5, 1.0, 2.0};
  g.origin = {10, -20, 5};
  const auto [low, high] = VoiStepPolicy::centredBox(g, 0.3);
  double volume = 1;
  for (int a = 0; a < 3; ++a) volume *= (high[a] - low[a]) / 50.0;  // every axis spans 50 mm
  EXPECT_NEAR(volume, 0.3, 1e-12);
  EXPECT_NEAR(0.5 * (low[0] + high[0]), 35.0, 1e-12);
  EXPECT_NEAR(0.5 * (low[1] + high[1]), 5.0, 1e-12);
  EXPECT_NEAR(0.5 * (low[2] + high[2]), 30.0, 1e-12);
  const auto [l1, h1] = VoiStepPolicy::centredBox(g, 1.0);
  EXPECT_NEAR(l1[0], 10.0, 1e-12);
  EXPECT_NEAR(h1[2], 55.0, 1e-12);
}

TEST(VoiStepPolicy, ParsesCornersInAnyOrderAndFractions) {
  VolumeGeometry g;
  g.dimensions = {11, 11, 11};
  const auto [low, high] = VoiStepPolicy::parseVoi("5,-1,2.5,1,3,0", g);
  EXPECT_EQ(low, (Vec3{1, -1, 0}));
  EXPECT_EQ(high, (Vec3{5, 3, 2.5}));
  const auto [fl, fh] = VoiStepPolicy::parseVoi("0.125", g);  // half of every side
  EXPECT_NEAR(fl[0], 2.5, 1e-12);
  EXPECT_NEAR(fh[0], 7.5, 1e-12);
  for (const char* bad : {"", "0", "1.5", "-0.2", "1,2", "1,2,3,4,5,x", "1,2,3,4,5,6,", "abc",
                          "1,2,3,4,5,6,7", "nan", "0.3mm"})
    EXPECT_THROW(VoiStepPolicy::parseVoi(bad, g), std::invalid_argument) << bad;
  try {
    VoiStepPolicy::parseVoi("1,2", g);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'1,2'"), std::string::npos) << e.what();
  }
}

TEST(VoiStepPolicy, RefusesBadSettings) {
  EXPECT_THROW(VoiStepPolicy({0, 0, 0}, {1, 1, 1}, 1, MultiresAdjust::Exact),
               std::invalid_argument);
  EXPECT_THROW(VoiStepPolicy({0, 0, 0}, {1, 1, 1}, 3, MultiresAdjust::Lambda, 0.0),
               std::invalid_argument);
  EXPECT_THROW(VoiStepPolicy({0, 0, 0}, {1, 1, 1}, 3, MultiresAdjust::Lambda, NAN),
               std::invalid_argument);
  EXPECT_THROW(VoiStepPolicy({2, 0, 0}, {1, 1, 1}, 3, MultiresAdjust::Exact),
               std::invalid_argument);
  EXPECT_THROW(VoiStepPolicy({0, 0, 0}, {1, INFINITY, 1}, 3, MultiresAdjust::Exact),
               std::invalid_argument);
  EXPECT_THROW(parseMultiresAdjust("uniform"), std::invalid_argument);
  for (auto a : {MultiresAdjust::Exact, MultiresAdjust::Lambda, MultiresAdjust::None})
    EXPECT_EQ(parseMultiresAdjust(multiresAdjustName(a)), a);
}

}  // namespace
}  // namespace cardio
