// Dynamic multiresolution (paper 3.4) in SOFTRC and HWRC: the exact adjustment against the
// uniform small-step image, `none` visibly more transparent in the context (its large segments
// keep one small step's optical depth), λ between them, HWRC against
// SOFTRC with multiresolution on, and a VOI moved without compiling or uploading anything.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <iostream>

#include "core/phantom/HeartPhantom.h"
#include "core/ImageError.h"
#include "core/raycast/VoiStepPolicy.h"
#include "io/PresetLibrary.h"
#include "io/volume/VtkImageConversion.h"
#include "render/CameraSetup.h"
#include "render/OffscreenRender.h"
#include "render/SharedXDisplay.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkCardiacRaycastMapper.h"

namespace cardio {
namespace {

const Volume& heart() {
  static const PhaseSeries series =
      HeartPhantom(PhantomOptions::parse("size=64,phases=1")).generate();
  return series.phase(0).volume;
}

const TransferFunction& cardiac() {
  static const TransferFunction tf = transferFunctionPreset("cardiac");
  return tf;
}

RenderRequest request(const std::string& mapper, double step = 0.25) {
  RenderRequest r;
  r.mapper = mapper;
  r.step = step;
  r.width = r.height = 96;
  return r;
}

VoiStepPolicy policy(MultiresAdjust adjust, int n = 3, double lambda = 1.9, double fraction = 0.3) {
  const auto [low, high] = VoiStepPolicy::centredBox(heart().geometry(), fraction);
  return VoiStepPolicy(low, high, n, adjust, lambda);
}

RgbaImage render(const std::string& mapper, const std::optional<VoiStepPolicy>& multires) {
  RenderRequest r = request(mapper);
  r.multires = multires;
  return renderImage(heart(), cardiac(), r);
}

// The footprint pixels whose ray misses the VOI box: the context region.
std::vector<std::uint8_t> contextMask(const RgbaImage& uniform, const VoiStepPolicy& p) {
  const RayCamera rays = rayCamera(makeCamera(heart().geometry(), ViewSpec{}), 96, 96);
  std::vector<std::uint8_t> mask(uniform.pixelCount());
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      const RayInterval voi = p.span(rays.pixelRay(x, y).origin, rays.pixelRay(x, y).direction);
      const std::size_t i = static_cast<std::size_t>(y) * 96 + x;
      mask[i] = !(voi.exit > voi.enter) && uniform.rgba()[4 * i + 3] > 1e-4f;
    }
  return mask;
}

// Mean of channel `ch` (3: alpha) over the mask, on the 0..255 scale.
double mean255(const RgbaImage& image, const std::vector<std::uint8_t>& mask, int ch) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) {
      sum += image.rgba()[4 * i + ch];
      ++count;
    }
  return 255.0 * sum / count;
}

TEST(Multires, SoftrcExactStaysBelowTheLargeStepsOwnError) {
  // Exact correction makes the context what a uniform image at the large step gives, and the
  // VOI what the small step gives: its error against the uniform small-step image is below the
  // uniform large-step image's (here 3 x 0.25 voxel) and, on this coarse 64^3 phantom at 96^2,
  // below the stated 5/255 (measured 4.1; 2.5 on the 96^3 phantom at 200^2).
  const RgbaImage uniform = render("softrc", std::nullopt);
  const RgbaImage coarse = renderImage(heart(), cardiac(), request("softrc", 0.75));
  const RgbaImage exact = render("softrc", policy(MultiresAdjust::Exact));
  const double eExact = ImageError::footprint(uniform, exact).rmse;
  const double eCoarse = ImageError::footprint(uniform, coarse).rmse;
  std::cout << "[ multires ] exact " << eExact << "/255, uniform at the large step " << eCoarse
            << "/255\n";
  EXPECT_GT(eExact, 0.0);  // the context really took large steps
  EXPECT_LT(eExact, eCoarse);
  EXPECT_LT(eExact, 5.0);
}

TEST(Multires, NoneIsDarkerInTheContextAndLambdaLiesBetween) {
  const RgbaImage uniform = render("softrc", std::nullopt);
  const auto mask = contextMask(uniform, policy(MultiresAdjust::Exact));
  const RgbaImage none = render("softrc", policy(MultiresAdjust::None));
  const RgbaImage lambda = render("softrc", policy(MultiresAdjust::Lambda));
  const RgbaImage exact = render("softrc", policy(MultiresAdjust::Exact));
  for (int ch = 0; ch < 4; ++ch)
    std::cout << "[ multires ] context mean of channel " << ch << " (0..255): uniform "
              << mean255(uniform, mask, ch) << ", none " << mean255(none, mask, ch)
              << ", lambda 1.9 " << mean255(lambda, mask, ch) << ", exact "
              << mean255(exact, mask, ch) << "\n";
  // Large segments with one small step's optical depth: the context is more transparent (alpha
  // 157 -> 135 of 255 here) and its red myocardium paler (143 -> 129), λ = 1.9 halfway, exact
  // within a fifth of none's difference.
  const double u = mean255(uniform, mask, 3), n = mean255(none, mask, 3),
               l = mean255(lambda, mask, 3), e = mean255(exact, mask, 3);
  EXPECT_LT(n, u - 10.0);
  EXPECT_LT(n, l);
  EXPECT_LT(l, u);
  EXPECT_LT(std::abs(e - u), 0.2 * (u - n));
  EXPECT_LT(mean255(none, mask, 0), mean255(uniform, mask, 0) - 5.0);
  const double rNone = ImageError::masked(uniform, none, mask).rmse;
  const double rLambda = ImageError::masked(uniform, lambda, mask).rmse;
  const double rExact = ImageError::masked(uniform, exact, mask).rmse;
  EXPECT_LT(rExact, rLambda);
  EXPECT_LT(rLambda, rNone);
}

TEST(Multires, LambdaOfOneIsNoneAndLambdaOfNIsExact) {
  const RgbaImage none = render("softrc", policy(MultiresAdjust::None));
  const RgbaImage exact = render("softrc", policy(MultiresAdjust::Exact));
  EXPECT_EQ(
      ImageError::whole(none, render("softrc", policy(MultiresAdjust::Lambda, 3, 1.0))).maxAbs,
      0.0);
  EXPECT_EQ(
      ImageError::whole(exact, render("softrc", policy(MultiresAdjust::Lambda, 3, 3.0))).maxAbs,
      0.0);
}

TEST(Multires, HwrcMatchesSoftrcForEveryAdjustment) {
  // The same rule, schedule and optics: within 0.01/255 RMSE over the footprint (measured
  // ~0.001; a sample decided differently at the VOI's faces costs a few pixels ~0.1/255).
  for (auto adjust : {MultiresAdjust::None, MultiresAdjust::Lambda, MultiresAdjust::Exact})
    for (int n : {2, 4}) {
      const VoiStepPolicy p = policy(adjust, n);
      const ImageError e = ImageError::footprint(render("softrc", p), render("hwrc", p));
      EXPECT_LT(e.rmse, 0.01) << p.describe() << ", max " << e.maxAbs;
      EXPECT_GT(e.pixels, 1000u);
    }
}

TEST(Multires, HwrcMovesTheVoiWithoutCompilingOrUploading) {
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  window->SetSize(96, 96);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkCardiacRaycastMapper> mapper;
  mapper->SetTransferFunction(cardiac());
  mapper->SetSampleStep(0.25);
  mapper->SetInputData(toVtkImage(heart()));
  vtkNew<vtkVolume> prop;
  prop->SetMapper(mapper);
  prop->SetProperty(makeVolumeProperty(cardiac()));
  renderer->AddVolume(prop);
  renderer->SetActiveCamera(makeCamera(heart().geometry(), ViewSpec{}));
  auto frame = [&] {
    window->Render();
    vtkNew<vtkFloatArray> pixels;
    window->GetRGBAPixelData(0, 0, 95, 95, 0, pixels);
    RgbaImage out(96, 96);
    std::copy(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * out.pixelCount(),
              out.rgba().begin());
    return out;
  };
  mapper->SetMultiresolution(policy(MultiresAdjust::Exact, 3, 1.9, 0.3));
  const RgbaImage first = frame();
  ASSERT_TRUE(mapper->GetLastError().empty()) << mapper->GetLastError();
  const int compiles = mapper->GetProgramCompileCount();
  const int uploads = mapper->GetVolumeUploadCount();
  const int tables = mapper->GetTableBuildCount();
  EXPECT_EQ(uploads, 1);
  // Another box, n and adjustment: uniforms only.
  const VoiStepPolicy moved = policy(MultiresAdjust::None, 4, 1.9, 0.05);
  mapper->SetMultiresolution(moved);
  const RgbaImage second = frame();
  EXPECT_EQ(mapper->GetProgramCompileCount(), compiles);
  EXPECT_EQ(mapper->GetVolumeUploadCount(), uploads);
  EXPECT_EQ(mapper->GetTableBuildCount(), tables);
  EXPECT_GT(ImageError::whole(first, second).maxAbs, 10.0);  // the new VOI took effect
  // ... and it is the moved VOI's image: SOFTRC's, within the window's 8-bit rounding.
  RgbaImage softrc = render("softrc", moved).quantized8();
  EXPECT_LE(ImageError::whole(second, softrc).maxAbs, 1.0 + 1e-3);
}

}  // namespace
}  // namespace cardio
