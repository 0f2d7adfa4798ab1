// 3DTM (vtkTextureSlicerMapper, view-aligned 3D-texture slicing) against SOFTRC at the same
// step, jitter off and no early termination. Slices and rays sample different points, so the
// images agree only approximately; the error must shrink with the slice step. Also: the CPU
// slice polygons, the exact background of an empty transfer function, refused non-int16 input.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkFramebufferPass.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkTextureObject.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/raycast/CroppingRegions.h"
#include "core/ImageError.h"
#include "core/phantom/HeartPhantom.h"
#include "core/raycast/TransferFunction.h"
#include "core/Volume.h"
#include "io/volume/VtkImageConversion.h"
#include "render/FloatTarget.h"
#include "render/CameraSetup.h"
#include "render/OffscreenRender.h"
#include "render/SharedXDisplay.h"
#include "render/SoftwareRaycaster.h"
#include "render/SlicerGeometry.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkTextureSlicerMapper.h"
#include "io/PresetLibrary.h"

namespace cardio {
namespace {

const Rgb kBackground{0.2, 0.4, 0.6};
constexpr int kSize = 128;
const ViewSpec kView{30.0, -20.0, 1.8, false};  // the body fills most of the image

// A smooth test volume: two overlapping Gaussian blobs of contrast in soft tissue, in air.
Volume smoothVolume() {
  VolumeGeometry g;
  g.dimensions = {40, 36, 32};
  g.spacing = {1.0, 1.0, 1.2};
  g.origin = {-20.0, -18.0, -19.0};
  Volume v(g);
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 36; ++j)
      for (int i = 0; i < 40; ++i) {
        const double x = (i - 19.5) / 20.0, y = (j - 17.5) / 18.0, z = (k - 15.5) / 16.0;
        const double body = std::exp(-3.0 * (x * x + y * y + z * z));
        const double blob = std::exp(-12.0 * ((x - 0.2) * (x - 0.2) + y * y + z * z)) +
                            std::exp(-20.0 * ((x + 0.3) * (x + 0.3) + (y - 0.2) * (y - 0.2) +
                                              (z + 0.1) * (z + 0.1)));
        v.at(i, j, k) = static_cast<int16_t>(-1000.0 + 1050.0 * body + 500.0 * blob);
      }
  return v;
}

// A smooth ramp that shows the whole body faintly and the blobs strongly.
TransferFunction smoothTf() {
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(-700, 0.0);
  tf.addOpacity(0, 0.08);
  tf.addOpacity(300, 0.25);
  tf.addOpacity(600, 0.5);
  tf.addColor(-1024, {0.1, 0.1, 0.3});
  tf.addColor(0, {0.8, 0.3, 0.2});
  tf.addColor(300, {1.0, 0.8, 0.5});
  tf.addColor(600, {1.0, 1.0, 0.9});
  return tf;
}

RenderRequest request(const std::string& mapper, double step, const ViewSpec& view = kView) {
  RenderRequest r;
  r.mapper = mapper;
  r.step = step;
  r.width = r.height = kSize;
  r.view = view;
  r.background = kBackground;
  r.earlyTermination = 1.0;
  r.jitter = false;
  return r;
}

double rmse255(const RgbaImage& a, const RgbaImage& b) { return ImageError::whole(a, b).rmse; }

// Fraction of pixels where the volume is seen (alpha above 1/255).
double coverage(const RgbaImage& image) {
  std::size_t seen = 0;
  for (std::size_t p = 0; p < image.pixelCount(); ++p) seen += image.rgba()[4 * p + 3] > 1.0 / 255;
  return static_cast<double>(seen) / image.pixelCount();
}

double slicerError(const Volume& v, const TransferFunction& tf, double step,
                   const ViewSpec& view = kView) {
  const RgbaImage sliced = renderImage(v, tf, request("3dtm", step, view));
  const RgbaImage cast = renderImage(v, tf, request("softrc", step, view));
  EXPECT_GT(coverage(cast), 0.2) << "the view shows too little of the volume to compare";
  const double e = rmse255(sliced, cast);
  // The images must hold a picture, not just agree on the background.
  const RgbaImage blank = renderImage(v, TransferFunction{}, request("softrc", step, view));
  EXPECT_GT(rmse255(cast, blank), 20.0);
  std::cout << "[ 3dtm ] step " << step << ": RMSE " << e << "/255 against SOFTRC (picture "
            << rmse255(cast, blank) << "/255 from the background, coverage " << coverage(cast)
            << ")\n";
  return e;
}

TEST(SlicerGeometry, CubeSeenAlongAnAxisGivesSquaresFarthestFirst) {
  std::array<SlicerGeometry::Point, 8> corners;
  for (int c = 0; c < 8; ++c)
    corners[c] = {c & 1 ? 2.0 : 0.0, c & 2 ? 2.0 : 0.0, c & 4 ? 2.0 : 0.0};
  const SlicerGeometry slices(corners, {1.0, 1.0, -10.0}, {0.0, 0.0, 3.0}, 0.5);
  // Planes at z - (-10) = k * 0.5 strictly inside 0 < z < 2: z = 0.5, 1, 1.5.
  ASSERT_EQ(slices.planeCount(), 3);
  ASSERT_EQ(slices.vertexCount(), 3 * 6);
  const auto& t = slices.triangles();
  for (int plane = 0; plane < 3; ++plane) {
    double area = 0;
    for (int tri = 0; tri < 2; ++tri) {
      const float* p = &t[(6 * plane + 3 * tri) * 3];
      EXPECT_FLOAT_EQ(p[2], 1.5f - 0.5f * plane);  // farthest first
      area += 0.5 * std::abs((p[3] - p[0]) * (p[7] - p[1]) - (p[4] - p[1]) * (p[6] - p[0]));
    }
    EXPECT_NEAR(area, 4.0, 1e-6);
  }
  EXPECT_EQ(SlicerGeometry::boxFaces(corners).size(), 6u * 2 * 3 * 3);
}

TEST(SlicerGeometry, ObliqueCutsAreConvexPolygonsOfTheBox) {
  std::array<SlicerGeometry::Point, 8> corners;
  for (int c = 0; c < 8; ++c)
    corners[c] = {c & 1 ? 3.0 : 0.0, c & 2 ? 2.0 : 0.0, c & 4 ? 1.0 : 0.0};
  const SlicerGeometry slices(corners, {-5.0, -4.0, -6.0}, {1.0, 1.0, 1.0}, 0.1);
  EXPECT_GT(slices.planeCount(), 30);
  const auto& t = slices.triangles();
  for (std::size_t i = 0; i < t.size(); i += 3) {
    EXPECT_GE(t[i], -1e-5f);
    EXPECT_LE(t[i], 3.0f + 1e-5f);
    EXPECT_GE(t[i + 1], -1e-5f);
    EXPECT_LE(t[i + 1], 2.0f + 1e-5f);
    EXPECT_GE(t[i + 2], -1e-5f);
    EXPECT_LE(t[i + 2], 1.0f + 1e-5f);
  }
  EXPECT_THROW(SlicerGeometry(corners, {0, 0, 0}, {0, 0, 0}, 0.1), std::invalid_argument);
  EXPECT_THROW(SlicerGeometry(corners, {0, 0, 0}, {0, 0, 1}, 0.0), std::invalid_argument);
}

TEST(TextureSlicer, MatchesSoftrcAtASmallStep) {
  EXPECT_LE(slicerError(smoothVolume(), smoothTf(), 0.25), 0.02);
}

TEST(TextureSlicer, ErrorFallsAsTheSliceStepShrinks) {
  const Volume v = smoothVolume();
  const TransferFunction tf = smoothTf();
  const double e1 = slicerError(v, tf, 1.0);
  const double e05 = slicerError(v, tf, 0.5);
  const double e025 = slicerError(v, tf, 0.25);
  EXPECT_LT(e05, e1);
  EXPECT_LT(e025, e05);
}

TEST(TextureSlicer, HeartPhantomWithSharpEdgesMatchesSoftrcApproximately) {
  // Sharp chamber walls and noise: slice and ray sample points differ by up to a step.
  const PhaseSeries series = HeartPhantom(PhantomOptions::parse("size=64,phases=1")).generate();
  const Volume& v = series.phase(0).volume;
  const TransferFunction tf = transferFunctionPreset("cardiac");
  const double e1 = slicerError(v, tf, 1.0), e025 = slicerError(v, tf, 0.25);
  EXPECT_LE(e025, 1.0);
  EXPECT_LT(e025, e1);
}

TEST(TextureSlicer, RaysBetweenTwoPlanesStillSeeTheVolume) {
  // A slab one voxel thick at a slice distance of two: most rays meet no slice at all and are
  // drawn through the box's exit faces.
  VolumeGeometry g;
  g.dimensions = {40, 40, 2};
  g.origin = {-20.0, -20.0, -0.5};
  Volume v(g, 300);
  EXPECT_LE(slicerError(v, smoothTf(), 2.0, ViewSpec{20.0, -60.0, 1.5, false}), 0.05);
}

TEST(TextureSlicer, OneVoxelThickVolumeIsASlabOneSpacingThick) {
  // A single 3 mm slice: 3DTM shares HWRC's index box, so it slices the same slab
  // (RENDERING.md, Geometry) that SOFTRC integrates.
  VolumeGeometry g;
  g.dimensions = {40, 40, 1};
  g.spacing = {1.0, 1.0, 3.0};
  g.origin = {-20.0, -20.0, 0.0};
  Volume v(g, 300);
  EXPECT_LE(slicerError(v, smoothTf(), 0.5, ViewSpec{20.0, -60.0, 1.5, false}), 0.05);
}

TEST(TextureSlicer, ParallelProjectionMatchesSoftrc) {
  EXPECT_LE(slicerError(smoothVolume(), smoothTf(), 0.25, ViewSpec{-50.0, 35.0, 1.8, true}), 0.02);
}

TEST(TextureSlicer, EmptyTransferFunctionGivesExactlyTheBackground) {
  TransferFunction empty;
  empty.addColor(-1024, {1, 1, 1});
  empty.addOpacity(-1024, 0.0);
  empty.addOpacity(3071, 0.0);
  const RgbaImage image = renderImage(smoothVolume(), empty, request("3dtm", 0.5));
  for (std::size_t p = 0; p < image.pixelCount(); ++p) {
    for (int ch = 0; ch < 3; ++ch)
      ASSERT_EQ(image.rgba()[4 * p + ch], static_cast<float>(kBackground[ch])) << "pixel " << p;
    ASSERT_EQ(image.rgba()[4 * p + 3], 0.0f) << "pixel " << p;
  }
}

TEST(TextureSlicer, NonInt16InputIsRefusedWithoutACrash) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(8, 8, 8);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkNew<vtkTextureSlicerMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetTransferFunction(transferFunctionPreset("cardiac"));
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(makeVolumeProperty(transferFunctionPreset("cardiac")));
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(32, 32);
  window->AddRenderer(renderer);
  window->Render();
  EXPECT_NE(mapper->GetLastError().find("VTK_SHORT"), std::string::npos) << mapper->GetLastError();
  EXPECT_EQ(mapper->GetSliceCount(), 0);
}

TEST(TextureSlicer, CameraMovesKeepTheVolumeTextureAndReslice) {
  const Volume v = smoothVolume();
  vtkNew<vtkTextureSlicerMapper> mapper;
  mapper->SetInputData(toVtkImage(v));
  mapper->SetTransferFunction(smoothTf());
  mapper->SetSliceStep(1.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(makeVolumeProperty(smoothTf()));
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  setupCamera(renderer->GetActiveCamera(), v.geometry(), kView);
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(64, 64);
  window->AddRenderer(renderer);
  window->Render();
  ASSERT_EQ(mapper->GetLastError(), "");
  const int sliceCount = mapper->GetSliceCount();
  EXPECT_GT(sliceCount, 30);  // the box is about 40 mm deep at 1 mm
  renderer->GetActiveCamera()->Azimuth(40.0);
  mapper->SetSliceStep(0.5);
  window->Render();
  EXPECT_EQ(mapper->GetVolumeUploadCount(), 1);
  EXPECT_GT(mapper->GetSliceCount(), 2 * sliceCount - 20);
}

TEST(TextureSlicer, CameraInsideTheVolumeMatchesSoftrc) {
  // Slices behind the near plane are dropped; the first one past it adds the piece from it.
  const Volume v = smoothVolume();
  const TransferFunction tf = smoothTf();
  vtkNew<vtkTextureSlicerMapper> mapper;
  mapper->SetInputData(toVtkImage(v));
  mapper->SetTransferFunction(tf);
  mapper->SetSliceStep(0.25);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(makeVolumeProperty(tf));
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(kBackground.data());
  vtkCamera* camera = renderer->GetActiveCamera();
  const Vec3 eye = v.geometry().voxelToWorld({20, 26, 16});
  camera->SetPosition(eye.data());
  camera->SetFocalPoint(eye[0] + 10, eye[1] - 40, eye[2] + 5);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(0.5, 200.0);
  // A float target, as renderImage uses: blending ~200 slices in 8 bits would add up rounding.
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFramebufferPass> target;
  target->SetDelegatePass(steps);
  target->SetColorFormat(vtkTextureObject::Float32);
  target->SetDepthFormat(vtkTextureObject::Float32);
  renderer->SetPass(target);
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(kSize, kSize);
  window->AddRenderer(renderer);
  window->Render();
  ASSERT_EQ(mapper->GetLastError(), "");
  const RgbaImage sliced = downloadColor(window, target, kSize, kSize);

  RaycastSettings settings;
  settings.stepVoxels = 0.25;
  settings.jitter = false;
  settings.earlyTermination = 1.0;
  settings.background = kBackground;
  RgbaImage cast = SoftwareRaycaster(v, tf).render(rayCamera(camera, kSize, kSize), settings);
  const double e = rmse255(sliced, cast);
  std::cout << "[ 3dtm ] camera inside: RMSE " << e << "/255 against SOFTRC, coverage "
            << coverage(cast) << "\n";
  EXPECT_GT(coverage(cast), 0.5);
  EXPECT_LE(e, 0.5);  // measured 0.28: float ray set-up with a near plane at 0.5 mm
}

TEST(TextureSlicer, SliceStepDefaultsToHalfAVoxel) {
  vtkNew<vtkTextureSlicerMapper> mapper;
  EXPECT_DOUBLE_EQ(mapper->GetSliceStep(), 0.5);
  mapper->SetSliceStep(2.0);
  EXPECT_DOUBLE_EQ(mapper->GetSliceStep(), 2.0);
}

}  // namespace
}  // namespace cardio

namespace cardio {
namespace {

// 3DTM crops to a box of regions like SOFTRC (the ray's one kept piece) and refuses VTK's other
// region flags by name instead of drawing them as the subvolume.
TEST(TextureSlicer, CropsToABoxOfRegionsAndRefusesAFence) {
  const Volume v = smoothVolume();
  const TransferFunction tf = smoothTf();
  vtkNew<vtkTextureSlicerMapper> mapper;
  mapper->SetInputData(toVtkImage(v));
  mapper->SetTransferFunction(tf);
  mapper->SetSliceStep(0.25);
  const std::array<double, 6> planes{-8.0, 12.0, -20.0, 6.0, -10.0, 5.0};
  mapper->CroppingOn();
  mapper->SetCroppingRegionPlanes(planes.data());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(makeVolumeProperty(tf));
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(kBackground.data());
  setupCamera(renderer->GetActiveCamera(), v.geometry(), kView);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFramebufferPass> target;
  target->SetDelegatePass(steps);
  target->SetColorFormat(vtkTextureObject::Float32);
  target->SetDepthFormat(vtkTextureObject::Float32);
  renderer->SetPass(target);
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(kSize, kSize);
  window->AddRenderer(renderer);
  RaycastSettings settings;
  settings.stepVoxels = 0.25;
  settings.jitter = false;
  settings.earlyTermination = 1.0;
  settings.background = kBackground;
  const SoftwareRaycaster softrc(v, tf);
  const RgbaImage uncropped =
      softrc.render(rayCamera(renderer->GetActiveCamera(), kSize, kSize), settings);
  // The subvolume and a box of 18 regions (everything below the upper z plane).
  for (int flags : {CroppingRegions::kSubVolume, 0x3ffff}) {
    mapper->SetCroppingRegionFlags(flags);
    window->Render();
    ASSERT_EQ(mapper->GetLastError(), "");
    const RgbaImage sliced = downloadColor(window, target, kSize, kSize);
    settings.cropping.emplace(planes, flags);
    const RgbaImage cast =
        softrc.render(rayCamera(renderer->GetActiveCamera(), kSize, kSize), settings);
    const ImageError e = ImageError::footprint(sliced, cast);
    std::cout << "[ 3dtm ] cropping flags " << flags << ": footprint RMSE " << e.rmse
              << "/255 against SOFTRC\n";
    EXPECT_LE(e.rmse, 0.02);  // as MatchesSoftrcAtASmallStep
    EXPECT_GT(ImageError::whole(cast, uncropped).maxAbs, 20.0) << "the crop must cut something";
  }
  mapper->SetCroppingRegionFlagsToFence();
  window->Render();
  EXPECT_NE(mapper->GetLastError().find("0x2ebfeba"), std::string::npos) << mapper->GetLastError();
  EXPECT_NE(mapper->GetLastError().find("3DTM"), std::string::npos);
  EXPECT_EQ(mapper->GetSliceCount(), 0);
}

}  // namespace
}  // namespace cardio
