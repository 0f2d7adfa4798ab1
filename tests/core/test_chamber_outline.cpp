// The chamber's outline on an MPR plane: a ball of partial-volume fractions (0.5 at radius R)
// cut by planes at known offsets gives circles of radius sqrt(R^2 - d^2), in any orientation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/ChamberOutline.h"

namespace cardio {
namespace {

constexpr double kRadius = 12;

// A ball of radius kRadius around (2, -3, 5) mm on a 1 x 1 x 1.5 mm grid, fractions falling
// linearly from 1 to 0 across 1 mm at the wall, in a box that is a part of the volume.
struct Ball {
  VolumeGeometry g;
  BloodPoolMask mask;
  Vec3 centre{2, -3, 5};
  Ball() {
    g.dimensions = {64, 64, 48};
    g.spacing = {1, 1, 1.5};
    g.origin = {-30, -35, -30};
    mask.lo = {14, 10, 10};
    mask.dims = {34, 34, 26};
    mask.fraction.resize(34 * 34 * 26);
    for (int k = 0; k < 26; ++k)
      for (int j = 0; j < 34; ++j)
        for (int i = 0; i < 34; ++i) {
          const Vec3 w = g.voxelToWorld({double(i + 14), double(j + 10), double(k + 10)});
          const double r = std::hypot(w[0] - centre[0], w[1] - centre[1], w[2] - centre[2]);
          mask.fraction[(k * 34 + j) * 34 + i] =
              static_cast<float>(std::clamp(kRadius + 0.5 - r, 0.0, 1.0));
        }
  }
};

TEST(ChamberOutline, ABallCutByAPlaneGivesTheCircleOfItsSection) {
  const Ball ball;
  for (double d : {0.0, 5.0, -8.0}) {
    for (int orientation = 0; orientation < 3; ++orientation) {
      const Vec3 normal = orientation == 0   ? Vec3{0, 0, 1}
                          : orientation == 1 ? Vec3{0, 1, 0}
                                             : Vec3{0.6, 0, 0.8};
      const Vec3 c{ball.centre[0] + d * normal[0], ball.centre[1] + d * normal[1],
                   ball.centre[2] + d * normal[2]};
      const ReslicePlane plane = ReslicePlane::oblique(c, normal, 0.5, 200, 180);
      const auto segments = ChamberOutline::onPlane(ball.mask, ball.g, plane);
      ASSERT_FALSE(segments.empty()) << d << " " << orientation;
      const double expected = std::sqrt(kRadius * kRadius - d * d);
      double length = 0;
      for (const auto& s : segments) {
        for (const Vec3& p : {s.a, s.b}) {
          const double r = std::hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
          // A third of the largest voxel side: trilinear fractions round the 1 mm wall ramp
          // where it falls between 1.5 mm voxel centres.
          EXPECT_NEAR(r, expected, 0.5) << d << " " << orientation;
        }
        length += std::hypot(s.a[0] - s.b[0], s.a[1] - s.b[1], s.a[2] - s.b[2]);
      }
      EXPECT_NEAR(length, 2 * M_PI * expected, 0.02 * 2 * M_PI * expected) << d;
    }
  }
}

TEST(ChamberOutline, APlaneMissingTheChamberHasNoOutline) {
  const Ball ball;
  const ReslicePlane plane = ReslicePlane::axial({2, -3, 5 + kRadius + 4}, 0.5, 100, 100);
  EXPECT_TRUE(ChamberOutline::onPlane(ball.mask, ball.g, plane).empty());
  EXPECT_TRUE(ChamberOutline::onPlane(BloodPoolMask{}, ball.g, plane).empty());
  EXPECT_DOUBLE_EQ(ChamberOutline::fractionAt(ball.mask, ball.g, {2, -3, 5}), 1.0);
  EXPECT_DOUBLE_EQ(ChamberOutline::fractionAt(ball.mask, ball.g, {-29, -34, -29}), 0.0);
}

}  // namespace
}  // namespace cardio
