// The converged reference (SOFTRC in double at 1/16 voxel) against EXACT, the ground truth that
// shares none of its code (core/raycast/ExactRaycaster), through OffscreenRender's mapper table, on
// a small phantom (96^3 at 100 x 100 so each render takes a fraction of a second; the default 192^3
// phantom and the head CT at 400 x 400 are measured in docs/BENCHMARKS.md). Issue 8 requires RMSE
// <= 0.1/255 over the footprint.
#include <gtest/gtest.h>

#include <vtkCamera.h>

#include "core/ImageError.h"
#include "io/PresetLibrary.h"
#include "io/volume/SeriesLoader.h"
#include "render/CameraSetup.h"
#include "render/OffscreenRender.h"

using namespace cardio;

namespace {

constexpr double kBound = 0.1;  // 0..255 scale

const Volume& smallPhantom() {
  static const PhaseSeries series = loadSeries("phantom:size=96");
  return series.phase(0).volume;
}

RenderRequest request(const std::string& mapper) {
  RenderRequest r;
  r.mapper = mapper;
  r.width = r.height = 100;
  r.view = ViewSpec{30, -20, 1.0};
  r.background = {0.1, 0.15, 0.2};
  return r;
}

}  // namespace

TEST(ExactReference, ReferenceIsWithinATenthOfAGreyLevelOfExact) {
  for (const std::string preset : {"cardiac", "bone"}) {
    const TransferFunction tf = transferFunctionPreset(preset);
    const RgbaImage exact = renderImage(smallPhantom(), tf, request("exact"));
    const RgbaImage reference = renderImage(smallPhantom(), tf, request("reference"));
    const ImageError e = ImageError::footprint(reference, exact);
    EXPECT_LE(e.rmse, kBound) << preset << ": max " << e.maxAbs;
    EXPECT_GT(e.pixels, 2000u) << preset;  // the phantom covers much of the image
    std::printf("%s: reference vs exact RMSE %.4f max %.4f over %zu pixels\n", preset.c_str(),
                e.rmse, e.maxAbs, e.pixels);
  }
}

TEST(ExactReference, TheTableSizeIsWhatSeparatedThem) {
  // At 512 bins of 8 HU (the renderers' kPreIntegrationSize) the reference is several times
  // further from EXACT than at kReferencePreIntegrationSize: the table's binning of the TF's
  // kinks, not the sample schedule, was the reference's error on the cardiac preset.
  const TransferFunction tf = transferFunctionPreset("cardiac");
  const RenderRequest r = request("reference");
  const RgbaImage exact = renderImage(smallPhantom(), tf, request("exact"));
  const RayCamera camera = rayCamera(makeCamera(smallPhantom().geometry(), r.view), 100, 100);
  RaycastSettings settings = RaycastSettings::reference();
  settings.background = r.background;
  PreIntegrationRange coarse, fine;
  coarse.size = kPreIntegrationSize;
  fine.size = kReferencePreIntegrationSize;
  const double coarseRmse =
      ImageError::footprint(SoftwareRaycaster(smallPhantom(), tf, coarse).render(camera, settings),
                            exact)
          .rmse;
  const double rmse =
      ImageError::footprint(SoftwareRaycaster(smallPhantom(), tf, fine).render(camera, settings),
                            exact)
          .rmse;
  EXPECT_GT(coarseRmse, kBound);
  EXPECT_GT(coarseRmse, 2 * rmse);
  std::printf("reference vs exact RMSE: %.4f at %d bins, %.4f at %d\n", coarseRmse,
              kPreIntegrationSize, rmse, kReferencePreIntegrationSize);
}

TEST(ExactReference, MipIsTheExactMaximumInBoth) {
  // Both take the exact maximum of the trilinear field along each ray (the ends and turning
  // points of the cubic in every cell): the exact mapper per cell from its own cubic, the
  // reference (SOFTRC) through core/mpr/LineExtreme, whatever its step. Bone opacity rises with
  // HU, so a sampled maximum would show as a lower opacity; the two agree to rounding instead.
  RenderRequest r = request("exact");
  r.blend = BlendMode::Mip;
  const TransferFunction tf = transferFunctionPreset("bone");
  const RgbaImage exact = renderImage(smallPhantom(), tf, r);
  r.mapper = "reference";
  const RgbaImage reference = renderImage(smallPhantom(), tf, r);
  int seen = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      ASSERT_NEAR(exact.pixel(x, y)[3], reference.pixel(x, y)[3], 1e-5) << x << "," << y;
      seen += exact.pixel(x, y)[3] > 0.01f;
    }
  EXPECT_GT(seen, 1000);
}
