#include <gtest/gtest.h>

#include <cmath>

#include "core/PhaseSeries.h"

using namespace cardio;

static VolumeGeometry cube(int n, double spacing = 1.0) {
  VolumeGeometry g;
  g.dimensions = {n, n, n};
  g.spacing = {spacing, spacing, spacing};
  return g;
}

TEST(VolumeGeometry, WorldVoxelRoundTripWithObliqueDirection) {
  VolumeGeometry g = cube(4);
  g.spacing = {0.35, 0.35, 1.25};
  g.origin = {10, -20, 5};
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.direction = Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  const Vec3 ijk{1.5, 2.25, 3.0};
  const Vec3 w = g.voxelToWorld(ijk);
  const Vec3 back = g.worldToVoxel(w);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(back[a], ijk[a], 1e-12);
  EXPECT_NEAR(w[2], 5 + 3.0 * 1.25, 1e-12);
  EXPECT_NO_THROW(g.validate("oblique"));
  g.direction[0][0] = 2;
  EXPECT_THROW(g.validate("skewed"), std::invalid_argument);
}

TEST(VolumeGeometry, RejectsImpossibleDimensionsAndSpacing) {
  VolumeGeometry g = cube(4);
  g.dimensions[1] = 0;
  EXPECT_THROW(g.validate("x"), std::invalid_argument);
  g = cube(4);
  g.spacing[2] = -1;
  EXPECT_THROW(g.validate("x"), std::invalid_argument);
}

TEST(Volume, TrilinearSampleInterpolates) {
  Volume v(cube(2), 0);
  v.at(1, 0, 0) = 100;
  EXPECT_DOUBLE_EQ(v.sample(0.5, 0, 0), 50);
  EXPECT_DOUBLE_EQ(v.sample(0.5, 0.5, 0.5), 12.5);
  EXPECT_DOUBLE_EQ(v.sample(7, 0, 0), 100);  // clamped to the edge
  EXPECT_EQ(v.range().second, 100);
}

TEST(PhaseSeries, RefusesPhasesWithDifferentGeometry) {
  PhaseSeries s(800);
  s.add(Volume(cube(4)), 0, "phase 0");
  EXPECT_THROW(s.add(Volume(cube(5)), 10, "phase 1"), std::invalid_argument);
  EXPECT_THROW(s.add(Volume(cube(4, 0.5)), 10, "phase 1"), std::invalid_argument);
  EXPECT_THROW(s.add(Volume(cube(4)), 0, "phase 1"), std::invalid_argument);    // not increasing
  EXPECT_THROW(s.add(Volume(cube(4)), 100, "phase 1"), std::invalid_argument);  // out of range
  s.add(Volume(cube(4)), 10, "phase 1");
  EXPECT_EQ(s.size(), 2u);
  EXPECT_THROW(PhaseSeries(-5), std::invalid_argument);
}

TEST(PhaseSeries, BracketWrapsAroundTheCycle) {
  PhaseSeries s;
  for (int k = 0; k < 10; ++k) s.add(Volume(cube(2)), 10.0 * k);
  auto b = s.bracket(0.25);
  EXPECT_EQ(b.first, 2u);
  EXPECT_EQ(b.second, 3u);
  EXPECT_NEAR(b.weight, 0.5, 1e-12);
  b = s.bracket(0.95);
  EXPECT_EQ(b.first, 9u);
  EXPECT_EQ(b.second, 0u);
  EXPECT_NEAR(b.weight, 0.5, 1e-12);
  b = s.bracket(0.3);
  EXPECT_EQ(b.first, 3u);
  EXPECT_NEAR(b.weight, 0.0, 1e-12);
}
