// Reslicing (MPR) against independent arithmetic: voxel-exact axis-aligned slices, oblique planes
// against a trilinear evaluation written here from the geometry's definition, slabs against the
// thin slices across them, padding outside, and the temporal blend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/PhaseSeries.h"
#include "core/mpr/ResliceLattice.h"
#include "core/mpr/ReslicePlane.h"
#include "core/mpr/Reslicer.h"
#include "core/TemporalBlend.h"
#include "core/Volume.h"

namespace cardio {
namespace {

Mat3 rotation(double aboutZ, double aboutX) {
  const double cz = std::cos(aboutZ), sz = std::sin(aboutZ), cx = std::cos(aboutX),
               sx = std::sin(aboutX);
  // Rz * Rx
  return Mat3{{{cz, -sz * cx, sz * sx}, {sz, cz * cx, -cz * sx}, {0, sx, cx}}};
}

Volume randomVolume(const Mat3& direction = identityMatrix(), int seed = 3) {
  VolumeGeometry g;
  g.dimensions = {23, 19, 11};
  g.spacing = {0.7, 0.9, 1.3};
  g.origin = {-12.5, 30.25, 101.0};
  g.direction = direction;
  Volume v(g);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> hu(-1024, 2000);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(hu(rng));
  return v;
}

// Continuous voxel index of world point p, from world = origin + D (s * ijk) with D orthonormal.
Vec3 voxelIndex(const VolumeGeometry& g, const Vec3& p) {
  Vec3 ijk;
  for (int c = 0; c < 3; ++c) {
    double sum = 0;
    for (int r = 0; r < 3; ++r) sum += g.direction[r][c] * (p[r] - g.origin[r]);
    ijk[c] = sum / g.spacing[c];
  }
  return ijk;
}

bool insideExtent(const Volume& v, const Vec3& ijk) {
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < -0.5 || ijk[a] > v.dimensions()[a] - 0.5) return false;
  return true;
}

// Trilinear interpolation from its definition: the eight neighbours weighted by the products of
// the fractional distances, edge voxels extended.
double trilinear(const Volume& v, const Vec3& ijk) {
  const auto& n = v.dimensions();
  int lo[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(ijk[a], 0.0, double(n[a] - 1));
    lo[a] = std::min(static_cast<int>(std::floor(c)), n[a] - 2);
    f[a] = c - lo[a];
  }
  double sum = 0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx)
        sum += (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]) *
               v.at(lo[0] + dx, lo[1] + dy, lo[2] + dz);
  return sum;
}

Vec3 column(const Mat3& m, int c) { return {m[0][c], m[1][c], m[2][c]}; }

// The plane through voxel layer k spanned by the volume's i axis (right) and j axis (up), one
// pixel per voxel: pixel (x, y) lies on voxel (x, y, k).
ReslicePlane voxelLayer(const Volume& v, int k) {
  const auto& g = v.geometry();
  const auto& n = v.dimensions();
  return {g.voxelToWorld({0.5 * (n[0] - 1), 0.5 * (n[1] - 1), double(k)}),
          column(g.direction, 0),
          column(g.direction, 1),
          g.spacing[0],
          g.spacing[1],
          n[0],
          n[1]};
}

void expectVoxelExact(const Volume& v, ResliceInterpolation interpolation) {
  Reslicer::Options o;
  o.interpolation = interpolation;
  for (int k = 0; k < v.dimensions()[2]; ++k) {
    const SliceImage s = Reslicer(o).reslice(v, voxelLayer(v, k));
    for (int y = 0; y < s.height(); ++y)
      for (int x = 0; x < s.width(); ++x) {
        ASSERT_EQ(s.at(x, y), float(v.at(x, y, k))) << x << "," << y << "," << k;
        ASSERT_TRUE(s.inside(x, y));
      }
  }
}

TEST(ReslicePlane, NamedPlanesFollowTheRadiologicalConvention) {
  const auto axial = ReslicePlane::axial({0, 0, 0}, 1, 3, 3);
  EXPECT_EQ(axial.right(), (Vec3{1, 0, 0}));    // patient's left on screen right
  EXPECT_EQ(axial.up(), (Vec3{0, -1, 0}));      // anterior up
  EXPECT_EQ(axial.normal(), (Vec3{0, 0, -1}));  // seen from the feet
  const auto coronal = ReslicePlane::coronal({0, 0, 0}, 1, 3, 3);
  EXPECT_EQ(coronal.up(), (Vec3{0, 0, 1}));
  EXPECT_EQ(coronal.normal(), (Vec3{0, -1, 0}));
  const auto sagittal = ReslicePlane::sagittal({0, 0, 0}, 1, 3, 3);
  EXPECT_EQ(sagittal.right(), (Vec3{0, 1, 0}));  // anterior on screen left
  EXPECT_EQ(sagittal.normal(), (Vec3{1, 0, 0}));
  // An oblique plane with an axis normal, of either sign, is the named plane.
  for (const Vec3 n : {Vec3{0, 0, 1}, Vec3{0, 0, -1}}) {
    const auto o = ReslicePlane::oblique({0, 0, 0}, n, 1, 3, 3);
    EXPECT_EQ(o.right(), axial.right());
    EXPECT_EQ(o.up(), axial.up());
  }
  const auto o = ReslicePlane::oblique({0, 0, 0}, {-1, 0, 0}, 1, 3, 3);
  EXPECT_EQ(o.up(), sagittal.up());
  // Pixel centres: the centre is the middle of the grid, y = 0 the bottom (posterior) row.
  const auto p = ReslicePlane::axial({10, 20, 30}, 0.5, 4, 3).pixelCentre(0, 0);
  EXPECT_DOUBLE_EQ(p[0], 10 - 0.75);
  EXPECT_DOUBLE_EQ(p[1], 20 + 0.5);
}

TEST(ReslicePlane, RefusesDegenerateInput) {
  EXPECT_THROW(ReslicePlane::oblique({0, 0, 0}, {0, 0, 0}, 1, 3, 3), std::invalid_argument);
  EXPECT_THROW(ReslicePlane({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, 1, 1, 3, 3), std::invalid_argument);
  EXPECT_THROW(ReslicePlane::axial({0, 0, 0}, 0, 3, 3), std::invalid_argument);
  EXPECT_THROW(ReslicePlane::axial({0, 0, 0}, 1, 0, 3), std::invalid_argument);
  EXPECT_THROW(ReslicePlane::named("diagonal", {0, 0, 0}, 1, 3, 3), std::invalid_argument);
}

TEST(Reslicer, AxisAlignedSlicesAtVoxelCentresAreTheVoxels) {
  const Volume v = randomVolume();
  expectVoxelExact(v, ResliceInterpolation::Linear);
  expectVoxelExact(v, ResliceInterpolation::Nearest);
}

TEST(Reslicer, VoxelExactThroughAnObliqueDirectionMatrix) {
  const Volume v = randomVolume(rotation(0.5, 0.2));
  expectVoxelExact(v, ResliceInterpolation::Linear);
  expectVoxelExact(v, ResliceInterpolation::Nearest);
}

TEST(Reslicer, NamedPlanesShowTheVoxelsTheConventionPuts) {
  const Volume v = randomVolume();
  const auto& g = v.geometry();
  // Coronal through voxel row j = 7 at the x spacing: screen right is +i, screen up is +k, but
  // the z spacing differs, so sample at voxel centres with a plane of z-spacing rows.
  const ReslicePlane coronal(g.voxelToWorld({11, 7, 5}), {1, 0, 0}, {0, 0, 1}, 0.7, 1.3, 23, 11);
  const SliceImage s = Reslicer().reslice(v, coronal);
  for (int y = 0; y < 11; ++y)
    for (int x = 0; x < 23; ++x) ASSERT_EQ(s.at(x, y), float(v.at(x, 7, y)));
  // Axial: up is anterior (-j), so the bottom row is the last j.
  const ReslicePlane axial(g.voxelToWorld({11, 9, 4}), {1, 0, 0}, {0, -1, 0}, 0.7, 0.9, 23, 19);
  const SliceImage a = Reslicer().reslice(v, axial);
  for (int y = 0; y < 19; ++y)
    for (int x = 0; x < 23; ++x) ASSERT_EQ(a.at(x, y), float(v.at(x, 18 - y, 4)));
}

TEST(Reslicer, ObliquePlanesEqualTrilinearAtPixelCentres) {
  for (const Mat3& d : {identityMatrix(), rotation(-0.7, 0.4)}) {
    const Volume v = randomVolume(d, 5);
    const Vec3 centre = v.geometry().voxelToWorld({11.3, 8.6, 5.2});
    const ReslicePlane plane = ReslicePlane::oblique(centre, {0.3, -0.5, 0.8}, 0.37, 17, 13);
    const SliceImage s = Reslicer().reslice(v, plane);
    int checked = 0;
    for (int y = 0; y < 13; ++y)
      for (int x = 0; x < 17; ++x) {
        const Vec3 ijk = voxelIndex(v.geometry(), plane.pixelCentre(x, y));
        ASSERT_TRUE(insideExtent(v, ijk));
        ASSERT_NEAR(s.at(x, y), trilinear(v, ijk), 1e-3) << x << "," << y;
        ++checked;
      }
    EXPECT_EQ(checked, 17 * 13);
  }
}

TEST(Reslicer, NearestTakesTheClosestVoxel) {
  const Volume v = randomVolume(rotation(0.3, 0.1));
  const ReslicePlane plane =
      ReslicePlane::oblique(v.geometry().voxelToWorld({11, 9, 5}), {0.2, 0.1, 1}, 0.41, 15, 15);
  Reslicer::Options o;
  o.interpolation = ResliceInterpolation::Nearest;
  const SliceImage s = Reslicer(o).reslice(v, plane);
  for (int y = 0; y < 15; ++y)
    for (int x = 0; x < 15; ++x) {
      const Vec3 ijk = voxelIndex(v.geometry(), plane.pixelCentre(x, y));
      ASSERT_EQ(s.at(x, y), float(v.at(int(std::lround(ijk[0])), int(std::lround(ijk[1])),
                                       int(std::lround(ijk[2])))));
    }
}

double largestStep(const Volume& v) {
  const auto& n = v.dimensions();
  double g = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (i + 1 < n[0]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i + 1, j, k)));
        if (j + 1 < n[1]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i, j + 1, k)));
        if (k + 1 < n[2]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i, j, k + 1)));
      }
  return g;
}

// The slabs of `plane` through `v`: the mean against the thin slices at the slab's sample
// depths; MIP and MinIP against brute force, the extreme of the trilinear field (this file's
// own `trilinear`) over 1000 samples per voxel of the pixel's whole segment along the normal.
// The brute force is below the true maximum by at most sqrt(3) G h / 2 (G the largest step
// between neighbours, h the sample step in voxels), and the exact MIP must be within that of
// it and never below it.
void expectSlabsAreFoldsOfThinSlices(const Volume& v, const ReslicePlane& plane) {
  const double thickness = 4.0;
  // At most half the smallest spacing (0.7 mm) apart: 4 / 0.35 = 11.4 -> 12 gaps, 13 samples.
  const int samples = 13;
  const ResliceLattice lattice =
      ResliceLattice::build(v.geometry(), plane, thickness, SlabMode::Mip);
  ASSERT_EQ(lattice.samples, samples);
  EXPECT_LE(lattice.sampleSpacingMm, 0.35);
  std::vector<SliceImage> thin;
  for (int s = 0; s < samples; ++s) {
    const double depth = -0.5 * thickness + s * thickness / (samples - 1);
    const Vec3 n = plane.normal();
    const Vec3 c = {plane.centre()[0] + depth * n[0], plane.centre()[1] + depth * n[1],
                    plane.centre()[2] + depth * n[2]};
    thin.push_back(
        Reslicer().reslice(v, ReslicePlane(c, plane.right(), plane.up(), plane.spacingX(),
                                           plane.spacingY(), plane.width(), plane.height())));
  }
  Reslicer::Options o;
  o.slabMm = thickness;
  o.mode = SlabMode::Mip;
  const SliceImage mip = Reslicer(o).reslice(v, plane);
  o.mode = SlabMode::MinIp;
  const SliceImage minip = Reslicer(o).reslice(v, plane);
  o.mode = SlabMode::Mean;
  const SliceImage mean = Reslicer(o).reslice(v, plane);
  const int fine = static_cast<int>(std::ceil(thickness / 0.7 * 1000));  // >= 1000 a voxel
  const double h = thickness / fine / 0.7;  // index-space step, at most
  const double bound = std::sqrt(3.0) * largestStep(v) * h / 2 + 1e-3;
  double deficit = 0;  // how far the old sampled fold fell below
  for (int y = 0; y < plane.height(); ++y)
    for (int x = 0; x < plane.width(); ++x) {
      double hi = -1e9, lo = 1e9, sum = 0;
      for (const auto& t : thin) {
        ASSERT_TRUE(t.inside(x, y));
        hi = std::max(hi, double(t.at(x, y)));
        lo = std::min(lo, double(t.at(x, y)));
        sum += t.at(x, y);
      }
      ASSERT_NEAR(mean.at(x, y), sum / samples, 1e-3);
      double bruteHi = -1e9, bruteLo = 1e9;
      for (int s = 0; s <= fine; ++s) {
        const double value =
            trilinear(v, voxelIndex(v.geometry(),
                                    plane.pixelCentre(x, y, thickness * (double(s) / fine - 0.5))));
        bruteHi = std::max(bruteHi, value);
        bruteLo = std::min(bruteLo, value);
      }
      ASSERT_GE(mip.at(x, y), bruteHi - 1e-3);
      ASSERT_LE(mip.at(x, y), bruteHi + bound);
      ASSERT_LE(minip.at(x, y), bruteLo + 1e-3);
      ASSERT_GE(minip.at(x, y), bruteLo - bound);
      deficit = std::max(deficit, bruteHi - hi);
    }
  // The slab is not a thin slice: the MIP lies above the mid slice somewhere; and the lattice's
  // samples alone would have read below the field's maximum.
  EXPECT_GT(SliceImage::maxAbsDifference(mip, thin[samples / 2]), 100.0);
  EXPECT_GT(deficit, 1.0);
}

TEST(Reslicer, SlabsAreTheFieldsExtremesAndTheMeanOfThinSlices) {
  const Volume oblique = randomVolume(rotation(0.2, -0.3), 9);
  expectSlabsAreFoldsOfThinSlices(
      oblique, ReslicePlane::oblique(oblique.geometry().voxelToWorld({11, 9, 5}), {0.1, 0.4, 1},
                                     0.5, 11, 9));
  // Axis-aligned (the separable path), between voxel centres.
  const Volume aligned = randomVolume(identityMatrix(), 9);
  expectSlabsAreFoldsOfThinSlices(
      aligned,
      ReslicePlane::axial(aligned.geometry().voxelToWorld({10.3, 8.6, 5.2}), 0.37, 23, 19));
  expectSlabsAreFoldsOfThinSlices(
      aligned,
      ReslicePlane::sagittal(aligned.geometry().voxelToWorld({10.3, 8.6, 5.2}), 0.41, 17, 9));
}

TEST(Reslicer, AxisAlignedBetweenVoxelCentresIsTrilinear) {
  const Volume v = randomVolume(identityMatrix(), 4);
  for (const std::string name : {"axial", "coronal", "sagittal"}) {
    // Centred near a corner, so part of the plane is padding.
    for (const Vec3 at : {Vec3{10.3, 8.6, 5.2}, Vec3{1.2, 2.7, 0.4}}) {
      const ReslicePlane plane =
          ReslicePlane::named(name, v.geometry().voxelToWorld(at), 0.37, 31, 27);
      const SliceImage s = Reslicer().reslice(v, plane);
      for (int y = 0; y < plane.height(); ++y)
        for (int x = 0; x < plane.width(); ++x) {
          const Vec3 ijk = voxelIndex(v.geometry(), plane.pixelCentre(x, y));
          ASSERT_EQ(s.inside(x, y), insideExtent(v, ijk)) << name << x << "," << y;
          ASSERT_NEAR(s.at(x, y), s.inside(x, y) ? trilinear(v, ijk) : -1024.0, 1e-3);
        }
    }
  }
}

TEST(Reslicer, OutsideTheVolumeIsPadding) {
  const Volume v = randomVolume(rotation(0.4, 0.0));
  // Centred on the volume's corner voxel: about three quarters of the plane lie outside.
  const ReslicePlane plane =
      ReslicePlane::oblique(v.geometry().voxelToWorld({0, 0, 5}), {0.1, 0.2, 1}, 0.6, 21, 21);
  for (float padding : {-1024.0f, -3000.0f}) {
    Reslicer::Options o;
    o.padding = padding;
    const SliceImage s = Reslicer(o).reslice(v, plane);
    int outside = 0;
    for (int y = 0; y < 21; ++y)
      for (int x = 0; x < 21; ++x) {
        const Vec3 ijk = voxelIndex(v.geometry(), plane.pixelCentre(x, y));
        if (insideExtent(v, ijk)) {
          ASSERT_TRUE(s.inside(x, y));
          ASSERT_NEAR(s.at(x, y), trilinear(v, ijk), 1e-3);
        } else {
          ASSERT_FALSE(s.inside(x, y));
          ASSERT_EQ(s.at(x, y), padding);
          ++outside;
        }
      }
    EXPECT_GT(outside, 200);
    EXPECT_LT(outside, 21 * 21 - 50);
  }
  // Entirely outside: all padding, no statistics.
  const SliceImage far =
      Reslicer().reslice(v, ReslicePlane::axial(v.geometry().voxelToWorld({0, 0, 40}), 1, 8, 8));
  EXPECT_EQ(far.statistics().count, 0u);
  EXPECT_EQ(far.at(3, 3), -1024.0f);
}

void expectTheBlendOfTheTwoPhases(const Volume& a, const Volume& b, const ReslicePlane& plane) {
  const double w = 0.3;
  const SliceImage blended = Reslicer().reslice(a, b, w, plane);
  const SliceImage ra = Reslicer().reslice(a, plane), rb = Reslicer().reslice(b, plane);
  const SliceImage ofBlend = Reslicer().reslice(temporalBlend(a, b, w), plane);
  for (int y = 0; y < 11; ++y)
    for (int x = 0; x < 13; ++x) {
      ASSERT_NEAR(blended.at(x, y), (1 - w) * ra.at(x, y) + w * rb.at(x, y), 1e-3);
      // TemporalBlend rounds each voxel to int16: at most half a HU apart.
      ASSERT_NEAR(blended.at(x, y), ofBlend.at(x, y), 0.5 + 1e-3);
    }
  PhaseSeries series;
  series.add(a, 0);
  series.add(b, 50);
  const SliceImage atTime = Reslicer().reslice(series, 0.15, plane);  // 30 % of the way to b
  EXPECT_LT(SliceImage::maxAbsDifference(atTime, blended), 1e-3);
  PhaseSeries one;
  one.add(a, 0);
  EXPECT_EQ(SliceImage::maxAbsDifference(Reslicer().reslice(one, 0.4, plane), ra), 0.0);
  EXPECT_THROW(Reslicer().reslice(a, b, 1.5, plane), std::invalid_argument);
}

TEST(Reslicer, ACardiacTimeBlendsTheBracketingPhases) {
  const Volume a = randomVolume(identityMatrix(), 1), b = randomVolume(identityMatrix(), 2);
  for (const ReslicePlane& plane :
       {ReslicePlane::oblique(a.geometry().voxelToWorld({11, 9, 5}), {0.3, 0.2, 1}, 0.5, 13, 11),
        ReslicePlane::axial(a.geometry().voxelToWorld({11.2, 9.3, 5.6}), 0.5, 13, 11)})
    expectTheBlendOfTheTwoPhases(a, b, plane);
}

TEST(Reslicer, ThreadsDoNotChangeTheImage) {
  const Volume v = randomVolume(rotation(0.3, 0.3));
  const ReslicePlane plane =
      ReslicePlane::oblique(v.geometry().voxelToWorld({11, 9, 5}), {0.3, 0.2, 1}, 0.3, 31, 29);
  Reslicer::Options one, three;
  one.threads = 1;
  three.threads = 3;
  one.mode = three.mode = SlabMode::Mean;
  one.slabMm = three.slabMm = 3;
  EXPECT_EQ(SliceImage::maxAbsDifference(Reslicer(one).reslice(v, plane),
                                         Reslicer(three).reslice(v, plane)),
            0.0);
}

TEST(Reslicer, RefusesABadSlab) {
  const Volume v = randomVolume();
  const auto plane = voxelLayer(v, 3);
  Reslicer::Options o;
  o.mode = SlabMode::Mip;
  EXPECT_THROW(Reslicer(o).reslice(v, plane), std::invalid_argument);  // no thickness
  o.slabMm = -1;
  EXPECT_THROW(Reslicer(o).reslice(v, plane), std::invalid_argument);
  EXPECT_THROW(parseSlabMode("max"), std::invalid_argument);
  EXPECT_THROW(parseResliceInterpolation("cubic"), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
