// Orientation letters of the named planes (radiological convention) and of oblique ones.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mpr/OrientationLabels.h"

namespace cardio {
namespace {

void expectLabels(const ReslicePlane& p, const char* left, const char* right, const char* top,
                  const char* bottom) {
  const OrientationLabels l = OrientationLabels::of(p);
  EXPECT_EQ(l.left, left);
  EXPECT_EQ(l.right, right);
  EXPECT_EQ(l.top, top);
  EXPECT_EQ(l.bottom, bottom);
}

TEST(OrientationLabels, NamedPlanesFollowTheRadiologicalConvention) {
  expectLabels(ReslicePlane::axial({0, 0, 0}, 1, 8, 8), "R", "L", "A", "P");
  expectLabels(ReslicePlane::coronal({0, 0, 0}, 1, 8, 8), "R", "L", "S", "I");
  expectLabels(ReslicePlane::sagittal({0, 0, 0}, 1, 8, 8), "A", "P", "S", "I");
}

TEST(OrientationLabels, ObliqueDirectionsGetTheirTwoDominantLetters) {
  const double h = std::sqrt(0.5);
  // An axial plane turned 45 degrees: screen right points left and anterior.
  expectLabels(ReslicePlane({0, 0, 0}, {h, -h, 0}, {h, h, 0}, 1, 1, 8, 8), "RP", "LA", "LP", "RA");
  EXPECT_EQ(OrientationLabels::letters({0.9, 0.2, 0}), "L");   // 0.22 of the unit vector
  EXPECT_EQ(OrientationLabels::letters({0.9, 0.5, 0}), "LP");  // 0.49
  EXPECT_EQ(OrientationLabels::letters({0.1, -0.4, -0.9}), "IA");
  EXPECT_EQ(OrientationLabels::letters({0, 0, 0}), "");
}

}  // namespace
}  // namespace cardio
