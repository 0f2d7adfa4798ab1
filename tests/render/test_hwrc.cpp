// HWRC (vtkCardiacRaycastMapper) against SOFTRC at equal settings, per docs/RENDERING.md: both
// must agree within 1e-3/255 RMSE over the volume's footprint (docs/BENCHMARKS.md). The renderer
// draws through a vtkFramebufferPass into an RGBA32F target, so the float images are compared as
// they are; one test also checks the plain 8-bit window, against SOFTRC rounded to 8 bits (one
// level at most).
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkFramebufferPass.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPixelBufferObject.h>
#include <vtkPlaneCollection.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkTextureObject.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "core/CroppingRegions.h"
#include "core/ImageError.h"
#include "core/TransferFunction.h"
#include "core/Volume.h"
#include "io/VtkImageConversion.h"
#include "render/CameraSetup.h"
#include "render/SoftwareRaycaster.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkCardiacRaycastMapper.h"
#include "render/SharedXDisplay.h"
#include "io/PresetLibrary.h"

namespace cardio {
namespace {

const Rgb kBackground{0.2, 0.4, 0.6};  // exact in 8 bits (51, 102, 153)

// A small phantom-like volume: a noisy soft-tissue body in air holding contrast spheres, a
// contrast tube and a bone rod.
Volume phantom(const std::array<int, 3>& n, const Vec3& spacing, const Mat3& direction,
               unsigned seed = 7) {
  VolumeGeometry g;
  g.dimensions = n;
  g.spacing = spacing;
  g.direction = direction;
  g.origin = {-10.0, 5.0, 20.0};
  Volume v(g);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 15.0);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const double x = (i + 0.5) / n[0] - 0.5, y = (j + 0.5) / n[1] - 0.5,
                     z = (k + 0.5) / n[2] - 0.5;
        double hu = -1000.0;
        if (x * x + y * y < 0.2) hu = 40.0 + noise(rng);
        if ((x - 0.12) * (x - 0.12) + y * y + z * z < 0.02) hu = 350.0 + noise(rng);
        if ((x + 0.15) * (x + 0.15) + (y - 0.1) * (y - 0.1) + (z + 0.1) * (z + 0.1) < 0.01)
          hu = 600.0;
        if ((x + 0.05) * (x + 0.05) + (y + 0.2) * (y + 0.2) < 0.004) hu = 450.0 + noise(rng);
        if (std::abs(x - 0.3) < 0.04 && std::abs(z) < 0.4) hu = 1200.0;
        v.at(i, j, k) = static_cast<int16_t>(std::clamp(hu, -1024.0, 3071.0));
      }
  return v;
}

Volume phantom(const std::array<int, 3>& n, const Vec3& spacing = {1.0, 1.0, 1.0}) {
  return phantom(n, spacing, identityMatrix());
}

Mat3 obliqueDirection() {
  // Rotation by 30 degrees about z followed by 20 degrees about x.
  const double a = M_PI / 6, b = M_PI / 9;
  const Mat3 rz{{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}};
  const Mat3 rx{{{1, 0, 0}, {0, std::cos(b), -std::sin(b)}, {0, std::sin(b), std::cos(b)}}};
  Mat3 m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[r][c] += rx[r][k] * rz[k][c];
  return m;
}

TransferFunction cardiacTf() { return transferFunctionPreset("cardiac"); }

double rmse255(const RgbaImage& a, const RgbaImage& b) { return ImageError::whole(a, b).rmse; }

double maxDiff255(const RgbaImage& a, const RgbaImage& b) { return ImageError::whole(a, b).maxAbs; }

RgbaImage quantized(RgbaImage image) {
  for (float& v : image.rgba()) v = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
  return image;
}

bool allFinite(const RgbaImage& image) {
  return std::all_of(image.rgba().begin(), image.rgba().end(),
                     [](float v) { return std::isfinite(v); });
}

// Fraction of pixels that differ from the background.
double coverage(const RgbaImage& image) {
  std::size_t hit = 0;
  for (std::size_t p = 0; p < image.pixelCount(); ++p)
    for (int ch = 0; ch < 3; ++ch)
      if (std::abs(image.rgba()[4 * p + ch] - kBackground[ch]) > 1.5 / 255) {
        ++hit;
        break;
      }
  return static_cast<double>(hit) / image.pixelCount();
}

// One offscreen window with a renderer holding the volume through HWRC.
class HwrcScene {
 public:
  HwrcScene(const Volume& volume, int width, int height, bool floatTarget = true)
      : width_(width), height_(height), floatTarget_(floatTarget) {
    image_ = toVtkImage(volume);
    mapper_->SetInputData(image_);
    mapper_->SetTransferFunction(cardiacTf());
    mapper_->SetJitter(false);
    prop_->SetMapper(mapper_);
    renderer_->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
    renderer_->AddVolume(prop_);
    attachSharedXDisplay(window_);
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0);
    window_->SetAlphaBitPlanes(1);
    window_->SetSize(width, height);
    window_->AddRenderer(renderer_);
    setupCamera(renderer_->GetActiveCamera(), volume.geometry(), ViewSpec{});
    if (floatTarget) {
      target_->SetDelegatePass(steps_);
      target_->SetColorFormat(vtkTextureObject::Float32);
      target_->SetDepthFormat(vtkTextureObject::Float32);
      renderer_->SetPass(target_);
    }
  }

  vtkCardiacRaycastMapper* mapper() { return mapper_; }
  vtkRenderer* renderer() { return renderer_; }
  vtkRenderWindow* window() { return window_; }
  vtkCamera* camera() { return renderer_->GetActiveCamera(); }
  vtkImageData* image() { return image_; }
  bool floatTarget() const { return floatTarget_; }
  vtkVolume* prop() { return prop_; }

  RgbaImage render() {
    window_->Render();
    if (floatTarget_) return download(target_->GetColorTexture(), 4);
    vtkNew<vtkFloatArray> pixels;
    window_->GetRGBAPixelData(0, 0, width_ - 1, height_ - 1, 0, pixels);
    RgbaImage out(width_, height_);
    std::copy(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * out.pixelCount(),
              out.rgba().begin());
    return out;
  }

  // Window depth of the last frame (float target only).
  std::vector<float> depth() {
    const RgbaImage d = download(target_->GetDepthTexture(), 1);
    return std::vector<float>(d.rgba().begin(), d.rgba().begin() + width_ * height_);
  }

  // SOFTRC's image of the same volume, camera and settings as the mapper's, rounded to 8 bits.
  RgbaImage softrc(const Volume& volume, const TransferFunction& tf, RaycastSettings settings) {
    settings.background = kBackground;
    settings.stepVoxels = mapper_->GetSampleStep();
    settings.earlyTermination = mapper_->GetEarlyRayTermination();
    settings.jitter = mapper_->GetJitter();
    settings.emptySpaceSkipping = mapper_->GetEmptySpaceSkipping();
    const SoftwareRaycaster raycaster(volume, tf);
    const RgbaImage image = raycaster.render(rayCamera(camera(), width_, height_), settings);
    return floatTarget_ ? image : quantized(image);
  }

 private:
  RgbaImage download(vtkTextureObject* texture, int components) {
    window_->MakeCurrent();
    vtkPixelBufferObject* pbo = texture->Download();
    const float* data = static_cast<const float*>(pbo->MapPackedBuffer());
    RgbaImage out(width_, height_);
    std::copy(data, data + components * out.pixelCount(), out.rgba().begin());
    pbo->UnmapPackedBuffer();
    pbo->Delete();
    return out;
  }

  int width_, height_;
  bool floatTarget_;
  vtkNew<vtkRenderStepsPass> steps_;
  vtkNew<vtkFramebufferPass> target_;
  vtkSmartPointer<vtkImageData> image_;
  vtkNew<vtkCardiacRaycastMapper> mapper_;
  vtkNew<vtkVolume> prop_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkRenderWindow> window_;
};

RaycastSettings settingsFor(BlendMode blend = BlendMode::Composite) {
  RaycastSettings s;
  s.blend = blend;
  return s;
}

// HWRC and SOFTRC compute the same image: docs/BENCHMARKS.md states they agree to ~1e-4/255 RMSE
// over the volume's footprint (background pixels, equal in both, are not counted). The bound
// leaves float rounding room; a one-sample shift of the schedule or a half-voxel offset
// costs 1-10/255 on these volumes.
constexpr double kAgreementRmse = 1e-3;

double footprintRmse(const RgbaImage& a, const RgbaImage& b) {
  return ImageError::footprint(a, b).rmse;
}

void expectAgreement(HwrcScene& scene, const Volume& volume, const TransferFunction& tf,
                     BlendMode blend = BlendMode::Composite, double minCoverage = 0.05,
                     const RaycastSettings& base = RaycastSettings{}) {
  const RgbaImage hw = scene.render();
  ASSERT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
  RaycastSettings settings = base;
  settings.blend = blend;
  const RgbaImage sw = scene.softrc(volume, tf, settings);
  EXPECT_TRUE(allFinite(hw));
  EXPECT_GT(coverage(sw), minCoverage) << "the view shows too little of the volume to compare";
  const ImageError e = ImageError::footprint(hw, sw);
  if (scene.floatTarget())
    EXPECT_LE(e.rmse, kAgreementRmse) << "max difference " << e.maxAbs << "/255";
  else  // the GL blends into 8 bits itself: its rounding may differ from SOFTRC's by one level
    EXPECT_LE(e.maxAbs, 1.0 + 1e-3) << "RMSE " << e.rmse << "/255";
  std::cout << "[ hwrc ] " << ::testing::UnitTest::GetInstance()->current_test_info()->name()
            << ": footprint RMSE " << e.rmse << "/255, max " << e.maxAbs << "/255 over " << e.pixels
            << " pixels, coverage " << coverage(sw) << "\n";
}

TEST(Hwrc, IsSupportedOnThisGl) {
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  EXPECT_TRUE(vtkCardiacRaycastMapper::IsSupported(window));
}

TEST(Hwrc, PhantomMatchesSoftrcWithJitterAndSkipping) {
  const Volume v = phantom({48, 44, 40});
  HwrcScene scene(v, 128, 128);
  scene.mapper()->SetJitter(true);
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, EightBitWindowMatchesRoundedSoftrc) {
  const Volume v = phantom({48, 44, 40});
  HwrcScene scene(v, 128, 128, false);
  expectAgreement(scene, v, cardiacTf());
}

// VTK windows are multisampled by default: HWRC cannot take the opaque depth from one, and must
// say so rather than silently draw nothing.
TEST(Hwrc, MultisampledWindowIsReportedNotSilentlyBlank) {
  const Volume v = phantom({48, 44, 40});
  HwrcScene scene(v, 64, 64, false);
  scene.window()->SetMultiSamples(4);
  scene.render();
  EXPECT_NE(scene.mapper()->GetLastError().find("SetMultiSamples(0)"), std::string::npos)
      << scene.mapper()->GetLastError();
  scene.window()->SetMultiSamples(0);
  scene.render();
  EXPECT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
}

TEST(Hwrc, ParallelProjectionMatchesSoftrc) {
  const Volume v = phantom({40, 40, 36});
  HwrcScene scene(v, 112, 96);
  setupCamera(scene.camera(), v.geometry(), ViewSpec{-50.0, 35.0, 1.2, true});
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, OpacityNearOneInOneStepMatchesSoftrc) {
  const Volume v = phantom({32, 32, 32});
  HwrcScene scene(v, 96, 96);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(0, 1.0);
  tf.addColor(-1024, {1.0, 0.5, 0.2});
  tf.addColor(3071, {0.3, 0.9, 1.0});
  scene.mapper()->SetTransferFunction(tf);
  scene.mapper()->SetSampleStep(3.0);
  expectAgreement(scene, v, tf);
}

TEST(Hwrc, TinyStepStaysFiniteAndMatchesSoftrc) {
  const Volume v = phantom({8, 8, 8});
  HwrcScene scene(v, 24, 24);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(-500, 0.05);
  tf.addOpacity(3071, 0.3);
  tf.addColor(-1024, {0.9, 0.8, 0.7});
  scene.mapper()->SetTransferFunction(tf);
  scene.mapper()->SetSampleStep(1e-3);
  expectAgreement(scene, v, tf);
}

TEST(Hwrc, CameraInsideTheVolumeMatchesSoftrc) {
  const Volume v = phantom({48, 48, 48});
  HwrcScene scene(v, 96, 96);
  vtkCamera* camera = scene.camera();
  const Vec3 centre = v.geometry().voxelToWorld({24, 30, 24});
  camera->SetPosition(centre.data());
  camera->SetFocalPoint(centre[0] + 10, centre[1] - 40, centre[2] + 5);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(0.5, 200.0);
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, RaysGrazingTheBoxEdgeMatchSoftrc) {
  const Volume v = phantom({33, 33, 33});
  HwrcScene scene(v, 64, 64);
  // Parallel view straight down z, with the box face planes through pixel centres.
  vtkCamera* camera = scene.camera();
  const Vec3 c = v.geometry().voxelToWorld({16, 16, 16});
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(c.data());
  camera->SetPosition(c[0], c[1], c[2] + 100.0);
  camera->SetViewUp(0, 1, 0);
  // Pixel step 16 / 23.5 mm: the centres of pixels 8 and 55 lie 0.05 voxel from the faces
  // x, y = 0 and 32, and a 0.3 degree tilt makes those rays cross the faces at grazing angles.
  camera->SetFocalPoint(c[0] + 0.05, c[1] + 0.05, c[2]);
  camera->SetPosition(c[0] + 0.05 + 100.0 * std::tan(0.3 * M_PI / 180), c[1] + 0.05, c[2] + 100.0);
  camera->SetParallelScale(32.0 * 16.0 / 23.5);
  camera->SetClippingRange(1.0, 300.0);
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, AnisotropicSpacingMatchesSoftrc) {
  const Volume v = phantom({56, 56, 18}, {0.35, 0.35, 1.25});
  HwrcScene scene(v, 112, 112);
  setupCamera(scene.camera(), v.geometry(), ViewSpec{60.0, 10.0, 1.0, false});
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, ObliqueDirectionMatrixMatchesSoftrc) {
  const Volume v = phantom({40, 36, 32}, {0.8, 1.0, 1.3}, obliqueDirection());
  HwrcScene scene(v, 112, 112);
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, EmptyTransferFunctionGivesExactlyTheBackground) {
  const Volume v = phantom({32, 32, 32});
  HwrcScene scene(v, 64, 64);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addColor(-1024, {1.0, 1.0, 1.0});
  scene.mapper()->SetTransferFunction(tf);
  for (bool skip : {false, true}) {
    scene.mapper()->SetEmptySpaceSkipping(skip);
    const RgbaImage hw = scene.render();
    for (std::size_t p = 0; p < hw.pixelCount(); ++p)
      for (int ch = 0; ch < 3; ++ch)
        ASSERT_FLOAT_EQ(hw.rgba()[4 * p + ch], static_cast<float>(kBackground[ch]));
  }
}

// A single slice along each axis renders as a slab one spacing thick (RENDERING.md, Geometry),
// seen obliquely through its face: not empty, and within the contract's 0.5/255 of SOFTRC.
TEST(Hwrc, OneVoxelThickVolumeIsASlabOneSpacingThick) {
  struct Case {
    std::array<int, 3> dims;
    Vec3 spacing;
    ViewSpec view;
  };
  for (const Case& c : {Case{{32, 32, 1}, {1, 1, 4}, {20, -70, 1, false}},
                        Case{{32, 1, 32}, {1, 4, 1}, {20, 10, 1, false}},
                        Case{{1, 32, 32}, {4, 1, 1}, {110, 10, 1, false}}}) {
    const Volume v = phantom(c.dims, c.spacing);
    HwrcScene scene(v, 64, 64);
    setupCamera(scene.camera(), v.geometry(), c.view);
    expectAgreement(scene, v, cardiacTf(), BlendMode::Composite);
    scene.mapper()->SetBlendModeToMaximumIntensity();
    expectAgreement(scene, v, cardiacTf(), BlendMode::Mip);
  }
}

TEST(Hwrc, MaximumIntensityProjectionMatchesSoftrc) {
  const Volume v = phantom({40, 40, 40});
  HwrcScene scene(v, 96, 96);
  scene.mapper()->SetBlendModeToMaximumIntensity();
  expectAgreement(scene, v, cardiacTf(), BlendMode::Mip);
}

TEST(Hwrc, MinimumIntensityProjectionMatchesSoftrc) {
  // Tissue filling the whole box, with air pockets (lung-like) for the minimum to find.
  Volume v = phantom({40, 40, 40});
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) {
        const double r2 = (i - 14) * (i - 14) + (j - 22) * (j - 22) + (k - 20) * (k - 20);
        if (v.at(i, j, k) < -500) v.at(i, j, k) = static_cast<int16_t>(20 + (i * 7 + j * 3) % 40);
        if (r2 < 60) v.at(i, j, k) = static_cast<int16_t>(-850 + 4 * r2);
      }
  HwrcScene scene(v, 96, 96);
  TransferFunction tf;  // air pockets bright, tissue faint
  tf.addOpacity(-1024, 0.9);
  tf.addOpacity(-300, 0.4);
  tf.addOpacity(100, 0.1);
  tf.addColor(-1024, {0.2, 0.5, 1.0});
  tf.addColor(100, {1.0, 0.9, 0.8});
  scene.mapper()->SetTransferFunction(tf);
  scene.mapper()->SetBlendModeToMinimumIntensity();
  expectAgreement(scene, v, tf, BlendMode::MinIp);
}

TEST(Hwrc, OpaqueCubeInsideTheVolumeCutsTheRays) {
  const Volume v = phantom({40, 40, 40});
  HwrcScene scene(v, 96, 96);
  const RgbaImage without = scene.render();
  vtkNew<vtkCubeSource> cube;
  const Vec3 c = v.geometry().voxelToWorld({20, 20, 20});
  cube->SetCenter(c.data());
  cube->SetXLength(12);
  cube->SetYLength(12);
  cube->SetZLength(12);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(cubeMapper);
  actor->GetProperty()->SetColor(0.1, 0.9, 0.2);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  scene.renderer()->AddActor(actor);
  const RgbaImage hw = scene.render();
  RaycastSettings s = settingsFor();
  s.depth = scene.depth();
  EXPECT_GT(maxDiff255(hw, without), 20.0);
  // What lies under the volume: the cube over the background, drawn alone.
  scene.renderer()->RemoveAllViewProps();
  scene.renderer()->AddActor(actor);
  const RgbaImage under = scene.render();
  // SOFTRC's C and A over a black background, put over that: pixel = C + (1 - A) * under.
  s.background = {0.0, 0.0, 0.0};
  s.stepVoxels = scene.mapper()->GetSampleStep();
  s.jitter = false;
  const RgbaImage raw =
      SoftwareRaycaster(v, cardiacTf()).render(rayCamera(scene.camera(), 96, 96), s);
  RgbaImage sw = raw;
  for (std::size_t p = 0; p < raw.pixelCount(); ++p)
    for (int ch = 0; ch < 3; ++ch)
      sw.rgba()[4 * p + ch] =
          raw.rgba()[4 * p + ch] + (1 - raw.rgba()[4 * p + 3]) * under.rgba()[4 * p + ch];
  const double rmse = rmse255(hw, sw);
  EXPECT_LE(rmse, 0.5) << "max " << maxDiff255(hw, sw);
  std::cout << "[ hwrc ] opaque cube: RMSE " << rmse << "/255, max " << maxDiff255(hw, sw)
            << "/255\n";
}

TEST(Hwrc, ClippingPlaneHalvesTheImage) {
  const Volume v = phantom({40, 40, 40});
  HwrcScene scene(v, 96, 96);
  const Vec3 c = v.geometry().voxelToWorld({20, 20, 20});
  vtkCamera* camera = scene.camera();
  camera->SetFocalPoint(c.data());
  camera->SetPosition(c[0], c[1] - 150, c[2]);
  camera->SetViewUp(0, 0, 1);
  scene.renderer()->ResetCameraClippingRange();
  const RgbaImage full = scene.render();
  // Keep x >= centre: seen from -y with z up, +x is the image's right half.
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(c.data());
  plane->SetNormal(1, 0, 0);
  vtkNew<vtkPlaneCollection> planes;
  planes->AddItem(plane);
  scene.mapper()->SetClippingPlanes(planes);
  const RgbaImage clipped = scene.render();
  double leftMax = 0, rightDiff = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x)
      for (int ch = 0; ch < 3; ++ch) {
        const double d =
            255.0 * std::abs(clipped.pixel(x, y)[ch] - static_cast<float>(kBackground[ch]));
        if (x < 47) leftMax = std::max(leftMax, d);
        if (x > 49)
          rightDiff =
              std::max(rightDiff, 255.0 * std::abs(clipped.pixel(x, y)[ch] - full.pixel(x, y)[ch]));
      }
  EXPECT_EQ(leftMax, 0.0) << "the clipped half must show only the background";
  // The kept half is the unclipped image: every ray there runs at x >= centre (the camera sits
  // on the plane), so a plane applied with the wrong sign, offset or to the kept side fails here.
  EXPECT_LT(rightDiff, 1e-3) << "the kept half must be the unclipped image";
  EXPECT_GT(coverage(full), 0.08);
  EXPECT_GT(coverage(clipped), 0.03);
  EXPECT_LT(coverage(clipped), coverage(full) * 0.75);
  std::cout << "[ hwrc ] clipping: right half max change " << rightDiff << "/255\n";
}

TEST(Hwrc, CroppingBoxRendersLikeTheCroppedVolume) {
  const Volume v = phantom({40, 40, 40}, {0.8, 1.0, 1.3});
  HwrcScene scene(v, 96, 96);
  const int lo[3] = {5, 8, 3}, hi[3] = {30, 35, 33};
  // vtkVolumeMapper's planes are in volume coordinates: origin + spacing * index.
  double planes[6];
  VolumeGeometry cropped = v.geometry();
  for (int a = 0; a < 3; ++a) {
    planes[2 * a] = v.geometry().origin[a] + v.spacing()[a] * lo[a];
    planes[2 * a + 1] = v.geometry().origin[a] + v.spacing()[a] * hi[a];
    cropped.dimensions[a] = hi[a] - lo[a] + 1;
    cropped.origin[a] = planes[2 * a];
  }
  scene.mapper()->CroppingOn();
  scene.mapper()->SetCroppingRegionPlanes(planes);
  scene.mapper()->SetCroppingRegionFlagsToSubVolume();
  const RgbaImage hw = scene.render();
  Volume sub(cropped);
  for (int k = 0; k < cropped.dimensions[2]; ++k)
    for (int j = 0; j < cropped.dimensions[1]; ++j)
      for (int i = 0; i < cropped.dimensions[0]; ++i)
        sub.at(i, j, k) = v.at(i + lo[0], j + lo[1], k + lo[2]);
  const RgbaImage sw = scene.softrc(sub, cardiacTf(), settingsFor());
  EXPECT_GT(coverage(sw), 0.05);
  EXPECT_LE(footprintRmse(hw, sw), kAgreementRmse) << "max " << maxDiff255(hw, sw);
  std::cout << "[ hwrc ] cropping: footprint RMSE " << footprintRmse(hw, sw) << "/255, max "
            << maxDiff255(hw, sw) << "/255\n";
}

// The planes are in data coordinates (origin + direction * spacing * index): on a volume whose
// x and y axes run backwards (direction diag(-1, -1, 1), as LPS readers write), the data box
// [x0, x1] x [y0, y1] x [z0, z1] holds voxels (n - 1 - i) of the forward indices. Reading the
// planes as origin + spacing * index (the old code) put the box outside the volume: nothing drew.
TEST(Hwrc, CroppingPlanesAreDataCoordinatesOfAFlippedVolume) {
  VolumeGeometry flipped = phantom({40, 40, 40}).geometry();
  flipped.direction = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
  Volume v(flipped);
  const Volume forward = phantom({40, 40, 40});
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) v.at(i, j, k) = forward.at(i, j, k);
  HwrcScene scene(v, 96, 96);
  const int lo[3] = {5, 8, 3}, hi[3] = {30, 35, 33};
  const Vec3 a = flipped.voxelToWorld({double(lo[0]), double(lo[1]), double(lo[2])});
  const Vec3 b = flipped.voxelToWorld({double(hi[0]), double(hi[1]), double(hi[2])});
  const double planes[6] = {a[0], b[0], a[1], b[1], a[2], b[2]};
  scene.mapper()->CroppingOn();
  scene.mapper()->SetCroppingRegionPlanes(planes);
  const RgbaImage hw = scene.render();
  VolumeGeometry cropped = flipped;
  for (int ax = 0; ax < 3; ++ax) cropped.dimensions[ax] = hi[ax] - lo[ax] + 1;
  cropped.origin = a;
  Volume sub(cropped);
  for (int k = 0; k < cropped.dimensions[2]; ++k)
    for (int j = 0; j < cropped.dimensions[1]; ++j)
      for (int i = 0; i < cropped.dimensions[0]; ++i)
        sub.at(i, j, k) = v.at(i + lo[0], j + lo[1], k + lo[2]);
  const RgbaImage sw = scene.softrc(sub, cardiacTf(), settingsFor());
  EXPECT_GT(coverage(sw), 0.05);
  EXPECT_LE(footprintRmse(hw, sw), kAgreementRmse) << "max " << maxDiff255(hw, sw);
}

// Every region flag VTK defines, on an oblique volume (the planes cut it at an angle), against
// SOFTRC given the same cropping. Before the flags were honoured, fence and cross rendered as the
// subvolume and the planes ignored the direction matrix: both fail here by 10-100/255.
TEST(Hwrc, CroppingRegionFlagsOnAnObliqueVolumeMatchSoftrc) {
  const Volume v = phantom({40, 36, 32}, {1.0, 1.1, 1.2}, obliqueDirection());
  HwrcScene scene(v, 96, 96);
  const double* bounds = scene.mapper()->GetBounds();
  std::array<double, 6> planes;
  for (int a = 0; a < 3; ++a) {
    const double centre = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    const double half = 0.15 * (bounds[2 * a + 1] - bounds[2 * a]);
    planes[2 * a] = centre + half;  // either order is allowed
    planes[2 * a + 1] = centre - half;
  }
  const RgbaImage full = scene.render();
  scene.mapper()->CroppingOn();
  scene.mapper()->SetCroppingRegionPlanes(planes.data());
  std::vector<RgbaImage> images;
  for (int flags : {CroppingRegions::kSubVolume, CroppingRegions::kFence,
                    CroppingRegions::kInvertedFence, CroppingRegions::kCross,
                    CroppingRegions::kInvertedCross, (1 << 0) | (1 << 4) | (1 << 14) | (1 << 26)}) {
    SCOPED_TRACE(flags);
    scene.mapper()->SetCroppingRegionFlags(flags);
    RaycastSettings cropped;
    cropped.cropping.emplace(planes, flags);
    expectAgreement(scene, v, cardiacTf(), BlendMode::Composite, 0.01, cropped);
    images.push_back(scene.render());
    EXPECT_GT(maxDiff255(images.back(), full), 20.0) << "the cropping must remove something";
  }
  for (std::size_t i = 1; i < images.size(); ++i)
    EXPECT_GT(maxDiff255(images[i], images[0]), 20.0) << "flags " << i << " drew the subvolume";
  // MIP over the kept pieces only.
  scene.mapper()->SetCroppingRegionFlagsToFence();
  scene.mapper()->SetBlendModeToMaximumIntensity();
  RaycastSettings fence;
  fence.cropping.emplace(planes, CroppingRegions::kFence);
  expectAgreement(scene, v, cardiacTf(), BlendMode::Mip, 0.02, fence);
}

// VTK's own mappers take 6 clipping planes; HWRC takes 16 and refuses more by name.
TEST(Hwrc, UsesSixteenClippingPlanesAndRefusesMore) {
  const Volume v = phantom({40, 40, 40});
  HwrcScene scene(v, 96, 96);
  const Vec3 c = v.geometry().voxelToWorld({20, 20, 20});
  auto plane = [&](double nx, double ny, double nz, double offset) {
    vtkNew<vtkPlane> p;
    p->SetOrigin(c[0] + offset * nx, c[1] + offset * ny, c[2] + offset * nz);
    p->SetNormal(nx, ny, nz);
    return vtkSmartPointer<vtkPlane>(p.GetPointer());
  };
  // Two planes that cut (x >= centre, y <= centre + 5), alone and as the last two of 16.
  vtkNew<vtkPlaneCollection> cutting, sixteen;
  cutting->AddItem(plane(1, 0, 0, 0));
  cutting->AddItem(plane(0, -1, 0, -5));
  for (int i = 0; i < 14; ++i) sixteen->AddItem(plane(0, 0, 1, -200.0 - i));  // keep everything
  sixteen->AddItem(plane(1, 0, 0, 0));
  sixteen->AddItem(plane(0, -1, 0, -5));
  scene.mapper()->SetClippingPlanes(cutting);
  const RgbaImage two = scene.render();
  scene.mapper()->SetClippingPlanes(sixteen);
  const RgbaImage all = scene.render();
  ASSERT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
  scene.mapper()->SetClippingPlanes(static_cast<vtkPlaneCollection*>(nullptr));
  const RgbaImage none = scene.render();
  EXPECT_GT(maxDiff255(none, two), 20.0);
  EXPECT_LT(maxDiff255(all, two), 1e-3) << "planes 15 and 16 must cut like planes 1 and 2";
  sixteen->AddItem(plane(0, 1, 0, -300));
  scene.mapper()->SetClippingPlanes(sixteen);
  const RgbaImage refused = scene.render();
  EXPECT_NE(scene.mapper()->GetLastError().find("17 clipping planes given, at most 16"),
            std::string::npos)
      << scene.mapper()->GetLastError();
  EXPECT_EQ(coverage(refused), 0.0);
}

// A flat tissue face (k >= 16) in air, a white transfer function and the property's default
// lighting (0.1 + 0.7 + 0.2 = 1): seen face-on the headlight gives exactly the unshaded colour,
// seen at 60 degrees clearly less.
TEST(Hwrc, ShadingLeavesAFaceOnSurfaceAndDarkensAnObliqueOne) {
  VolumeGeometry g;
  g.dimensions = {32, 32, 32};
  Volume v(g);
  for (int k = 16; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) v.at(i, j, k) = 300;
  HwrcScene scene(v, 64, 64);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(0, 0.0);
  tf.addOpacity(300, 0.3);
  tf.addColor(-1024, {1.0, 1.0, 1.0});
  scene.mapper()->SetTransferFunction(tf);
  vtkCamera* camera = scene.camera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(12.0);
  camera->SetFocalPoint(15.5, 15.5, 16.0);
  camera->SetPosition(15.5, 15.5, -100.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetClippingRange(1.0, 300.0);
  auto render = [&](bool shading) {
    scene.mapper()->SetShading(shading);
    return scene.render();
  };
  const RgbaImage flat = render(false), lit = render(true);
  EXPECT_TRUE(allFinite(lit));
  EXPECT_GT(coverage(flat), 0.5);
  EXPECT_LT(maxDiff255(flat, lit), 0.05);
  camera->Elevation(60.0);
  camera->OrthogonalizeViewUp();
  const RgbaImage obliqueFlat = render(false), obliqueLit = render(true);
  // The volume's own red, C = pixel - (1 - A) * background, summed over the image.
  auto volumeRed = [](const RgbaImage& image) {
    double sum = 0;
    for (std::size_t p = 0; p < image.pixelCount(); ++p)
      sum += image.rgba()[4 * p] - (1 - image.rgba()[4 * p + 3]) * kBackground[0];
    return sum;
  };
  const double sumFlat = volumeRed(obliqueFlat), sumLit = volumeRed(obliqueLit);
  EXPECT_GT(sumFlat, 0.0);
  EXPECT_LT(sumLit, 0.8 * sumFlat);
}

// Against an analytic Lambertian sphere (SOFTRC has no shading): a radial HU field around a
// world-space centre on an anisotropic, oblique grid, an opaque shell at HU 300, a white transfer
// function and pure diffuse light (ambient 0, diffuse 1, specular 0). The headlight makes a pixel
// whose ray passes at distance rho from the centre |cos| = sqrt(1 - rho^2 / r^2) bright, r the
// radius where the light is emitted. Catches
// an unshaded image (1 everywhere), normals taken in index space without the spacing and
// direction (the oblique grid tilts them), a one-sided or unnormalised normal.
TEST(Hwrc, ShadingMatchesAnAnalyticLambertianSphere) {
  VolumeGeometry g;
  g.dimensions = {48, 40, 36};
  g.spacing = {0.8, 1.0, 1.25};
  g.direction = obliqueDirection();
  g.origin = {-10.0, 5.0, 20.0};
  Volume v(g);
  const Vec3 centre = g.voxelToWorld({23.5, 19.5, 17.5});
  const double radius = 14.0;
  for (int k = 0; k < 36; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 48; ++i) {
        const Vec3 p = g.voxelToWorld({double(i), double(j), double(k)});
        const double r = std::sqrt((p[0] - centre[0]) * (p[0] - centre[0]) +
                                   (p[1] - centre[1]) * (p[1] - centre[1]) +
                                   (p[2] - centre[2]) * (p[2] - centre[2]));
        v.at(i, j, k) =
            static_cast<int16_t>(std::clamp(300.0 + 100.0 * (radius - r), -1000.0, 1000.0));
      }
  constexpr int kSize = 96;
  HwrcScene scene(v, kSize, kSize);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(250, 0.0);
  tf.addOpacity(350, 0.999);
  tf.addColor(-1024, {1.0, 1.0, 1.0});
  scene.mapper()->SetTransferFunction(tf);
  scene.mapper()->SetEmptySpaceSkipping(false);
  vtkVolumeProperty* property = scene.prop()->GetProperty();
  property->SetAmbient(0.0);
  property->SetDiffuse(1.0);
  property->SetSpecular(0.0);
  vtkCamera* camera = scene.camera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.2 * radius);
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(centre[0] + 30.0, centre[1] - 80.0, centre[2] + 40.0);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(1.0, 300.0);
  const RayCamera rays = rayCamera(camera, kSize, kSize);
  auto errorAgainstLambert = [&](const RgbaImage& image, int& checked) {
    double worst = 0.0;
    checked = 0;
    for (int py = 0; py < kSize; ++py)
      for (int px = 0; px < kSize; ++px) {
        const Ray ray = rays.pixelRay(px, py);
        Vec3 toCentre{centre[0] - ray.origin[0], centre[1] - ray.origin[1],
                      centre[2] - ray.origin[2]};
        const double along = toCentre[0] * ray.direction[0] + toCentre[1] * ray.direction[1] +
                             toCentre[2] * ray.direction[2];
        double rho2 = 0;
        for (int a = 0; a < 3; ++a) rho2 += std::pow(toCentre[a] - along * ray.direction[a], 2);
        if (rho2 > std::pow(0.85 * radius, 2)) continue;  // the rim: grazing rays
        const float* p = image.pixel(px, py);
        const double alpha = p[3];
        if (alpha < 0.99) {
          ADD_FAILURE() << "pixel " << px << "," << py << " is not opaque: " << alpha;
          return 1.0;
        }
        // The light comes from the shell r in [R - 0.5, R + 0.5] (HU 350 to 250) where the
        // opacity rises: a weighted mean of |cos| over it lies between its two ends' values.
        const double lambertInner = std::sqrt(1.0 - rho2 / std::pow(radius - 0.5, 2));
        const double lambertOuter = std::sqrt(1.0 - rho2 / std::pow(radius + 0.5, 2));
        for (int ch = 0; ch < 3; ++ch) {
          const double colour = (p[ch] - (1.0 - alpha) * kBackground[ch]) / alpha;
          worst = std::max({worst, lambertInner - colour, colour - lambertOuter});
        }
        ++checked;
      }
    return worst;
  };
  int checked = 0;
  scene.mapper()->SetShading(true);
  const double lit = errorAgainstLambert(scene.render(), checked);
  ASSERT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
  EXPECT_GT(checked, 1500);
  scene.mapper()->SetShading(false);
  const double flat = errorAgainstLambert(scene.render(), checked);
  std::cout << "[ hwrc ] Lambertian sphere: largest step outside the shell's |cos| range " << lit
            << " over " << checked << " pixels (unshaded: " << flat << ")\n";
  EXPECT_LT(lit, 0.01);
  EXPECT_GT(flat, 0.3) << "the unshaded image must fail the same check";
}

TEST(Hwrc, EmptySpaceSkippingChangesLessThanOneLevel) {
  const Volume v = phantom({64, 56, 48});
  HwrcScene scene(v, 128, 128);
  scene.mapper()->SetJitter(true);
  // Classify for "bone" first, then switch to "cardiac" (which sees more) while skipping is off:
  // turning skipping on again must re-classify, else visible blocks would be skipped.
  scene.mapper()->SetTransferFunction(transferFunctionPreset("bone"));
  scene.render();
  scene.mapper()->SetEmptySpaceSkipping(false);
  scene.mapper()->SetTransferFunction(cardiacTf());
  const RgbaImage off = scene.render();
  scene.mapper()->SetEmptySpaceSkipping(true);
  const RgbaImage on = scene.render();
  EXPECT_LT(maxDiff255(on, off), 1.0);  // RENDERING.md's bound
  // Blocks are classified with the table's bin width as margin, so a skipped segment's table
  // entries are exactly zero: only float reordering between the two program variants remains.
  EXPECT_LT(maxDiff255(on, off), 0.01);
  EXPECT_GT(coverage(on), 0.05);
  std::cout << "[ hwrc ] skipping on/off: max " << maxDiff255(on, off) << "/255\n";
}

TEST(Hwrc, UploadsOnlyWhenTheInputChanges) {
  const Volume v = phantom({32, 32, 32});
  HwrcScene scene(v, 64, 64);
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), 1);
  EXPECT_EQ(scene.mapper()->GetTableBuildCount(), 1);
  for (int i = 0; i < 3; ++i) {
    scene.camera()->Azimuth(20);
    scene.render();
  }
  scene.mapper()->SetTransferFunction(cardiacTf());  // same function again: no rebuild
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), 1);
  EXPECT_EQ(scene.mapper()->GetTableBuildCount(), 1);
  scene.mapper()->SetTransferFunction(transferFunctionPreset("bone"));
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), 1);
  EXPECT_EQ(scene.mapper()->GetTableBuildCount(), 2);
  scene.image()->Modified();
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), 2);
}

TEST(Hwrc, RefusesNonInt16InputWithoutCrashing) {
  const Volume v = phantom({16, 16, 16});
  HwrcScene scene(v, 32, 32);
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(16, 16, 16);
  floats->AllocateScalars(VTK_FLOAT, 1);
  scene.mapper()->SetInputData(floats);
  const RgbaImage hw = scene.render();
  EXPECT_NE(scene.mapper()->GetLastError().find("VTK_SHORT"), std::string::npos);
  EXPECT_EQ(coverage(hw), 0.0);
}

TEST(Hwrc, BoundsAreTheWorldBoxOfVoxelCentres) {
  // The expected box, from the corners through the direction matrix by hand: it must be equal,
  // not merely contain the corners (an unrotated or padded box would contain them too).
  const Volume v = phantom({10, 20, 30}, {0.5, 1.0, 2.0}, obliqueDirection());
  vtkNew<vtkCardiacRaycastMapper> mapper;
  auto image = toVtkImage(v);
  mapper->SetInputData(image);
  const double* b = mapper->GetBounds();
  const Mat3 d = obliqueDirection();
  const Vec3 extent{9 * 0.5, 19 * 1.0, 29 * 2.0};
  for (int a = 0; a < 3; ++a) {
    double lo = v.geometry().origin[a], hi = lo;
    for (int c = 0; c < 3; ++c) {
      const double edge = d[a][c] * extent[c];
      (edge < 0 ? lo : hi) += edge;
    }
    EXPECT_NEAR(b[2 * a], lo, 1e-9) << "axis " << a;
    EXPECT_NEAR(b[2 * a + 1], hi, 1e-9) << "axis " << a;
  }
}

}  // namespace
}  // namespace cardio

namespace cardio {
namespace {

// Measurement, not a check (no timing thresholds in tests): run it with
// --gtest_also_run_disabled_tests --gtest_filter='*FrameTimes*'. Prints the median ms per frame
// of HWRC and vtkGPUVolumeRayCastMapper at the same step on a 192^3 volume at 800x800, and the
// sample rate of HWRC and of its fetch-only program.
double medianFrameMs(vtkRenderWindow* window) {
  for (int i = 0; i < 2; ++i) window->Render();
  std::vector<double> ms;
  for (int i = 0; i < 5; ++i) {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[2];
}

// Sample points of every pixel's ray without early termination: p0, the regular points, tExit.
double samplesPerFrame(const Volume& v, vtkCamera* camera, int w, int h, double stepVoxels) {
  const RayCamera rays = rayCamera(camera, w, h);
  const double stepMm = stepVoxels * std::min({v.spacing()[0], v.spacing()[1], v.spacing()[2]});
  double total = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const RayInterval span = RayCamera::clipToVolume(rays.pixelRay(x, y), v.geometry());
      if (!span.empty()) total += std::ceil((span.exit - span.enter) / stepMm) + 2;
    }
  return total;
}

TEST(Hwrc, DISABLED_FrameTimesOnThisGl) {
  const int w = 800, h = 800;
  const Volume v = phantom({192, 192, 192});
  HwrcScene scene(v, w, h, false);
  scene.mapper()->SetEarlyRayTermination(1.0);
  scene.mapper()->SetEmptySpaceSkipping(false);
  const double samples = samplesPerFrame(v, scene.camera(), w, h, 0.5);
  const double full = medianFrameMs(scene.window());
  scene.mapper()->SetFragmentShader("fetch_only.frag");
  const double fetch = medianFrameMs(scene.window());
  scene.mapper()->SetFragmentShader("raycast.frag");
  scene.mapper()->SetEarlyRayTermination(0.99);
  scene.mapper()->SetEmptySpaceSkipping(true);
  const double fast = medianFrameMs(scene.window());

  vtkNew<vtkGPUVolumeRayCastMapper> gpu;
  gpu->SetInputData(scene.image());
  gpu->AutoAdjustSampleDistancesOff();
  gpu->SetSampleDistance(0.5 * v.spacing()[0]);
  gpu->UseJitteringOff();
  vtkNew<vtkVolume> prop;
  prop->SetMapper(gpu);
  prop->SetProperty(makeVolumeProperty(cardiacTf()));
  scene.renderer()->RemoveAllViewProps();
  scene.renderer()->AddVolume(prop);
  const double vtkGpu = medianFrameMs(scene.window());

  std::cout << "[ hwrc ] 192^3 at 800x800, step 0.5, " << samples / 1e6
            << " M samples per frame (no early termination)\n"
            << "[ hwrc ] hwrc, no ERT, no skipping: " << full << " ms, " << samples / full / 1e3
            << " M samples/s\n"
            << "[ hwrc ] fetch-only program:        " << fetch << " ms, " << samples / fetch / 1e3
            << " M samples/s\n"
            << "[ hwrc ] hwrc, ERT 0.99 + skipping: " << fast << " ms\n"
            << "[ hwrc ] vtkGPUVolumeRayCastMapper:  " << vtkGpu << " ms\n";
}

}  // namespace
}  // namespace cardio
