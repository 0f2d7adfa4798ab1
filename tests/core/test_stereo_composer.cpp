#include <gtest/gtest.h>

#include <stdexcept>

#include "core/raycast/StereoComposer.h"

using namespace cardio;

namespace {
RgbaImage flat(int w, int h, float r, float g, float b) {
  RgbaImage image(w, h);
  image.fill(r, g, b, 1.0f);
  return image;
}
}  // namespace

TEST(StereoComposer, AnaglyphIsDuboisLeastSquaresInLinearRgb) {
  const RgbaImage out =
      StereoComposer::anaglyph(flat(3, 2, 0.2f, 0.4f, 0.6f), flat(3, 2, 0.5f, 0.3f, 0.1f));
  // By hand from Dubois' red-cyan matrices.
  const float* p = out.pixel(2, 1);
  EXPECT_NEAR(p[0], 0.3496, 1e-5);
  EXPECT_NEAR(p[1], 0.3661, 1e-5);
  EXPECT_NEAR(p[2], 0.0427, 1e-5);
  EXPECT_EQ(p[3], 1.0f);
  // Not a channel swap: the left eye's green and blue reach the red channel.
  const RgbaImage swapTest = StereoComposer::anaglyph(flat(1, 1, 0, 1, 0), flat(1, 1, 0, 0, 0));
  EXPECT_NEAR(swapTest.pixel(0, 0)[0], 0.449, 1e-6);
  EXPECT_EQ(swapTest.pixel(0, 0)[1], 0.0f);  // -0.062 clamped
}

TEST(StereoComposer, AnaglyphKeepsAGreyAtZeroDisparityGrey) {
  const RgbaImage out =
      StereoComposer::anaglyph(flat(2, 2, 0.5f, 0.5f, 0.5f), flat(2, 2, 0.5f, 0.5f, 0.5f));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.pixel(1, 1)[c], 0.5, 0.001) << c;
}

TEST(StereoComposer, InterlacedTakesTheTopRowFromTheLeftEye) {
  const RgbaImage out = StereoComposer::interlaced(flat(4, 5, 1, 1, 1), flat(4, 5, 0, 0, 0));
  // Rows are bottom-up; y = 4 is the top row.
  for (int x = 0; x < 4; ++x) {
    EXPECT_EQ(out.pixel(x, 4)[0], 1.0f);
    EXPECT_EQ(out.pixel(x, 3)[0], 0.0f);
    EXPECT_EQ(out.pixel(x, 2)[0], 1.0f);
    EXPECT_EQ(out.pixel(x, 1)[0], 0.0f);
    EXPECT_EQ(out.pixel(x, 0)[0], 1.0f);
  }
}

TEST(StereoComposer, SideBySidePutsTheLeftEyeOnTheLeft) {
  RgbaImage left = flat(3, 2, 0, 0, 0), right = flat(3, 2, 0, 0, 0);
  left.pixel(1, 0)[0] = 0.25f;
  right.pixel(2, 1)[1] = 0.75f;
  const RgbaImage out = StereoComposer::compose(StereoOutput::SideBySide, left, right);
  ASSERT_EQ(out.width(), 6);
  ASSERT_EQ(out.height(), 2);
  EXPECT_EQ(out.pixel(1, 0)[0], 0.25f);
  EXPECT_EQ(out.pixel(5, 1)[1], 0.75f);
  EXPECT_EQ(out.pixel(4, 0)[0], 0.0f);
}

TEST(StereoComposer, SideBySideHalfSqueezesEachEyeToHalfItsWidth) {
  RgbaImage left = flat(4, 1, 0, 0, 0), right = flat(4, 1, 1, 1, 1);
  left.pixel(2, 0)[0] = 0.5f;  // averaged with column 3 into output column 1
  const RgbaImage out = StereoComposer::compose(StereoOutput::SideBySideHalf, left, right);
  ASSERT_EQ(out.width(), 4);
  EXPECT_EQ(out.pixel(0, 0)[0], 0.0f);
  EXPECT_EQ(out.pixel(1, 0)[0], 0.25f);
  EXPECT_EQ(out.pixel(2, 0)[0], 1.0f);
  EXPECT_EQ(out.pixel(3, 0)[0], 1.0f);
  EXPECT_THROW(StereoComposer::sideBySideHalf(flat(3, 1, 0, 0, 0), flat(3, 1, 0, 0, 0)),
               std::invalid_argument);
  EXPECT_NO_THROW(StereoComposer::checkWidth(StereoOutput::SideBySide, 3));
}

TEST(StereoComposer, RefusesMismatchedEyesAndUnknownNames) {
  EXPECT_THROW(StereoComposer::anaglyph(flat(2, 2, 0, 0, 0), flat(3, 2, 0, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(StereoComposer::parse("wiggle"), std::invalid_argument);
  for (const std::string& name : StereoComposer::names())
    EXPECT_EQ(StereoComposer::name(StereoComposer::parse(name)), name);
}
