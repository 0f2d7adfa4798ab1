// SOFTRC against closed-form emission-absorption integrals and against the reference (the same
// code in double at 1/16 voxel) on the hard cases of RENDERING.md.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include <vtkCamera.h>
#include <vtkNew.h>

#include "core/raycast/CroppingRegions.h"
#include "core/ImageError.h"
#include "render/CameraSetup.h"
#include "render/SoftwareRaycaster.h"
#include "io/PresetLibrary.h"
#include "render/RayExtremeCheck.h"

using namespace cardio;

namespace {

const Rgb kBackground{0.1, 0.2, 0.3};
const Rgb kColour{0.9, 0.5, 0.2};

VolumeGeometry geometry(std::array<int, 3> dims, Vec3 spacing = {1, 1, 1}) {
  VolumeGeometry g;
  g.dimensions = dims;
  g.spacing = spacing;
  g.origin = {-7.0, 3.0, 11.0};
  return g;
}

// Constant colour; opacity `alpha` per mm for HU >= 300 (a sharp step at 300), none below.
TransferFunction stepTf(double alpha) {
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(299, 0.0);
  tf.addOpacity(300, alpha);
  tf.addOpacity(3071, alpha);
  tf.addColor(0, kColour);
  return tf;
}

// HU = 300 + 400 (R - r) (r in mm from the box centre), clamped: the HU 300 isosurface is the
// sphere of radius R, and the field is nearly linear where trilinear sampling reads it.
Volume sphereVolume(const VolumeGeometry& g, double radiusMm) {
  Volume v(g);
  const Vec3 c = g.voxelToWorld(
      {0.5 * (g.dimensions[0] - 1), 0.5 * (g.dimensions[1] - 1), 0.5 * (g.dimensions[2] - 1)});
  for (int k = 0; k < g.dimensions[2]; ++k)
    for (int j = 0; j < g.dimensions[1]; ++j)
      for (int i = 0; i < g.dimensions[0]; ++i) {
        const Vec3 p = g.voxelToWorld({double(i), double(j), double(k)});
        const double r = std::hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
        v.at(i, j, k) =
            int16_t(std::lround(std::clamp(300 + 400 * (radiusMm - r), -1000.0, 2000.0)));
      }
  return v;
}

double closedForm(double colour, double background, double tau, double length) {
  const double t = std::exp(-tau * length);
  return colour * (1 - t) + background * t;
}

double tauOf(double alpha) { return -std::log1p(-alpha); }

RaycastSettings softrc(double step) {
  RaycastSettings s;
  s.stepVoxels = step;
  s.background = kBackground;
  s.earlyTermination = 1.0;  // measured separately below
  return s;
}

RaycastSettings reference() {
  RaycastSettings s = RaycastSettings::reference();
  s.background = kBackground;
  return s;
}

// Checks every pixel against `expectedLength(ray)` (mm inside the emitting medium, < 0 to skip).
template <typename Length>
int expectClosedForm(const RgbaImage& image, const RayCamera& cam, double tau, double relTol,
                     Length expectedLength) {
  int checked = 0;
  for (int py = 0; py < image.height(); ++py)
    for (int px = 0; px < image.width(); ++px) {
      const double L = expectedLength(cam.pixelRay(px, py));
      if (L < 0) continue;
      for (int ch = 0; ch < 3; ++ch) {
        const double e = closedForm(kColour[ch], kBackground[ch], tau, L);
        const double v = image.pixel(px, py)[ch];
        if (!(std::abs(v - e) <= relTol * e + 1e-6)) {
          ADD_FAILURE() << "pixel " << px << "," << py << " channel " << ch << " chord " << L
                        << ": " << v << " vs closed form " << e;
          return -1;
        }
      }
      ++checked;
    }
  return checked;
}

double chordOfBox(const Ray& ray, const VolumeGeometry& g) {
  const RayInterval r = RayCamera::clipToVolume(ray, g);
  return r.empty() ? -1.0 : r.exit - r.enter;
}

// Chord through the sphere of radius R about the box centre, for rays well inside it.
double chordOfSphere(const Ray& ray, const VolumeGeometry& g, double radius, double inner) {
  const Vec3 c = g.voxelToWorld(
      {0.5 * (g.dimensions[0] - 1), 0.5 * (g.dimensions[1] - 1), 0.5 * (g.dimensions[2] - 1)});
  double along = 0, d2 = 0;
  for (int a = 0; a < 3; ++a) along += (c[a] - ray.origin[a]) * ray.direction[a];
  for (int a = 0; a < 3; ++a) {
    const double d = ray.origin[a] + along * ray.direction[a] - c[a];
    d2 += d * d;
  }
  if (d2 > inner * inner * radius * radius) return -1.0;
  return 2 * std::sqrt(radius * radius - d2);
}

double maxAbsDifference(const RgbaImage& a, const RgbaImage& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.rgba().size(); ++i)
    m = std::max(m, std::abs(double(a.rgba()[i]) - b.rgba()[i]));
  return m;
}

bool allFinite(const RgbaImage& image) {
  for (float v : image.rgba())
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

TEST(SoftwareRaycaster, ConstantBoxMatchesTheClosedForm) {
  const VolumeGeometry g = geometry({24, 20, 16}, {1.0, 1.5, 0.8});
  const Volume box(g, 400);
  const double alpha = 0.2;
  const SoftwareRaycaster rc(box, stepTf(alpha));
  for (const ViewSpec& view : {ViewSpec{0, 0, 1, true}, ViewSpec{}}) {
    const RayCamera cam = rayCamera(makeCamera(g, view), 96, 80);
    for (const RaycastSettings& s : {reference(), softrc(0.5), softrc(1.0)}) {
      const RgbaImage image = rc.render(cam, s);
      const int n = expectClosedForm(image, cam, tauOf(alpha), 1e-3,
                                     [&](const Ray& ray) { return chordOfBox(ray, g); });
      EXPECT_GT(n, 1100);
    }
  }
  // Along +y in the parallel view every hit chord is exactly the y extent.
  const RayCamera cam = rayCamera(makeCamera(g, {0, 0, 1, true}), 96, 80);
  const Ray centre = cam.pixelRay(48, 40);
  EXPECT_NEAR(chordOfBox(centre, g), 19 * 1.5, 1e-9);
}

TEST(SoftwareRaycaster, SphereMatchesTheClosedFormInside) {
  const VolumeGeometry g = geometry({48, 48, 48});
  const double radius = 18, alpha = 0.04;
  const Volume sphere = sphereVolume(g, radius);
  const SoftwareRaycaster rc(sphere, stepTf(alpha));
  const RayCamera cam = rayCamera(makeCamera(g, {30, -20, 1.6}), 96, 96);
  auto chord = [&](const Ray& ray) { return chordOfSphere(ray, g, radius, 0.8); };
  const RgbaImage ref = rc.render(cam, reference());
  EXPECT_GT(expectClosedForm(ref, cam, tauOf(alpha), 1e-3, chord), 1500);
  const RgbaImage fast = rc.render(cam, softrc(0.25));
  expectClosedForm(fast, cam, tauOf(alpha), 1e-3, chord);
  // and against the reference everywhere inside
  auto inside = [&](const Ray& ray) { return chordOfSphere(ray, g, radius, 0.8); };
  for (int py = 0; py < 96; ++py)
    for (int px = 0; px < 96; ++px) {
      if (inside(cam.pixelRay(px, py)) < 0) continue;
      for (int ch = 0; ch < 3; ++ch)
        ASSERT_NEAR(fast.pixel(px, py)[ch], ref.pixel(px, py)[ch], 1e-3 * ref.pixel(px, py)[ch]);
    }
}

TEST(SoftwareRaycaster, ConvergesToTheReferenceAsTheStepShrinks) {
  const VolumeGeometry g = geometry({40, 40, 40});
  const Volume sphere = sphereVolume(g, 15);
  TransferFunction tf;  // a smooth ramp with colour varying along HU
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(200, 0.0);
  tf.addOpacity(1200, 0.3);
  tf.addColor(200, {1, 0.2, 0});
  tf.addColor(1200, {0.2, 0.6, 1});
  const SoftwareRaycaster rc(sphere, tf);
  const RayCamera cam = rayCamera(makeCamera(g, {}), 96, 96);
  const RgbaImage ref = rc.render(cam, reference());
  double previous = 1e9;
  for (double step : {1.0, 0.5, 0.25}) {
    RaycastSettings s = softrc(step);
    s.earlyTermination = 1.0;
    const double rmse = ImageError::footprint(rc.render(cam, s), ref).rmse;
    EXPECT_LT(rmse, 0.5) << "step " << step;  // 0..255 scale
    EXPECT_LE(rmse, previous * 1.05) << "step " << step;
    previous = rmse;
  }
}

TEST(SoftwareRaycaster, OpaqueInOneStepStaysFiniteAndClose) {
  const VolumeGeometry g = geometry({40, 40, 40});
  const Volume sphere = sphereVolume(g, 15);
  const RayCamera cam = rayCamera(makeCamera(g, {}), 96, 96);
  // Opacity capped just below 1 per mm (tau ~ 13.8 / mm): the surface is opaque within 0.3 mm.
  TransferFunction tf = stepTf(1.0);
  const SoftwareRaycaster flat(sphere, tf);
  const RgbaImage ref = flat.render(cam, reference());
  const RgbaImage image = flat.render(cam, softrc(0.5));
  ASSERT_TRUE(allFinite(image));
  EXPECT_GT(ref.pixel(48, 48)[3], 0.999);
  ImageError e = ImageError::footprint(image, ref);
  EXPECT_LT(e.rmse, 0.01);   // measured 0.0007 (0..255 scale)
  EXPECT_LT(e.maxAbs, 0.1);  // measured 0.028
  // With colour changing along HU the table's mean segment colour ignores the attenuation inside
  // the segment: a 0.5-voxel step (200 HU here) shows a mix of the first 200 HU's colours where
  // light only comes from the first 0.1 mm. That is the contract's pre-integration, bounded by
  // the colour change over one step.
  tf.addColor(300, {1, 0, 0});
  tf.addColor(2000, {0, 0, 1});
  const SoftwareRaycaster ramp(sphere, tf);
  const RgbaImage rampRef = ramp.render(cam, reference());
  const RgbaImage rampImage = ramp.render(cam, softrc(0.5));
  ASSERT_TRUE(allFinite(rampImage));
  e = ImageError::footprint(rampImage, rampRef);
  EXPECT_LT(e.rmse, 5.0);  // measured 3.4
  EXPECT_LT(e.maxAbs, 200.0 / 1700 * 255);
}

TEST(SoftwareRaycaster, TinyStepOnATinyVolumeIsStable) {
  const VolumeGeometry g = geometry({6, 6, 6});
  const Volume v = sphereVolume(g, 2.2);
  const SoftwareRaycaster rc(v, stepTf(0.3));
  const RayCamera cam = rayCamera(makeCamera(g, {}), 12, 12);
  RaycastSettings s = softrc(1e-3);  // ~10^4 segments of alpha ~ 4e-4 per ray
  const RgbaImage single = rc.render(cam, s);
  s.precision = Precision::Double;
  const RgbaImage twice = rc.render(cam, s);
  ASSERT_TRUE(allFinite(single));
  const ImageError precision = ImageError::footprint(single, twice);
  EXPECT_GT(precision.pixels, 20u);
  EXPECT_LT(precision.maxAbs, 0.01);  // float accumulation over 10^4 steps: measured 0.0004
  // Against the 1/16-voxel reference: at 400 HU per voxel the 8-HU table bins, not the step,
  // limit how close the two get (measured 0.84 on the 0..255 scale).
  EXPECT_LT(ImageError::footprint(twice, rc.render(cam, reference())).maxAbs, 1.5);
}

TEST(SoftwareRaycaster, CameraInsideTheVolumeStartsAtTheNearPlane) {
  const VolumeGeometry g = geometry({32, 32, 32});
  const Volume box(g, 400);
  const double alpha = 0.05;
  const SoftwareRaycaster rc(box, stepTf(alpha));
  const Vec3 c = g.voxelToWorld({15.5, 15.5, 15.5});
  vtkNew<vtkCamera> camera;
  camera->SetPosition(c[0] - 3, c[1] - 2, c[2] + 1);
  camera->SetFocalPoint(c[0] + 10, c[1] + 4, c[2] - 2);
  camera->SetViewAngle(60);
  camera->SetClippingRange(0.5, 200);
  const RayCamera cam = rayCamera(camera, 64, 48);
  for (const RaycastSettings& s : {reference(), softrc(0.5)}) {
    const RgbaImage image = rc.render(cam, s);
    // Every ray starts inside: the whole image is covered and the chord runs from t = 0.
    const int n = expectClosedForm(image, cam, tauOf(alpha), 1e-3, [&](const Ray& ray) {
      const RayInterval r = RayCamera::clipToVolume(ray, g);
      EXPECT_DOUBLE_EQ(r.enter, 0.0);
      return r.exit - r.enter;
    });
    EXPECT_EQ(n, 64 * 48);
  }
}

TEST(SoftwareRaycaster, GrazingRaysAlongTheBoxFacesAreFiniteAndConsistent) {
  const VolumeGeometry g = geometry({9, 9, 9});
  const Volume box(g, 400);
  const SoftwareRaycaster rc(box, stepTf(0.2));
  // Orthographic rays along +y with pixel centres exactly on the x and z faces and edges.
  const Vec3 o = g.origin;
  const RayCamera cam({4.5, 0, 0, o[0] + 4, 0, 0, 15, o[1] + 5, 0, 4.5, 0, o[2] + 4, 0, 0, 0, 1}, 9,
                      9);
  const RgbaImage ref = rc.render(cam, reference());
  const RgbaImage fast = rc.render(cam, softrc(0.5));
  ASSERT_TRUE(allFinite(ref));
  ASSERT_TRUE(allFinite(fast));
  EXPECT_LT(maxAbsDifference(ref, fast), 1e-5);
  for (int py = 0; py < 9; ++py)
    for (int px = 0; px < 9; ++px) {
      const float* p = ref.pixel(px, py);
      const double full = closedForm(kColour[0], kBackground[0], tauOf(0.2), 8);
      // A face ray is either inside the closed box (full chord) or not (background).
      EXPECT_TRUE(std::abs(p[0] - full) < 1e-5 || std::abs(p[0] - kBackground[0]) < 1e-7)
          << px << "," << py << " " << p[0];
    }
  // Diagonal rays through the corners of a perspective view stay finite too.
  EXPECT_TRUE(allFinite(rc.render(rayCamera(makeCamera(g, {45, 35.26, 1}), 33, 33), softrc(0.5))));
}

TEST(SoftwareRaycaster, AnisotropicSpacingMatchesTheClosedForm) {
  const VolumeGeometry g = geometry({64, 64, 18}, {0.35, 0.35, 1.25});
  const double radius = 9, alpha = 0.08;
  const Volume sphere = sphereVolume(g, radius);
  const SoftwareRaycaster rc(sphere, stepTf(alpha));
  const RayCamera cam = rayCamera(makeCamera(g, {30, -20, 1.8}), 80, 80);
  auto chord = [&](const Ray& ray) { return chordOfSphere(ray, g, radius, 0.7); };
  const RgbaImage ref = rc.render(cam, reference());
  EXPECT_GT(expectClosedForm(ref, cam, tauOf(alpha), 3e-3, chord), 800);
  const RgbaImage fast = rc.render(cam, softrc(0.5));
  expectClosedForm(fast, cam, tauOf(alpha), 3e-3, chord);
}

TEST(SoftwareRaycaster, ObliqueDirectionMatrixEqualsTheRotatedScene) {
  VolumeGeometry g = geometry({40, 36, 44}, {1.0, 1.2, 0.8});
  const Volume straight = sphereVolume(g, 13);
  // Rotation by 40 degrees about (1, 2, 3) / |.|, applied to the volume and the camera alike.
  const double ax[3] = {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)};
  const double a = 40 * M_PI / 180, c = std::cos(a), s = std::sin(a);
  Mat3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      R[i][j] = (i == j ? c : 0) + (1 - c) * ax[i] * ax[j] +
                s * (i == j ? 0 : (((j - i + 3) % 3 == 1) ? -ax[3 - i - j] : ax[3 - i - j]));
  auto rotate = [&](const double* p) {
    Vec3 out{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out[i] += R[i][j] * p[j];
    return out;
  };
  VolumeGeometry og = g;
  og.direction = R;
  og.origin = rotate(g.origin.data());
  Volume oblique(og);
  std::copy(straight.data(), straight.data() + straight.voxelCount(), oblique.data());

  const auto cam1 = makeCamera(g, {});
  vtkNew<vtkCamera> cam2;
  cam2->SetPosition(rotate(cam1->GetPosition()).data());
  cam2->SetFocalPoint(rotate(cam1->GetFocalPoint()).data());
  cam2->SetViewUp(rotate(cam1->GetViewUp()).data());
  cam2->SetViewAngle(cam1->GetViewAngle());
  cam2->SetClippingRange(cam1->GetClippingRange());
  TransferFunction tf = stepTf(0.1);
  tf.addColor(300, {1, 0, 0});
  tf.addColor(2000, {0, 1, 1});
  const RgbaImage a1 = SoftwareRaycaster(straight, tf).render(rayCamera(cam1, 80, 72), softrc(0.5));
  const RgbaImage a2 = SoftwareRaycaster(oblique, tf).render(rayCamera(cam2, 80, 72), softrc(0.5));
  EXPECT_GT(ImageError::footprint(a1, a2).pixels, 400u);
  EXPECT_LT(maxAbsDifference(a1, a2), 1e-4);
}

TEST(SoftwareRaycaster, EmptyTransferFunctionGivesTheBackgroundExactly) {
  const VolumeGeometry g = geometry({20, 20, 20});
  const Volume v = sphereVolume(g, 7);
  const SoftwareRaycaster rc(v, TransferFunction());
  const RayCamera cam = rayCamera(makeCamera(g, {}), 40, 40);
  for (const RaycastSettings& s : {reference(), softrc(0.5)}) {
    const RgbaImage image = rc.render(cam, s);
    for (int py = 0; py < 40; ++py)
      for (int px = 0; px < 40; ++px) {
        const float* p = image.pixel(px, py);
        for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(p[ch], float(kBackground[ch]));
        ASSERT_EQ(p[3], 0.0f);
      }
  }
}

TEST(SoftwareRaycaster, OneVoxelThickVolumeIsFinite) {
  for (const std::array<int, 3> dims :
       {std::array<int, 3>{16, 16, 1}, {16, 1, 16}, {1, 16, 16}, {1, 1, 1}}) {
    const VolumeGeometry g = geometry(dims);
    const Volume v(g, 500);
    const SoftwareRaycaster rc(v, stepTf(0.5));
    for (const ViewSpec& view : {ViewSpec{}, ViewSpec{0, 0, 1, true}}) {
      const RayCamera cam = rayCamera(makeCamera(g, view), 24, 24);
      const RgbaImage ref = rc.render(cam, reference());
      const RgbaImage fast = rc.render(cam, softrc(0.5));
      ASSERT_TRUE(allFinite(ref));
      ASSERT_TRUE(allFinite(fast));
      EXPECT_LT(maxAbsDifference(ref, fast), 1e-5);
      RaycastSettings mip = softrc(0.5);
      mip.blend = BlendMode::Mip;
      ASSERT_TRUE(allFinite(rc.render(cam, mip)));
    }
  }
}

// A single slice is a slab one spacing thick (RENDERING.md, Geometry): a ray crossing both faces
// of a constant slab meets spacing / |cos| of it, whatever the step, in parallel and perspective
// views, computed here from the ray alone.
TEST(SoftwareRaycaster, OneVoxelThickVolumeIsASlabOneSpacingThick) {
  const VolumeGeometry g = geometry({20, 1, 16}, {1.0, 2.5, 1.0});
  const Volume slab(g, 500);
  const double alpha = 0.3;
  const SoftwareRaycaster rc(slab, stepTf(alpha));
  const double centreY = g.origin[1];
  for (const ViewSpec& view : {ViewSpec{0, 0, 1, true}, ViewSpec{25, 15, 1.3, false}}) {
    const RayCamera cam = rayCamera(makeCamera(g, view), 48, 48);
    // Chord through y in [centre - 1.25, centre + 1.25] for rays crossing both faces well inside
    // the x and z extent; -1 (skipped) for rays near or through the side faces.
    auto chord = [&](const Ray& ray) {
      if (std::abs(ray.direction[1]) < 1e-9) return -1.0;
      for (double face : {centreY - 1.25, centreY + 1.25}) {
        const double t = (face - ray.origin[1]) / ray.direction[1];
        const double x = ray.origin[0] + t * ray.direction[0] - g.origin[0];
        const double z = ray.origin[2] + t * ray.direction[2] - g.origin[2];
        if (x < 0.5 || x > 18.5 || z < 0.5 || z > 14.5) return -1.0;
      }
      return 2.5 / std::abs(ray.direction[1]);
    };
    for (const RaycastSettings& s : {reference(), softrc(0.5), softrc(2.0)}) {
      const int n = expectClosedForm(rc.render(cam, s), cam, tauOf(alpha), 1e-4, chord);
      EXPECT_GT(n, 300);
    }
  }
}

TEST(SoftwareRaycaster, EarlyTerminationErrorIsBoundedByTheThreshold) {
  const VolumeGeometry g = geometry({40, 40, 40});
  const Volume sphere = sphereVolume(g, 16);
  TransferFunction tf = stepTf(0.3);
  tf.addColor(300, {1, 1, 0});
  tf.addColor(2000, {0, 0, 1});
  const SoftwareRaycaster rc(sphere, tf);
  const RayCamera cam = rayCamera(makeCamera(g, {}), 64, 64);
  RaycastSettings all = softrc(0.5), early = softrc(0.5);
  all.earlyTermination = 1.0;
  early.earlyTermination = 0.9;
  const double d = maxAbsDifference(rc.render(cam, all), rc.render(cam, early));
  EXPECT_GT(d, 1e-3);  // termination did happen and changed something
  EXPECT_LE(d, 1 - 0.9 + 1e-6);
}

TEST(SoftwareRaycaster, EmptySpaceSkippingChangesNothing) {
  // Several blobs of different HU in air with noise: many empty blocks, many visible ones.
  const VolumeGeometry g = geometry({64, 56, 48}, {0.9, 0.9, 1.1});
  Volume v(g);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 15);
  const double blobs[4][5] = {
      {20, 20, 20, 9, 350}, {44, 30, 24, 12, 180}, {30, 40, 34, 7, 900}, {50, 12, 12, 5, 90}};
  for (int k = 0; k < 48; ++k)
    for (int j = 0; j < 56; ++j)
      for (int i = 0; i < 64; ++i) {
        double hu = -900 + noise(rng);
        for (const auto& b : blobs) {
          const double r = std::hypot(i - b[0], j - b[1], k - b[2]);
          hu = std::max(hu, b[4] + 300 * std::clamp(b[3] - r, -4.0, 0.0) + noise(rng));
        }
        v.at(i, j, k) = int16_t(std::lround(hu));
      }
  const TransferFunction tf = transferFunctionPreset("cardiac");
  const SoftwareRaycaster rc(v, tf);
  int empty = 0;
  for (auto f : rc.grid().emptyFlags()) empty += f;
  EXPECT_GT(empty, int(rc.grid().blockCount()) / 4);
  EXPECT_LT(empty, int(rc.grid().blockCount()));
  for (const ViewSpec& view : {ViewSpec{}, ViewSpec{-60, 40, 1.3}, ViewSpec{90, 0, 1, true}})
    for (double step : {0.5, 1.0}) {
      const RayCamera cam = rayCamera(makeCamera(g, view), 96, 96);
      RaycastSettings on = softrc(step), off = softrc(step);
      off.emptySpaceSkipping = false;
      const RgbaImage a = rc.render(cam, on), b = rc.render(cam, off);
      EXPECT_GT(ImageError::footprint(a, b).pixels, 500u);
      EXPECT_LT(maxAbsDifference(a, b), 1e-5) << "step " << step;
      on.precision = off.precision = Precision::Double;
      EXPECT_LT(maxAbsDifference(rc.render(cam, on), rc.render(cam, off)), 1e-9);
    }
}

TEST(SoftwareRaycaster, MipAndMinIpPickTheExtremeSample) {
  const VolumeGeometry g = geometry({40, 40, 40});
  const Volume sphere = sphereVolume(g, 15);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(2000, 0.5);
  tf.addColor(-1024, {0, 0, 0});
  tf.addColor(2000, {1, 0.5, 0.25});
  const SoftwareRaycaster rc(sphere, tf);
  const RayCamera cam = rayCamera(makeCamera(g, {0, 0, 1, true}), 41, 41);
  RaycastSettings mip = softrc(0.5), minip = softrc(0.5);
  mip.blend = BlendMode::Mip;
  minip.blend = BlendMode::MinIp;
  // The central ray crosses the clamped core (2000 HU) and starts in air (-1000 HU).
  const float* centre = rc.render(cam, mip).pixel(20, 20);
  const double a = tf.opacity(2000);
  EXPECT_NEAR(centre[3], a, 1e-6);
  EXPECT_NEAR(centre[0], 1.0 * a + (1 - a) * kBackground[0], 1e-6);
  const float* low = rc.render(cam, minip).pixel(20, 20);
  EXPECT_NEAR(low[3], tf.opacity(-1000), 1e-6);
  RaycastSettings mipRef = reference();
  mipRef.blend = BlendMode::Mip;
  EXPECT_LT(ImageError::footprint(rc.render(cam, mip), rc.render(cam, mipRef)).rmse, 1.0);
}

// MIP and MinIP are the trilinear field's extreme along each ray (core/mpr/LineExtreme), not
// the best of its samples: against brute force on an anisotropic (1.7 x 1.7 x 2.5 mm) noise
// volume, oblique, at a coarse step (the step no longer matters), in float and double.
TEST(SoftwareRaycaster, MipAndMinIpAreTheFieldsExtremeAlongEachRay) {
  const Volume v = noiseVolume({20, 18, 12}, {1.7, 1.7, 2.5}, 5);
  const SoftwareRaycaster rc(v, linearOpacityTf());
  const RayCamera cam = rayCamera(makeCamera(v.geometry(), {35, -25, 1.2, false}), 48, 48);
  for (Precision precision : {Precision::Float, Precision::Double})
    for (BlendMode blend : {BlendMode::Mip, BlendMode::MinIp}) {
      RaycastSettings s = softrc(1.0);
      s.background = {0, 0, 0};
      s.precision = precision;
      s.blend = blend;
      const RayExtremeResult r =
          checkRayExtremes(v, cam, rc.render(cam, s), blend == BlendMode::Mip, 0.5, 0.01);
      EXPECT_GT(r.pixels, 100);
      EXPECT_GT(r.sampledBelow, r.pixels / 4);  // half-voxel samples would have missed these
    }
}

// The depth image cuts each ray where the depth says. The expected distance is worked out here
// from the vtkCamera's clipping range (perspective depth -> eye distance -> along the ray), not
// with RayCamera::depthDistance, so a wrong depth inversion cannot cancel out; and every hit
// pixel must be checked, the cut ones included (a test that skipped them would pass vacuously).
TEST(SoftwareRaycaster, StopsRaysAtTheDepthImage) {
  const VolumeGeometry g = geometry({24, 24, 24});
  const Volume box(g, 400);
  const double alpha = 0.2;
  const SoftwareRaycaster rc(box, stepTf(alpha));
  const vtkSmartPointer<vtkCamera> camera = makeCamera(g, {});
  ASSERT_FALSE(camera->GetParallelProjection());
  const RayCamera cam = rayCamera(camera, 48, 48);
  RaycastSettings s = softrc(0.5);
  s.depth.assign(48 * 48, 1.0f);
  for (int py = 0; py < 48; ++py)
    for (int px = 0; px < 24; ++px) s.depth[py * 48 + px] = 0.4f + 0.004f * py;  // left half
  const RgbaImage image = rc.render(cam, s);
  double range[2];
  camera->GetClippingRange(range);
  const double n = range[0], f = range[1];
  double view[3];
  camera->GetDirectionOfProjection(view);
  int hits = 0, cut = 0;
  auto expected = [&](int px, int py) {
    const Ray ray = cam.pixelRay(px, py);
    const RayInterval r = RayCamera::clipToVolume(ray, g);
    if (r.empty()) return -1.0;
    ++hits;
    double exit = r.exit;
    const double d = s.depth[py * 48 + px];
    if (d < 1) {
      // OpenGL perspective depth: z_ndc = 2d - 1 at eye distance 2nf / (f + n - z_ndc (f - n));
      // the ray starts on the near plane (eye distance n) and gains cos(ray, view) per mm.
      const double eye = 2 * n * f / (f + n - (2 * d - 1) * (f - n));
      const double cosine =
          ray.direction[0] * view[0] + ray.direction[1] * view[1] + ray.direction[2] * view[2];
      const double t = (eye - n) / cosine;
      if (t < exit) ++cut;
      exit = std::min(exit, t);
    }
    return std::max(exit - r.enter, 0.0);
  };
  int checked = 0;
  for (int py = 0; py < 48; ++py)
    for (int px = 0; px < 48; ++px) {
      const double L = expected(px, py);
      if (L < 0) continue;
      for (int ch = 0; ch < 3; ++ch) {
        const double e = closedForm(kColour[ch], kBackground[ch], tauOf(alpha), L);
        EXPECT_NEAR(image.pixel(px, py)[ch], e, 1e-3 * e + 1e-6) << px << "," << py;
      }
      ++checked;
    }
  EXPECT_EQ(checked, hits);
  EXPECT_GT(hits, 48 * 48 / 4);
  EXPECT_GT(cut, 200) << "the depth must cut many of the left half's rays short";
}

// VTK's cropping regions on a constant box seen in parallel along y, with x and z flipped by the
// direction matrix: a constant medium's pixel is c (1 - exp(-tau L)) over the total kept length
// L, however it is split, and L is worked out here per ray from the region bits (bit rx + 3 ry +
// 9 rz, in data coordinates). Catches a wrong region numbering, planes read in index space, a
// kept piece dropped or a dropped one kept.
TEST(SoftwareRaycaster, CroppingKeepsTheFlaggedRegionsOfAFlippedBox) {
  VolumeGeometry g = geometry({24, 20, 22}, {1.0, 1.5, 1.2});
  g.direction = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}};
  const Volume box(g, 400);
  const double alpha = 0.1;
  const SoftwareRaycaster rc(box, stepTf(alpha));
  const RayCamera cam = rayCamera(makeCamera(g, {0, 0, 1.2, true}), 64, 64);
  // Data bounds: x in [o - 23, o], y in [o, o + 28.5], z in [o - 25.2, o]; planes inside them.
  const std::array<double, 6> planes{g.origin[0] - 16.0, g.origin[0] - 6.0,  g.origin[1] + 20.0,
                                     g.origin[1] + 9.0,  g.origin[2] - 18.0, g.origin[2] - 7.0};
  for (int flags :
       {CroppingRegions::kSubVolume, CroppingRegions::kFence, CroppingRegions::kInvertedFence,
        CroppingRegions::kCross, CroppingRegions::kInvertedCross, 0x1a2b3c4 /* no symmetry */}) {
    RaycastSettings s = softrc(0.5);
    s.cropping.emplace(planes, flags);
    const RgbaImage image = rc.render(cam, s);
    auto regionOf = [](double v, double a, double b) {
      return v < std::min(a, b) ? 0 : v <= std::max(a, b) ? 1 : 2;
    };
    int kept = 0;
    const int checked = expectClosedForm(image, cam, tauOf(alpha), 1e-3, [&](const Ray& ray) {
      const RayInterval r = RayCamera::clipToVolume(ray, g);
      if (r.empty() || std::abs(std::abs(ray.direction[1]) - 1.0) > 1e-9) return -1.0;
      const int rx = regionOf(ray.origin[0], planes[0], planes[1]);
      const int rz = regionOf(ray.origin[2], planes[4], planes[5]);
      const double ya = ray.origin[1] + ray.direction[1] * r.enter;
      const double yb = ray.origin[1] + ray.direction[1] * r.exit;
      const double lo = std::min(ya, yb), hi = std::max(ya, yb);
      const double cuts[4] = {-1e300, std::min(planes[2], planes[3]),
                              std::max(planes[2], planes[3]), 1e300};
      double length = 0;
      for (int ry = 0; ry < 3; ++ry)
        if ((flags >> (rx + 3 * ry + 9 * rz)) & 1)
          length += std::max(0.0, std::min(hi, cuts[ry + 1]) - std::max(lo, cuts[ry]));
      if (length > 0) ++kept;
      return length;
    });
    EXPECT_GT(checked, 1000) << flags;
    EXPECT_GT(kept, 100) << flags;
  }
}

TEST(SoftwareRaycaster, RejectsBadSettings) {
  const VolumeGeometry g = geometry({8, 8, 8});
  const Volume v(g, 0);
  const SoftwareRaycaster rc(v, stepTf(0.5));
  const RayCamera cam = rayCamera(makeCamera(g, {}), 8, 8);
  RaycastSettings s;
  s.stepVoxels = 0;
  EXPECT_THROW(rc.render(cam, s), std::invalid_argument);
  s = RaycastSettings();
  s.earlyTermination = 0;
  EXPECT_THROW(rc.render(cam, s), std::invalid_argument);
  s = RaycastSettings();
  s.depth.assign(7, 1.0f);
  EXPECT_THROW(rc.render(cam, s), std::invalid_argument);
  EXPECT_THROW(parseBlendMode("average"), std::invalid_argument);
  EXPECT_THROW(ViewSpec::parse("30,x,1"), std::invalid_argument);
  EXPECT_THROW(ViewSpec::parse("30,20"), std::invalid_argument);
  EXPECT_THROW(ViewSpec::parse("30,20,0"), std::invalid_argument);
  EXPECT_TRUE(ViewSpec::parse("10,20,2,parallel").parallel);
}
