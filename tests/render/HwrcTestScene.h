#pragma once
// What the HWRC suites share (test_hwrc*.cpp): a small phantom-like volume, an offscreen HWRC
// scene with a float target, and the agreement check against SOFTRC at equal settings, per
// docs/RENDERING.md: within 1e-3/255 RMSE over the volume's footprint (docs/BENCHMARKS.md).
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

#include "core/raycast/CroppingRegions.h"
#include "core/ImageError.h"
#include "core/raycast/TransferFunction.h"
#include "core/Volume.h"
#include "io/volume/VtkImageConversion.h"
#include "render/CameraSetup.h"
#include "render/SoftwareRaycaster.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkCardiacRaycastMapper.h"
#include "render/SharedXDisplay.h"
#include "io/PresetLibrary.h"

namespace cardio {

const Rgb kBackground{0.2, 0.4, 0.6};  // exact in 8 bits (51, 102, 153)

// A small phantom-like volume: a noisy soft-tissue body in air holding contrast spheres, a
// contrast tube and a bone rod.
inline Volume phantom(const std::array<int, 3>& n, const Vec3& spacing, const Mat3& direction,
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

inline Volume phantom(const std::array<int, 3>& n, const Vec3& spacing = {1.0, 1.0, 1.0}) {
  return phantom(n, spacing, identityMatrix());
}

inline Mat3 obliqueDirection() {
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

inline TransferFunction cardiacTf() { return transferFunctionPreset("cardiac"); }

inline double rmse255(const RgbaImage& a, const RgbaImage& b) {
  return ImageError::whole(a, b).rmse;
}

inline double maxDiff255(const RgbaImage& a, const RgbaImage& b) {
  return ImageError::whole(a, b).maxAbs;
}

inline RgbaImage quantized(RgbaImage image) {
  for (float& v : image.rgba()) v = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
  return image;
}

inline bool allFinite(const RgbaImage& image) {
  return std::all_of(image.rgba().begin(), image.rgba().end(),
                     [](float v) { return std::isfinite(v); });
}

// Fraction of pixels that differ from the background.
inline double coverage(const RgbaImage& image) {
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

inline RaycastSettings settingsFor(BlendMode blend = BlendMode::Composite) {
  RaycastSettings s;
  s.blend = blend;
  return s;
}

// HWRC and SOFTRC compute the same image: docs/BENCHMARKS.md states they agree to ~1e-4/255 RMSE
// over the volume's footprint (background pixels, equal in both, are not counted). The bound
// leaves float rounding room; a one-sample shift of the schedule or a half-voxel offset
// costs 1-10/255 on these volumes.
constexpr double kAgreementRmse = 1e-3;

inline double footprintRmse(const RgbaImage& a, const RgbaImage& b) {
  return ImageError::footprint(a, b).rmse;
}

inline void expectAgreement(HwrcScene& scene, const Volume& volume, const TransferFunction& tf,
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

}  // namespace cardio
