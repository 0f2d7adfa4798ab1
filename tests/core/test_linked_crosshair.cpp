// The linked MPR planes against hand arithmetic: orthogonal normals through the crosshair, a
// click moving every plane, a known rotation giving the known normals, the rotated view keeping
// its own orientation, scrolling along the normal, reset, and refusal of a non-rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/Vec3.h"
#include "core/mpr/LinkedCrosshair.h"

namespace cardio {
namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kViews[] = {"axial", "coronal", "sagittal"};

void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

TEST(LinkedCrosshair, AxisAlignedPlanesAreTheNamedOnesThroughTheCrosshair) {
  LinkedCrosshair c({10, -20, 30});
  const Vec3 fov{0, 0, 0};
  expectNear(c.plane("axial", fov, 0.5, 64, 48).normal(), {0, 0, -1});
  expectNear(c.plane("coronal", fov, 0.5, 64, 48).normal(), {0, -1, 0});
  expectNear(c.plane("sagittal", fov, 0.5, 64, 48).normal(), {1, 0, 0});
  // Each centre is the field-of-view centre moved onto the plane along its normal.
  expectNear(c.plane("axial", fov, 0.5, 64, 48).centre(), {0, 0, 30});
  expectNear(c.plane("coronal", fov, 0.5, 64, 48).centre(), {0, -20, 0});
  expectNear(c.plane("sagittal", fov, 0.5, 64, 48).centre(), {10, 0, 0});
  EXPECT_EQ(c.plane("axial", fov, 0.5, 64, 48).width(), 64);
  EXPECT_EQ(c.plane("axial", fov, 0.5, 64, 48).spacingX(), 0.5);
}

TEST(LinkedCrosshair, AClickMovesEveryPlaneThroughThePoint) {
  LinkedCrosshair c;
  const Vec3 p{-33.5, 12.25, 7};
  c.moveTo(p);
  for (const char* v : kViews) {
    const ReslicePlane plane = c.plane(v, {5, 5, 5}, 1, 32, 32);
    EXPECT_NEAR(dot(sub(p, plane.centre()), plane.normal()), 0, 1e-12) << v;
  }
  expectNear(c.crosshair(), p);
}

TEST(LinkedCrosshair, RotatingTheAxialLinesBy30DegreesTurnsTheOtherNormalsAboutS) {
  LinkedCrosshair c({1, 2, 3});
  c.rotate("axial", kPi / 6);  // counter-clockwise seen from the feet, about the axial normal -S
  const double co = std::cos(kPi / 6), si = std::sin(kPi / 6);
  // A rotation by +30 degrees about -z maps (x, y) to (x cos + y sin, -x sin + y cos).
  expectNear(c.normal("coronal"), {-si, -co, 0}, 1e-12);  // (0, -1, 0) turned
  expectNear(c.normal("sagittal"), {co, -si, 0}, 1e-12);  // (1, 0, 0) turned
  expectNear(c.normal("axial"), {0, 0, -1});
  // The axial view keeps its own orientation on screen.
  const ReslicePlane axial = c.plane("axial", {0, 0, 0}, 1, 16, 16);
  expectNear(axial.right(), {1, 0, 0});
  expectNear(axial.up(), {0, -1, 0});
  // The three stay orthogonal and pass through the crosshair.
  for (const char* a : kViews) {
    const ReslicePlane pa = c.plane(a, {0, 0, 0}, 1, 16, 16);
    EXPECT_NEAR(dot(sub(c.crosshair(), pa.centre()), pa.normal()), 0, 1e-12) << a;
    for (const char* b : kViews)
      if (std::string(a) < b) {
        EXPECT_NEAR(dot(c.normal(a), c.normal(b)), 0, 1e-12) << a << b;
      }
  }
}

TEST(LinkedCrosshair, DoubleObliqueStaysOrthogonalAndResetRestoresTheAxes) {
  LinkedCrosshair c;
  c.rotate("axial", 0.4);
  c.rotate("coronal", -0.7);
  c.rotate("sagittal", 1.1);
  for (const char* a : kViews) {
    const ReslicePlane p = c.plane(a, {3, 4, 5}, 1, 8, 8);
    EXPECT_NEAR(dot(p.right(), p.up()), 0, 1e-12);
    EXPECT_NEAR(dot(p.normal(), c.normal(a)), 1, 1e-12) << a;  // the plane's normal is R n
    for (const char* b : kViews)
      if (std::string(a) < b) {
        EXPECT_NEAR(dot(c.normal(a), c.normal(b)), 0, 1e-12) << a << b;
      }
  }
  c.reset();
  expectNear(c.normal("axial"), {0, 0, -1});
  expectNear(c.normal("coronal"), {0, -1, 0});
  expectNear(c.normal("sagittal"), {1, 0, 0});
}

TEST(LinkedCrosshair, ScrollingMovesTheCrosshairAlongTheViewsNormal) {
  LinkedCrosshair c({0, 0, 10});
  c.scroll("axial", 2.5);  // towards the viewer: the axial normal is -S
  expectNear(c.crosshair(), {0, 0, 7.5});
  c.rotate("axial", kPi / 2);  // the sagittal normal turns from +L to +A... (x, y) -> (y, -x)
  c.scroll("sagittal", 1);
  expectNear(c.crosshair(), {0, -1, 7.5}, 1e-12);
}

TEST(LinkedCrosshair, SetRotationRefusesWhatIsNotARotation) {
  LinkedCrosshair c;
  EXPECT_THROW(c.setRotation({2, 0, 0, 0, 1, 0, 0, 0, 1}), std::invalid_argument);
  EXPECT_THROW(c.setRotation({-1, 0, 0, 0, 1, 0, 0, 0, 1}), std::invalid_argument);  // mirror
  c.setRotation({0, -1, 0, 1, 0, 0, 0, 0, 1});  // 90 degrees about +z
  expectNear(c.normal("sagittal"), {0, 1, 0});
  EXPECT_THROW(c.normal("oblique"), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
