#include <gtest/gtest.h>

#include <cmath>

#include "bench/MatchedError.h"
#include "bench/RaycastBenchmark.h"

using namespace cardio;

namespace {

BenchmarkRecord rec(const std::string& mapper, double step, double ms, double rmse,
                    double maxErr = 10) {
  BenchmarkRecord r;
  r.dataset = "phantom";
  r.mapper = mapper;
  r.step = step;
  r.ms = ms;
  r.rmse = rmse;
  r.maxErr = maxErr;
  return r;
}

// A mapper whose RMSE is 2 * step^2 and whose fps is 10 / step: straight lines in log-log, so
// the interpolation must land on the closed form fps(E) = 10 / sqrt(E / 2).
std::vector<BenchmarkRecord> powerLaw(const std::string& mapper, double fpsScale) {
  std::vector<BenchmarkRecord> out;
  for (double step : {2.0, 1.0, 0.5, 0.25})
    out.push_back(rec(mapper, step, 1000.0 / (fpsScale / step), 2 * step * step, 40 * step));
  return out;
}

}  // namespace

TEST(MatchedError, InterpolatesFpsAtTheBoundOnAPowerLaw) {
  const auto rs = powerLaw("hwrc", 10);
  const auto p = pointAtError(rs, "phantom", "hwrc", 1.0);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->bracketed);
  EXPECT_DOUBLE_EQ(p->rmse, 1.0);
  EXPECT_NEAR(p->step, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(p->fps, 10 / std::sqrt(0.5), 1e-9);
  EXPECT_DOUBLE_EQ(p->maxErr, 20);  // the step-0.5 record, the coarsest within the bound
  const auto b = bracketError(rs, "phantom", "hwrc", 1.0);
  EXPECT_DOUBLE_EQ(b->within.step, 0.5);
  EXPECT_DOUBLE_EQ(b->outside->step, 1.0);
}

TEST(MatchedError, TheCoarsestStepWithinTheBoundIsTakenAsMeasured) {
  const auto rs = powerLaw("hwrc", 10);
  const auto p = pointAtError(rs, "phantom", "hwrc", 9.0);  // step 2 (RMSE 8) already meets it
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->bracketed);
  EXPECT_DOUBLE_EQ(p->fps, 5.0);
  EXPECT_DOUBLE_EQ(p->rmse, 8.0);
  EXPECT_FALSE(pointAtError(rs, "phantom", "hwrc", 0.1));
  EXPECT_FALSE(pointAtError(rs, "head", "hwrc", 1.0));
}

TEST(MatchedError, RatioAtEqualErrorIsTheFpsScaleRatio) {
  auto rs = powerLaw("hwrc", 30);
  for (const auto& r : powerLaw("vtk-gpu", 10)) rs.push_back(r);
  const auto m = matchedRatio(rs, "phantom", "hwrc", "vtk-gpu", 0.3);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->ratio, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(m->rmse, 0.3);
  EXPECT_TRUE(m->notReaching.empty());
}

TEST(MatchedError, AMapperOnAFloorIsComparedAtTheTightestCommonError) {
  auto rs = powerLaw("softrc", 10);
  // vtk-cpu never gets below 7.5: its plateau steps count within kFloorMargin of the floor.
  for (const auto& r :
       {rec("vtk-cpu", 2, 50, 12), rec("vtk-cpu", 1, 80, 7.6), rec("vtk-cpu", 0.5, 160, 7.5, 99)})
    rs.push_back(r);
  EXPECT_FALSE(pointAtError(rs, "phantom", "vtk-cpu", 1.0));
  const auto error = comparisonError(rs, "phantom", "softrc", "vtk-cpu", 1.0);
  ASSERT_TRUE(error);
  EXPECT_DOUBLE_EQ(*error, 7.5 * (1 + kFloorMargin));
  const auto m = matchedRatio(rs, "phantom", "softrc", "vtk-cpu", 1.0);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->notReaching.size(), 1u);
  EXPECT_EQ(m->notReaching[0], "vtk-cpu");
  // softrc at 7.65, between its steps 2 (RMSE 8) and 1 (RMSE 2), on its power law.
  EXPECT_TRUE(m->pointA.bracketed);
  EXPECT_DOUBLE_EQ(m->pointA.rmse, 7.65);
  EXPECT_NEAR(m->pointA.fps, 10 / std::sqrt(7.65 / 2), 1e-9);
  // vtk-cpu's step 1 (7.6) is within 7.65: interpolated towards step 2 (12), just above 12.5 fps.
  EXPECT_TRUE(m->pointB.bracketed);
  EXPECT_GT(m->pointB.fps, 12.5);
  EXPECT_LT(m->pointB.fps, 13.0);
  EXPECT_NEAR(m->ratio, m->pointA.fps / m->pointB.fps, 1e-12);
  EXPECT_FALSE(matchedRatio(rs, "phantom", "softrc", "hwrc", 1.0));
}

TEST(MatchedError, SettingsShowWhatEachMapperRunsWith) {
  RaycastSuiteConfig c;
  EXPECT_EQ(mapperSettings("hwrc", c).jitter, "on");
  EXPECT_DOUBLE_EQ(mapperSettings("hwrc", c).earlyTermination, 1 - 1 / 255.0);
  c.jitter = false;
  c.earlyTermination = 0.99;
  EXPECT_EQ(mapperSettings("softrc", c).jitter, "off");
  EXPECT_EQ(mapperSettings("vtk-gpu", c).jitter, "off");
  // VTK's fixed termination does not follow the request; 3dtm has none.
  EXPECT_DOUBLE_EQ(mapperSettings("vtk-gpu", c).earlyTermination, 1 - 1 / 255.0);
  EXPECT_DOUBLE_EQ(mapperSettings("vtk-cpu", c).earlyTermination, 1 - 255 / 32767.0);
  EXPECT_EQ(mapperSettings("3dtm", c).jitter, "none");
  EXPECT_DOUBLE_EQ(mapperSettings("3dtm", c).earlyTermination, 1.0);
}
