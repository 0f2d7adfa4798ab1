// ROI statistics against independent arithmetic: on an axis-aligned plane through voxel centres
// the ROI's pixels are voxels, so its mean, SD, min, max and count must equal those of the
// voxels whose centres lie inside the ROI, found here from the voxels' own world positions
// (ellipse equation; winding number for the polygon, not the crossing rule). Areas against the
// closed form within the stated discretisation bound, and the phantom's blood pool.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/phantom/HeartPhantom.h"
#include "core/mpr/Reslicer.h"
#include "core/analysis/RoiStatistics.h"

namespace cardio {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 41 x 37 x 9 voxels, anisotropic, random HU.
Volume patternVolume() {
  VolumeGeometry g;
  g.dimensions = {41, 37, 9};
  g.spacing = {0.8, 0.6, 1.5};
  g.origin = {-16.0, -10.8, 3.0};
  Volume v(g);
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> hu(-900, 1500);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(hu(rng));
  return v;
}

// Axial plane through slice k with the voxels' spacing, 5 pixels of padding on every side:
// pixel (x, y) is voxel (x - 5, 36 - (y - 5), k) (axial: screen up is anterior, -y).
ReslicePlane axialThroughSlice(const Volume& v, int k) {
  const Vec3 centre = v.geometry().voxelToWorld({20, 18, double(k)});
  return ReslicePlane(centre, {1, 0, 0}, {0, -1, 0}, 0.8, 0.6, 51, 47);
}

SliceImage reslice(const Volume& v, const ReslicePlane& plane) {
  Reslicer::Options o;
  o.interpolation = ResliceInterpolation::Nearest;
  return Reslicer(o).reslice(v, plane);
}

struct Expected {
  std::vector<double> values;
  double mean() const {
    double s = 0;
    for (double x : values) s += x;
    return s / values.size();
  }
  double sd() const {
    const double m = mean();
    double s = 0;
    for (double x : values) s += (x - m) * (x - m);
    return std::sqrt(s / values.size());
  }
};

template <typename Inside>
Expected voxelsInside(const Volume& v, int k, Inside inside) {
  Expected e;
  for (int j = 0; j < v.dimensions()[1]; ++j)
    for (int i = 0; i < v.dimensions()[0]; ++i)
      if (inside(v.geometry().voxelToWorld({double(i), double(j), double(k)})))
        e.values.push_back(v.at(i, j, k));
  return e;
}

void expectSame(const RoiStatistics& s, const Expected& e) {
  ASSERT_GT(e.values.size(), 20u);
  EXPECT_EQ(s.pixels, e.values.size());
  EXPECT_NEAR(s.meanHu, e.mean(), 1e-9);
  EXPECT_NEAR(s.sdHu, e.sd(), 1e-9);
  EXPECT_EQ(s.minHu, *std::min_element(e.values.begin(), e.values.end()));
  EXPECT_EQ(s.maxHu, *std::max_element(e.values.begin(), e.values.end()));
}

Measurement ellipse(const Vec3& c, double a, double b) {
  Measurement m;
  m.kind = MeasurementKind::Ellipse;
  m.points = {c, {c[0] + a, c[1], c[2]}, {c[0], c[1] + b, c[2]}};
  return m;
}

TEST(RoiStatistics, EllipseMeanIsTheMeanOfTheVoxelsInside) {
  const Volume v = patternVolume();
  const int k = 4;
  const ReslicePlane plane = axialThroughSlice(v, k);
  const SliceImage hu = reslice(v, plane);
  const Vec3 c{-3.37, 0.91, v.geometry().voxelToWorld({0, 0, double(k)})[2]};
  const double a = 7.3, b = 4.1;
  const RoiStatistics s = roiStatistics(ellipse(c, a, b), plane, hu);
  expectSame(s, voxelsInside(v, k, [&](const Vec3& p) {
               return std::pow((p[0] - c[0]) / a, 2) + std::pow((p[1] - c[1]) / b, 2) <= 1;
             }));
  EXPECT_DOUBLE_EQ(s.areaMm2, s.pixels * 0.8 * 0.6);
}

TEST(RoiStatistics, EllipsePartlyOutsideTheVolumeCountsOnlyVoxels) {
  // Centred near the volume's -x edge: the pixels left of it are padding and do not count.
  const Volume v = patternVolume();
  const ReslicePlane plane = axialThroughSlice(v, 2);
  const Vec3 c{-15.1, -2.2, v.geometry().voxelToWorld({0, 0, 2})[2]};
  const RoiStatistics s = roiStatistics(ellipse(c, 5.5, 3.3), plane, reslice(v, plane));
  expectSame(s, voxelsInside(v, 2, [&](const Vec3& p) {
               return std::pow((p[0] - c[0]) / 5.5, 2) + std::pow((p[1] - c[1]) / 3.3, 2) <= 1;
             }));
}

// Winding number by summed angles: independent of the crossing rule.
bool insideByWinding(const std::vector<Vec3>& poly, const Vec3& p) {
  double turn = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % poly.size()];
    const double ax = a[0] - p[0], ay = a[1] - p[1], bx = b[0] - p[0], by = b[1] - p[1];
    turn += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return std::abs(turn) > kPi;
}

TEST(RoiStatistics, NonConvexPolygonMeanIsTheMeanOfTheVoxelsInside) {
  const Volume v = patternVolume();
  const int k = 6;
  const double z = v.geometry().voxelToWorld({0, 0, double(k)})[2];
  Measurement m;
  m.kind = MeasurementKind::Polygon;
  m.points = {{-9.13, -6.07, z}, {8.71, -5.33, z}, {1.19, -0.47, z},
              {7.93, 6.61, z},   {-7.77, 5.29, z}, {-2.03, 0.37, z}};
  const ReslicePlane plane = axialThroughSlice(v, k);
  expectSame(roiStatistics(m, plane, reslice(v, plane)),
             voxelsInside(v, k, [&](const Vec3& p) { return insideByWinding(m.points, p); }));
}

TEST(RoiStatistics, AreaWithinThePixelBoundOfTheClosedForm) {
  const Volume v = patternVolume();
  const ReslicePlane plane = axialThroughSlice(v, 3);
  const SliceImage hu = reslice(v, plane);
  const double z = v.geometry().voxelToWorld({0, 0, 3})[2];
  const double d = std::hypot(0.8, 0.6);  // pixel diagonal
  const double a = 9.7, b = 6.2;
  const RoiStatistics e = roiStatistics(ellipse({0.3, 0.2, z}, a, b), plane, hu);
  const double perimeter = kPi * std::sqrt(2 * (a * a + b * b));  // an upper bound
  EXPECT_LE(std::abs(e.areaMm2 - kPi * a * b), 2 * perimeter * d + kPi * d * d);
  EXPECT_GT(e.pixels, 0.9 * kPi * a * b / 0.48);

  // A rectangle whose edges run along pixel borders: exactly the pixels it covers, 10 x 6.
  const Vec3 corner = plane.pixelCentre(9.5, 14.5);
  const double w = 10 * 0.8, h = 6 * 0.6;
  Measurement r;
  r.kind = MeasurementKind::Polygon;
  r.points = {corner,
              {corner[0] + w, corner[1], z},
              {corner[0] + w, corner[1] - h, z},
              {corner[0], corner[1] - h, z}};
  const RoiStatistics rs = roiStatistics(r, plane, hu);
  EXPECT_EQ(rs.pixels, 60u);
  EXPECT_NEAR(rs.areaMm2, roiAreaMm2(r), 1e-9);
}

TEST(RoiStatistics, RefusesWhatIsNotAnRoiInThePlane) {
  const Volume v = patternVolume();
  const ReslicePlane plane = axialThroughSlice(v, 4);
  const SliceImage hu = reslice(v, plane);
  const double z = plane.centre()[2];
  // 0.4 mm off the plane: more than half the smaller pixel spacing (0.3 mm).
  EXPECT_THROW(roiStatistics(ellipse({0, 0, z + 0.4}, 3, 2), plane, hu), std::invalid_argument);
  EXPECT_NO_THROW(roiStatistics(ellipse({0, 0, z + 0.2}, 3, 2), plane, hu));
  Measurement tilted;
  tilted.kind = MeasurementKind::Ellipse;
  tilted.points = {{0, 0, z}, {3, 0, z}, {0, 2 * std::cos(0.1), z + 2 * std::sin(0.1)}};
  EXPECT_THROW(roiStatistics(tilted, plane, hu), std::invalid_argument);
  Measurement line;
  line.kind = MeasurementKind::Distance;
  line.points = {{0, 0, z}, {1, 0, z}};
  EXPECT_THROW(roiStatistics(line, plane, hu), std::invalid_argument);
  EXPECT_THROW(roiStatistics(ellipse({0, 0, z}, 3, 2), plane, SliceImage(10, 10, 0)),
               std::invalid_argument);
}

TEST(RoiStatistics, APlaneOfItsOwnHoldsAndCoversAnObliqueRoi) {
  // An ellipse and a polygon in a plane tilted about two axes, off the volume's voxel centres.
  const Volume v = patternVolume();
  const Vec3 u{std::cos(0.5), std::sin(0.5) * std::cos(0.8), std::sin(0.5) * std::sin(0.8)};
  const Vec3 w{0, -std::sin(0.8), std::cos(0.8)};  // orthogonal to u
  const Vec3 c{1.3, -0.7, 8.9};
  auto at = [&](double a, double b) {
    return Vec3{c[0] + a * u[0] + b * w[0], c[1] + a * u[1] + b * w[1], c[2] + a * u[2] + b * w[2]};
  };
  Measurement e;
  e.kind = MeasurementKind::Ellipse;
  e.points = {c, at(6.1, 0), at(0, 3.4)};
  Measurement p;
  p.kind = MeasurementKind::Polygon;
  p.points = {at(-5, -3), at(6, -2), at(1, 1), at(4, 5), at(-4, 4)};
  const double s = 0.4, d = s * std::sqrt(2.0);
  for (const Measurement& roi : {e, p}) {
    const ReslicePlane plane = roiPlane(roi, s);
    const SliceImage hu = Reslicer().reslice(v, plane);
    const RoiStatistics stats = roiStatistics(roi, plane, hu);  // in its plane: no throw
    for (const Vec3& q : roi.points) {                          // every point well inside the image
      const Vec3 r{q[0] - plane.centre()[0], q[1] - plane.centre()[1], q[2] - plane.centre()[2]};
      const double x =
          (r[0] * plane.right()[0] + r[1] * plane.right()[1] + r[2] * plane.right()[2]);
      const double y = (r[0] * plane.up()[0] + r[1] * plane.up()[1] + r[2] * plane.up()[2]);
      EXPECT_LT(std::abs(x), (plane.width() - 1) / 2.0 * s);
      EXPECT_LT(std::abs(y), (plane.height() - 1) / 2.0 * s);
    }
    // All inside the volume here, so the count follows the area within the stated bound
    // (perimeter bounded by the sum of the edges, or by pi sqrt(2 (a² + b²)) for the ellipse).
    double perimeter = kPi * std::sqrt(2 * (6.1 * 6.1 + 3.4 * 3.4));
    if (roi.kind == MeasurementKind::Polygon) {
      perimeter = 0;
      for (std::size_t i = 0; i < roi.points.size(); ++i) {
        const Vec3& a = roi.points[i];
        const Vec3& b = roi.points[(i + 1) % roi.points.size()];
        perimeter += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      }
    }
    EXPECT_LE(std::abs(stats.areaMm2 - roiAreaMm2(roi)), 2 * perimeter * d + kPi * d * d);
    EXPECT_GT(stats.pixels, 0u);
    EXPECT_GE(stats.minHu, -900);
    EXPECT_LE(stats.maxHu, 1500);
  }
  EXPECT_THROW(roiPlane(e, 0), std::invalid_argument);
}

// The one definition (roiHuStatistics, the panel's and the report's): an axial ROI is taken on
// the voxel grid, so on a voxel plane it is exactly the voxels whose centres lie inside it and
// between two planes each voxel column linear in z; the sides are 0.8 and 0.6 mm here.
TEST(RoiStatistics, OnTheVoxelGridTheRoiHoldsItsVoxels) {
  const Volume v = patternVolume();
  const Vec3 c{-3.37, 0.91, v.geometry().voxelToWorld({0, 0, 4})[2]};
  const double a = 7.3, b = 4.1;
  const auto inEllipse = [&](const Vec3& p) {
    return std::pow((p[0] - c[0]) / a, 2) + std::pow((p[1] - c[1]) / b, 2) <= 1;
  };
  const RoiStatistics on = roiHuStatistics(ellipse(c, a, b), v);
  expectSame(on, voxelsInside(v, 4, inEllipse));
  EXPECT_DOUBLE_EQ(on.areaMm2, on.pixels * 0.8 * 0.6);

  const Vec3 up{c[0], c[1], c[2] + 0.3 * 1.5};  // 0.3 of the way to plane 5
  Expected between;
  for (int j = 0; j < 37; ++j)
    for (int i = 0; i < 41; ++i)
      if (inEllipse(v.geometry().voxelToWorld({double(i), double(j), 4})))
        between.values.push_back(0.7 * v.at(i, j, 4) + 0.3 * v.at(i, j, 5));
  const RoiStatistics off = roiHuStatistics(ellipse(up, a, b), v);
  EXPECT_EQ(off.pixels, between.values.size());
  // Interpolated HU are kept as float (SliceImage): 2^-24 of 1500 HU, 1e-4.
  EXPECT_NEAR(off.meanHu, between.mean(), 1e-4);
  EXPECT_NEAR(off.sdHu, between.sd(), 1e-4);

  const ReslicePlane grid = roiPlane(ellipse(up, a, b), v.geometry());
  EXPECT_EQ(grid.spacingX(), 0.8);
  EXPECT_EQ(grid.spacingY(), 0.6);
  EXPECT_EQ(roiPhase(ellipse(c, a, b), 3), 3u);  // all phases: the one shown
  Measurement own = ellipse(c, a, b);
  own.phase = 1;
  EXPECT_EQ(roiPhase(own, 3), 1u);
}

TEST(RoiStatistics, AnObliqueRoiTakesASquareGridAtTheSmallestSpacing) {
  const Volume v = patternVolume();
  Measurement tilted = ellipse({1.3, -0.7, 6.0}, 5, 3);
  tilted.points[2][2] += 1.0;  // the second semi-axis climbs (still perpendicular): oblique
  const ReslicePlane plane = roiPlane(tilted, v.geometry());
  EXPECT_EQ(plane.spacingX(), 0.6);
  EXPECT_EQ(plane.spacingY(), 0.6);
  const RoiStatistics s = roiHuStatistics(tilted, v);
  const RoiStatistics same = roiStatistics(tilted, plane, Reslicer().reslice(v, plane));
  EXPECT_EQ(s.pixels, same.pixels);
  EXPECT_EQ(s.meanHu, same.meanHu);
}

TEST(RoiStatistics, OneTextForThePanelAndTheReport) {
  RoiStatistics s;
  s.meanHu = 412.34;
  s.sdHu = 15.06;
  s.minHu = 380;
  s.maxHu = 450.25;
  s.pixels = 52;
  Measurement m = ellipse({0, 0, 0}, 5, 2);
  EXPECT_EQ(roiStatisticsText(m, s, 3),
            "mean 412.3 \xc2\xb1 15.1 HU, min 380.0 HU, max 450.2 HU, area 31.4 mm\xc2\xb2 (52 "
            "pixels at phase 3, the phase shown)");
  m.phase = 3;
  EXPECT_EQ(roiStatisticsText(m, s, 3).substr(roiStatisticsText(m, s, 3).size() - 22),
            "(52 pixels at phase 3)");
  EXPECT_EQ(roiStatisticsText(m, RoiStatistics{}, 3),
            "area 31.4 mm\xc2\xb2; outside the volume: no statistics");
}

TEST(RoiStatistics, PhantomBloodPoolIsTheBloodHu) {
  // Without noise the LV cavity is pure blood: a small ROI deep inside it reads exactly the
  // phantom's left-heart blood HU with no spread, on a trilinear axial plane.
  PhantomOptions options = PhantomOptions::parse("size=64,phases=2,noise=0");
  const HeartPhantom phantom(options);
  const PhaseSeries series = phantom.generate();
  const PhantomAnatomy anatomy = phantom.anatomy(0);  // by value: keep it for the reference
  const PhantomSolid& lv = anatomy.chamber("LV").cavity;
  Vec3 c{};
  for (int i = 0; i < 3; ++i) c[i] = (lv.lower()[i] + lv.upper()[i]) / 2;
  ASSERT_TRUE(lv.contains(c));
  const ReslicePlane plane = ReslicePlane::axial(c, 0.5, 81, 81);
  const SliceImage hu = Reslicer().reslice(series.phase(0).volume, plane);
  const RoiStatistics s = roiStatistics(ellipse(c, 3, 2), plane, hu);
  EXPECT_GT(s.pixels, 60u);
  EXPECT_EQ(s.meanHu, PhantomAnatomy::kLeftBloodHu);
  EXPECT_EQ(s.sdHu, 0);
}

}  // namespace
}  // namespace cardio
