#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/ImageError.h"

using namespace cardio;

TEST(RgbaImage, StoresRowsBottomUpAndRejectsEmptySizes) {
  RgbaImage image(3, 2, true);
  image.pixel(2, 1)[0] = 0.5f;
  EXPECT_FLOAT_EQ(image.rgba()[4 * (1 * 3 + 2)], 0.5f);
  EXPECT_FLOAT_EQ(image.depth(1, 1), 1.0f);  // depth starts at the far plane
  EXPECT_THROW(RgbaImage(0, 4), std::invalid_argument);
  EXPECT_THROW(RgbaImage(4, -1), std::invalid_argument);
}

TEST(ImageError, IdenticalImagesHaveZeroErrorAndInfinitePsnr) {
  RgbaImage a(4, 4);
  a.fill(0.2f, 0.3f, 0.4f, 0.0f);
  a.pixel(1, 1)[3] = 0.5f;
  const ImageError e = ImageError::footprint(a, a);
  EXPECT_EQ(e.pixels, 1u);
  EXPECT_EQ(e.rmse, 0.0);
  EXPECT_TRUE(std::isinf(e.psnr));
}

TEST(ImageError, MeasuresOnTheFootprintOnly) {
  RgbaImage a(4, 1), b(4, 1);
  a.fill(0, 0, 0, 0);
  b.fill(0, 0, 0, 0);
  a.pixel(0, 0)[3] = 0.5f;  // footprint of a
  b.pixel(1, 0)[3] = 0.5f;  // footprint of b
  a.pixel(0, 0)[0] = 3.0f / 255;
  b.pixel(1, 0)[1] = 6.0f / 255;
  b.pixel(3, 0)[2] = 100.0f / 255;  // outside both footprints: ignored
  const ImageError e = ImageError::footprint(a, b);
  EXPECT_EQ(e.pixels, 2u);
  EXPECT_NEAR(e.rmse, std::sqrt((9.0 + 36.0) / 6.0), 1e-4);
  EXPECT_NEAR(e.maxAbs, 6.0, 1e-4);
  EXPECT_NEAR(e.meanAbs, (3.0 + 6.0) / 6.0, 1e-4);
  EXPECT_NEAR(e.psnr, 20 * std::log10(255 / e.rmse), 1e-9);
  const ImageError all = ImageError::whole(a, b);
  EXPECT_EQ(all.pixels, 4u);
  EXPECT_NEAR(all.maxAbs, 100.0, 1e-4);
  EXPECT_NEAR(all.meanAbs, (3.0 + 6.0 + 100.0) / 12.0, 1e-4);
  const ImageError one = ImageError::masked(a, b, {0, 0, 0, 1});
  EXPECT_EQ(one.pixels, 1u);
  EXPECT_NEAR(one.rmse, 100.0 / std::sqrt(3.0), 1e-3);
}

TEST(ImageError, RejectsMismatchedSizes) {
  RgbaImage a(4, 4), b(4, 5);
  EXPECT_THROW(ImageError::footprint(a, b), std::invalid_argument);
  EXPECT_THROW(ImageError::whole(a, b), std::invalid_argument);
  EXPECT_THROW(ImageError::masked(a, a, {1, 0}), std::invalid_argument);
}
