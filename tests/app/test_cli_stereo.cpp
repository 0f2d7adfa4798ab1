// `render --stereo` as a user runs it: a left/right pair, the composed outputs made from exactly
// that pair, their sizes, and usage errors that exit 2 with the reason.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "core/raycast/StereoComposer.h"
#include "io/export/ImageFile.h"
#include "support/CliRun.h"
#include "support/TempDir.h"

namespace {

using namespace cardio;

const std::string kRender = "render phantom:size=48,phases=2 --mapper softrc --no-jitter ";

double maxDifference(const RgbaImage& a, const RgbaImage& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.rgba().size(); ++i)
    worst = std::max(worst, double(std::abs(a.rgba()[i] - b.rgba()[i])));
  return worst;
}

}  // namespace

TEST(CliStereo, OutputsAreComposedFromTheLeftRightPair) {
  TempDir dir;
  const CliRun pair =
      cardio4d(kRender + "--size 64x48 --stereo pair --out " + dir.file("e.exr"), dir);
  ASSERT_EQ(pair.status, 0) << pair.err;
  const RgbaImage left = readImage(dir.file("e-left.exr"));
  const RgbaImage right = readImage(dir.file("e-right.exr"));
  ASSERT_EQ(left.width(), 64);
  EXPECT_GT(maxDifference(left, right), 0.1);  // the eyes see different images
  for (const std::string output : {"anaglyph", "interlaced", "sbs", "left", "right"}) {
    const std::string file = dir.file(output + ".exr");
    const CliRun run =
        cardio4d(kRender + "--size 64x48 --stereo " + output + " --out " + file, dir);
    ASSERT_EQ(run.status, 0) << run.err;
    const RgbaImage expected = StereoComposer::compose(StereoComposer::parse(output), left, right);
    const RgbaImage written = readImage(file);
    ASSERT_TRUE(written.sameSize(expected)) << output;
    EXPECT_LT(maxDifference(written, expected), 1e-6) << output;
  }
  EXPECT_EQ(readImage(dir.file("sbs.exr")).width(), 128);
  const CliRun half =
      cardio4d(kRender + "--size 64x48 --stereo sbs-half --out " + dir.file("h.exr"), dir);
  ASSERT_EQ(half.status, 0) << half.err;
  const RgbaImage h = readImage(dir.file("h.exr"));
  EXPECT_EQ(h.width(), 64);
  EXPECT_EQ(h.height(), 48);
}

TEST(CliStereo, PhysicalOptionsChangeTheDisparity) {
  TempDir dir;
  ASSERT_EQ(cardio4d(kRender + "--size 48x48 --stereo pair --eye-separation 1 --out " +
                         dir.file("near.exr"),
                     dir)
                .status,
            0);
  const double small =
      maxDifference(readImage(dir.file("near-left.exr")), readImage(dir.file("near-right.exr")));
  ASSERT_EQ(cardio4d(kRender + "--size 48x48 --stereo pair --eye-separation 80 --out " +
                         dir.file("far.exr"),
                     dir)
                .status,
            0);
  const double large =
      maxDifference(readImage(dir.file("far-left.exr")), readImage(dir.file("far-right.exr")));
  EXPECT_LT(small, large);
}

TEST(CliStereo, BadStereoOptionsExitTwoWithTheReason) {
  TempDir dir;
  const std::string out = " --out " + dir.file("x.png");
  const struct {
    std::string args, message;
  } cases[] = {
      {"--stereo wiggle", "unknown stereo output 'wiggle'"},
      {"--focal 300", "--focal needs --stereo"},
      {"--stereo anaglyph --stereo-preset toe-in", "unknown stereo preset 'toe-in'"},
      {"--stereo anaglyph --stereo-preset paper --eye-separation 60",
       "belong to --stereo-preset physical"},
      {"--stereo sbs-half --size 63x40", "even width"},
      {"--stereo anaglyph --eye-separation -3", "positive"},
      {"--stereo anaglyph --view 0,0,1,parallel", "perspective"},
  };
  for (const auto& c : cases) {
    const CliRun run = cardio4d(kRender + c.args + out, dir);
    EXPECT_EQ(run.status, 2) << c.args;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << ": " << run.err;
  }
}
