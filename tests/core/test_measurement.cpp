// Measurements against known coordinates: distances between voxel centres of an anisotropic,
// rotated grid against the spacing arithmetic, angles of known triangles, ROI areas in closed
// form, and every validation error.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/phantom/HeartPhantom.h"
#include "core/workspace/Measurement.h"

namespace cardio {
namespace {

constexpr double kPi = 3.14159265358979323846;

Measurement make(MeasurementKind kind, std::vector<Vec3> points) {
  Measurement m;
  m.kind = kind;
  m.points = std::move(points);
  return m;
}

TEST(Measurement, DistanceBetweenVoxelCentresOfARotatedAnisotropicGrid) {
  VolumeGeometry g;
  g.dimensions = {64, 48, 30};
  g.spacing = {0.7, 0.9, 2.5};
  g.origin = {-20.5, 13.25, -70};
  const double c = std::cos(0.4), s = std::sin(0.4);
  g.direction = Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  const Vec3 a = g.voxelToWorld({3, 5, 2}), b = g.voxelToWorld({40, 11, 27});
  // The direction matrix is a rotation, so the distance is that of the index steps times spacing.
  const double expected =
      std::sqrt(std::pow(37 * 0.7, 2) + std::pow(6 * 0.9, 2) + std::pow(25 * 2.5, 2));
  EXPECT_NEAR(distanceMm(make(MeasurementKind::Distance, {a, b})), expected, 1e-9);
}

TEST(Measurement, DistanceAcrossThePhantomFieldOfView) {
  // The phantom's grid is centred on the origin: its corner voxel centres are (n - 1) s / 2 away
  // on each axis, so the diagonal between them is |extent|.
  PhantomOptions options;
  options.dimensions = {32, 40, 24};
  options.spacing = {1.25, 1.0, 2.0};
  const VolumeGeometry g = HeartPhantom(options).geometry();
  const Vec3 first = g.voxelToWorld({0, 0, 0}), last = g.voxelToWorld({31, 39, 23});
  const Vec3 e = g.extent();
  EXPECT_NEAR(distanceMm(make(MeasurementKind::Distance, {first, last})),
              std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]), 1e-9);
  EXPECT_NEAR(first[0], -31 * 1.25 / 2, 1e-12);  // the stated centring
}

TEST(Measurement, AnglesOfKnownTriangles) {
  // 3-4-5 triangle: the angle at (0, 0) between the legs is 90, at (4, 0) atan(3/4).
  EXPECT_NEAR(angleDegrees(make(MeasurementKind::Angle, {{0, 3, 7}, {0, 0, 7}, {4, 0, 7}})), 90,
              1e-12);
  EXPECT_NEAR(angleDegrees(make(MeasurementKind::Angle, {{0, 0, 7}, {4, 0, 7}, {0, 3, 7}})),
              std::atan2(3.0, 4.0) * 180 / kPi, 1e-12);
  // Straight and folded back, where acos would lose precision.
  EXPECT_NEAR(angleDegrees(make(MeasurementKind::Angle, {{-1, 0, 0}, {0, 0, 0}, {5, 0, 0}})), 180,
              1e-12);
  EXPECT_NEAR(angleDegrees(make(MeasurementKind::Angle, {{1, 1e-9, 0}, {0, 0, 0}, {5, 0, 0}})),
              1e-9 * 180 / kPi, 1e-15);
  // Equilateral triangle in an oblique plane: 60 everywhere.
  const Vec3 a{1, 0, 0}, b{0, 1, 0}, c{0, 0, 1};
  EXPECT_NEAR(angleDegrees(make(MeasurementKind::Angle, {a, b, c})), 60, 1e-12);
}

TEST(Measurement, RoiAreasInClosedForm) {
  // Ellipse with semi-axes 3 and 5 in an oblique plane.
  const Vec3 u{1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0};
  const Vec3 c{10, -4, 2};
  Measurement e = make(MeasurementKind::Ellipse,
                       {c, {c[0] + 3 * u[0], c[1] + 3 * u[1], c[2]}, {c[0], c[1], c[2] + 5}});
  EXPECT_NEAR(roiAreaMm2(e), kPi * 15, 1e-9);
  // L-shaped (non-convex) polygon, 4x4 minus 2x2 = 12, either vertex order, tilted out of z.
  std::vector<Vec3> l{{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {2, 2, 0}, {2, 4, 0}, {0, 4, 0}};
  for (Vec3& p : l) p = {p[0], p[1] * std::cos(0.3), p[1] * std::sin(0.3)};
  EXPECT_NEAR(roiAreaMm2(make(MeasurementKind::Polygon, l)), 12, 1e-12);
  std::reverse(l.begin(), l.end());
  EXPECT_NEAR(roiAreaMm2(make(MeasurementKind::Polygon, l)), 12, 1e-12);
  const Vec3 n = roiNormal(make(MeasurementKind::Polygon, l));
  EXPECT_NEAR(std::abs(n[1]), std::sin(0.3), 1e-12);
}

void expectInvalid(const Measurement& m, const std::string& words) {
  try {
    validateMeasurement(m);
    FAIL() << "accepted, expected: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Measurement, ValidationSaysWhatIsWrong) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expectInvalid(make(MeasurementKind::Distance, {{0, 0, 0}}), "needs 2 points, has 1");
  expectInvalid(make(MeasurementKind::Angle, {{0, 0, 0}, {1, 0, 0}}), "needs 3 points");
  expectInvalid(make(MeasurementKind::Polygon, {{0, 0, 0}, {1, 0, 0}}), "at least 3 vertices");
  expectInvalid(make(MeasurementKind::Point, {}), "needs 1 points, has 0");
  expectInvalid(make(MeasurementKind::Distance, {{0, nan, 0}, {1, 0, 0}}), "point 0 is not finite");
  expectInvalid(make(MeasurementKind::Angle, {{1, 0, 0}, {1, 0, 0}, {0, 1, 0}}), "zero length");
  expectInvalid(make(MeasurementKind::Ellipse, {{0, 0, 0}, {2, 0, 0}, {1, 1, 0}}),
                "not perpendicular");
  expectInvalid(make(MeasurementKind::Ellipse, {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}}), "zero length");
  // A square with one corner lifted by 0.01 mm: beyond the stated 1e-3 mm.
  expectInvalid(make(MeasurementKind::Polygon, {{0, 0, 0}, {10, 0, 0}, {10, 10, 0.01}, {0, 10, 0}}),
                "not in one plane");
  expectInvalid(make(MeasurementKind::Polygon, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), "no area");
  EXPECT_THROW(angleDegrees(make(MeasurementKind::Distance, {{0, 0, 0}, {1, 0, 0}})),
               std::invalid_argument);
  EXPECT_THROW(parseMeasurementKind("ruler"), std::invalid_argument);
  // Within the tolerance it is accepted.
  EXPECT_NO_THROW(validateMeasurement(
      make(MeasurementKind::Polygon, {{0, 0, 0}, {10, 0, 0}, {10, 10, 1e-4}, {0, 10, 0}})));
}

TEST(Measurement, PhaseVisibilityAndDistanceFromAPlane) {
  Measurement m = make(MeasurementKind::Distance, {{0, 0, 1}, {5, 0, -2}});
  EXPECT_TRUE(visibleAtPhase(m, 0));
  EXPECT_TRUE(visibleAtPhase(m, 7));
  m.phase = 3;
  EXPECT_TRUE(visibleAtPhase(m, 3));
  EXPECT_FALSE(visibleAtPhase(m, 4));
  EXPECT_DOUBLE_EQ(distanceFromPlane(m, {0, 0, 0}, {0, 0, 1}), 2);
}

}  // namespace
}  // namespace cardio
