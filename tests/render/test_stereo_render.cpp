// Stereo through the renderers: the eye cameras carry the rig's matrices, a bright voxel lands on
// the same row in both eyes where the rig projects it, a fronto-parallel slab's two images differ
// by a horizontal shift only, and one mapper's textures serve both eyes.
#include <gtest/gtest.h>

#include <cmath>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>

#include "core/raycast/StereoRig.h"
#include "render/CameraSetup.h"
#include "render/OffscreenRender.h"
#include "render/StereoCamera.h"

using namespace cardio;

namespace {

VolumeGeometry cube(int n) {
  VolumeGeometry g;
  g.dimensions = {n, n, n};
  g.spacing = {1, 1, 1};
  g.origin = {-5, 7, 2};
  return g;
}

// White, opaque above 500 HU, nothing at the -1000 HU background.
TransferFunction brightTf() {
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(0, 0.0);
  tf.addOpacity(500, 0.8);
  tf.addOpacity(3071, 0.8);
  tf.addColor(0, {1, 1, 1});
  return tf;
}

struct Centroid {
  double x = 0, y = 0, weight = 0;
};

Centroid centroid(const RgbaImage& image) {
  Centroid c;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const double w = image.pixel(x, y)[0];
      c.x += w * x, c.y += w * y, c.weight += w;
    }
  c.x /= c.weight, c.y /= c.weight;
  return c;
}

// Pixel coordinates (px, py as in RENDERING.md) of world point p through an eye's P * V.
std::array<double, 2> projectToPixel(const StereoRig& rig, StereoEye eye, const Vec3& p, int w,
                                     int h) {
  const auto v = rig.view(eye), m = rig.projection(eye);
  double e[4] = {0, 0, 0, 0}, c[4] = {0, 0, 0, 0};
  const double in[4] = {p[0], p[1], p[2], 1};
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) e[r] += v[4 * r + k] * in[k];
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) c[r] += m[4 * r + k] * e[k];
  return {(c[0] / c[3] + 1) / 2 * w - 0.5, (c[1] / c[3] + 1) / 2 * h - 0.5};
}

StereoSettings paper() {
  StereoSettings s;
  s.preset = StereoPreset::Paper;
  return s;
}

StereoSettings physical() {
  StereoSettings s;
  s.preset = StereoPreset::Physical;
  s.physical.eyeSeparationMm = 40;  // the 32 mm cube sits about 110 mm away
  return s;
}

}  // namespace

TEST(StereoCamera, EyeCamerasCarryTheRigsViewAndProjection) {
  const auto mono = makeCamera(cube(32), ViewSpec{});
  for (const StereoSettings& settings : {paper(), physical()}) {
    const StereoRig rig = StereoCamera::rig(mono, 0.75, settings);
    for (StereoEye eye : {StereoEye::Left, StereoEye::Right}) {
      const auto camera = StereoCamera::eyeCamera(mono, rig, eye);
      const auto v = rig.view(eye), p = rig.projection(eye);
      // Any aspect: the explicit projection ignores the window's.
      vtkMatrix4x4* composite = camera->GetCompositeProjectionTransformMatrix(3.0, -1, 1);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
          EXPECT_NEAR(camera->GetViewTransformMatrix()->GetElement(r, c), v[4 * r + c], 1e-9);
          double pv = 0;
          for (int k = 0; k < 4; ++k) pv += p[4 * r + k] * v[4 * k + c];
          EXPECT_NEAR(composite->GetElement(r, c), pv, 1e-9 * (1 + std::abs(pv)));
        }
      // vtkCamera's own frustum terms give the same matrix where a copy drops the explicit one.
      camera->UseExplicitProjectionTransformMatrixOff();
      vtkMatrix4x4* own = camera->GetProjectionTransformMatrix(3.0, -1, 1);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(own->GetElement(r, c), p[4 * r + c], 1e-9);
      // Parallel axes: the eye looks the way the mono camera does.
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(camera->GetDirectionOfProjection()[a], mono->GetDirectionOfProjection()[a],
                    1e-12);
    }
  }
  const auto parallel = makeCamera(cube(32), ViewSpec::parse("0,0,1,parallel"));
  EXPECT_THROW(StereoCamera::rig(parallel, 1.0, physical()), std::invalid_argument);
}

TEST(StereoRender, BrightVoxelLandsOnTheSameRowInBothEyesWhereTheRigProjectsIt) {
  Volume volume(cube(33));
  const std::array<int, 3> voxel{20, 15, 12};
  volume.at(voxel[0], voxel[1], voxel[2]) = 3000;
  const Vec3 world = volume.geometry().voxelToWorld({20.0, 15.0, 12.0});
  const int w = 160, h = 120;
  for (const std::string mapper : {"softrc", "hwrc", "3dtm", "vtk-gpu"}) {
    for (const StereoSettings& settings : {paper(), physical()}) {
      RenderRequest request;
      request.mapper = mapper;
      request.width = w, request.height = h;
      request.step = 0.25;
      request.jitter = false;
      request.stereo = settings;
      const RenderResult result = renderTimed(volume, brightTf(), request);
      const Centroid l = centroid(result.image), r = centroid(result.rightEye);
      const std::string what = mapper + " " + stereoPresetName(settings.preset);
      ASSERT_GT(l.weight, 0.5) << what;
      ASSERT_GT(r.weight, 0.5) << what;
      EXPECT_LT(std::abs(l.y - r.y), 0.25) << what;  // no vertical parallax
      const auto cameras = requestCameras(volume.geometry(), request);
      const StereoRig rig =
          StereoCamera::rig(makeCamera(volume.geometry(), request.view), double(h) / w, settings);
      const auto pl = projectToPixel(rig, StereoEye::Left, world, w, h);
      const auto pr = projectToPixel(rig, StereoEye::Right, world, w, h);
      EXPECT_NEAR(l.x, pl[0], 1.0) << what;
      EXPECT_NEAR(l.y, pl[1], 1.0) << what;
      EXPECT_NEAR(r.x, pr[0], 1.0) << what;
      EXPECT_NEAR(r.y, pr[1], 1.0) << what;
      EXPECT_GT(std::abs(pl[0] - pr[0]), 3.0) << what;  // a real disparity was measured
    }
  }
}

TEST(StereoRender, FrontoParallelSlabEyesDifferByAHorizontalShiftOnly) {
  // A two-voxel slab at constant j, facing the anterior camera, with a checker pattern in it.
  Volume volume(cube(48));
  for (int k = 6; k < 42; ++k)
    for (int i = 6; i < 42; ++i)
      if ((i / 6 + k / 6) % 2 == 0) volume.at(i, 30, k) = volume.at(i, 31, k) = 3000;
  const int w = 160, h = 160;
  RenderRequest request;
  request.mapper = "hwrc";
  request.width = w, request.height = h;
  request.view = ViewSpec::parse("0,0,1");
  request.step = 0.25;
  request.jitter = false;
  request.stereo = physical();
  const RenderResult result = renderTimed(volume, brightTf(), request);
  const RgbaImage &left = result.image, &right = result.rightEye;
  // right(x, y) = left(x - dx, y - dy): the best shift over a window of candidates.
  auto mismatch = [&](int dx, int dy) {
    double sum = 0;
    int n = 0;
    for (int y = 20; y < h - 20; ++y)
      for (int x = 40; x < w - 40; ++x) {
        const double d = right.pixel(x, y)[0] - left.pixel(x - dx, y - dy)[0];
        sum += d * d, ++n;
      }
    return std::sqrt(sum / n);
  };
  int bestDx = 0, bestDy = 0;
  double best = 1e300;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -30; dx <= 30; ++dx)
      if (mismatch(dx, dy) < best) best = mismatch(dx, dy), bestDx = dx, bestDy = dy;
  EXPECT_EQ(bestDy, 0);
  // The slab's depth: the camera distance plus the slab centre's offset behind the focal point.
  const auto mono = makeCamera(volume.geometry(), request.view);
  const StereoRig rig = StereoCamera::rig(mono, 1.0, physical());
  const double depth = mono->GetDistance() +
                       (volume.geometry().voxelToWorld({0, 30.5, 0})[1] - mono->GetFocalPoint()[1]);
  EXPECT_NEAR(bestDx, rig.disparityNdc(depth) * w / 2, 1.0);
  EXPECT_NE(bestDx, 0);
  // What is left after the shift is edge sampling, far below the unshifted mismatch.
  EXPECT_LT(best, 0.15 * mismatch(0, 0)) << best << " vs " << mismatch(0, 0);
}

TEST(StereoRender, BothEyesShareOneUploadOfTheVolume) {
  Volume volume(cube(40));
  volume.at(20, 20, 20) = 3000;
  RenderRequest request;
  request.width = request.height = 64;
  request.repeats = 3;
  for (const std::string mapper : {"hwrc", "3dtm"}) {
    request.mapper = mapper;
    request.stereo.reset();
    EXPECT_EQ(renderTimed(volume, brightTf(), request).volumeUploads, 1) << mapper;
    request.stereo = StereoSettings{};
    const RenderResult stereo = renderTimed(volume, brightTf(), request);
    EXPECT_EQ(stereo.volumeUploads, 1) << mapper << ": both eyes, three repeats";
    EXPECT_FALSE(stereo.rightEye.empty());
  }
}
