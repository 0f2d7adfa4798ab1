// HWRC at a reduced render resolution drawn upscaled (the ECG gating's resolution control):
// the background stays exactly as drawn, a uniform region stays uniform, the error against
// full resolution grows as the scale falls, and scale 1 is the full-resolution path itself.
#include <gtest/gtest.h>

#include "render/HwrcTestScene.h"

namespace cardio {
namespace {

// The largest change between the two images over the pixels whose neighbours within 4 pixels
// all have exactly the background colour in `full` (outside the footprint and the reach of the
// upscaling filter).
double maxBackgroundChange(const RgbaImage& full, const RgbaImage& reduced) {
  const int w = full.width(), h = full.height();
  const auto background = [&](int x, int y) {
    const std::size_t p = static_cast<std::size_t>(y) * w + x;
    for (int ch = 0; ch < 3; ++ch)
      if (std::abs(full.rgba()[4 * p + ch] - kBackground[ch]) > 1e-6) return false;
    return true;
  };
  double worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool far = true;
      for (int dy = -4; dy <= 4 && far; ++dy)
        for (int dx = -4; dx <= 4 && far; ++dx)
          far = background(std::clamp(x + dx, 0, w - 1), std::clamp(y + dy, 0, h - 1));
      if (!far) continue;
      const std::size_t p = static_cast<std::size_t>(y) * w + x;
      for (int ch = 0; ch < 3; ++ch)
        worst = std::max(worst, static_cast<double>(std::abs(full.rgba()[4 * p + ch] -
                                                             reduced.rgba()[4 * p + ch])));
    }
  return worst;
}

TEST(HwrcRenderScale, UpscaledImagesKeepTheBackgroundAndConvergeToFullResolution) {
  const Volume v = phantom({48, 44, 40});
  HwrcScene scene(v, 160, 128);
  const RgbaImage full = scene.render();
  std::vector<double> errors;
  for (const double scale : {0.75, 0.5, 0.25}) {
    scene.mapper()->SetRenderScale(scale);
    const RgbaImage reduced = scene.render();
    ASSERT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
    ASSERT_TRUE(allFinite(reduced));
    // Outside the footprint the upscaled target is transparent: the background as drawn.
    EXPECT_LT(maxBackgroundChange(full, reduced), 1e-6) << scale;
    errors.push_back(ImageError::footprint(full, reduced).rmse);
    EXPECT_GT(errors.back(), 0.0) << scale;
  }
  EXPECT_LT(errors[0], errors[1]);
  EXPECT_LT(errors[1], errors[2]);
  scene.mapper()->SetRenderScale(1.0);
  EXPECT_EQ(rmse255(scene.render(), full), 0.0) << "scale 1 is the full-resolution path";
}

TEST(HwrcRenderScale, AUniformSlabStaysUniformAndTheBackgroundUntouched) {
  // A constant volume seen face on fills a rectangle with one colour: upscaling the reduced
  // image of it changes nothing inside (away from its border) nor outside.
  VolumeGeometry g;
  g.dimensions = {24, 24, 24};
  Volume v(g);
  for (int k = 0; k < 24; ++k)
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i) v.at(i, j, k) = 200;
  HwrcScene scene(v, 96, 96);
  setupCamera(scene.camera(), v.geometry(), ViewSpec{0.0, 0.0, 0.6, true});
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(3071, 0.02);
  tf.addColor(-1024, {0.9, 0.3, 0.1});
  tf.addColor(3071, {0.9, 0.3, 0.1});
  scene.mapper()->SetTransferFunction(tf);
  const RgbaImage full = scene.render();
  scene.mapper()->SetRenderScale(0.5);
  const RgbaImage reduced = scene.render();
  const int centre = 4 * (48 * 96 + 48);
  ASSERT_GT(std::abs(full.rgba()[centre] - kBackground[0]), 0.05) << "the slab is drawn";
  for (int y = 40; y < 56; ++y)
    for (int x = 40; x < 56; ++x)
      for (int ch = 0; ch < 4; ++ch)
        EXPECT_NEAR(reduced.rgba()[4 * (y * 96 + x) + ch], full.rgba()[4 * (y * 96 + x) + ch],
                    2e-3);
  EXPECT_LT(maxBackgroundChange(full, reduced), 1e-6) << "the background as drawn";
}

}  // namespace
}  // namespace cardio
