// The export's parts without a display: MovieExport's frame schedule (cardiac time, orbit) and
// its finish/cancel rule, MovieWriter's MP4 read back by MovieProbe, PngSequenceWriter's frames
// read back exactly, the size checks, and base64 against RFC 4648's test vectors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "core/ImageError.h"
#include "io/Base64.h"
#include "io/export/ImageFile.h"
#include "io/export/MovieExport.h"
#include "io/export/MovieProbe.h"
#include "io/export/MovieWriter.h"
#include "io/export/PngSequenceWriter.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

// A frame that changes with its index: a moving ramp.
RgbaImage testFrame(int width, int height, int index) {
  RgbaImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float* p = image.pixel(x, y);
      p[0] = float((x + 3 * index) % width) / width;
      p[1] = float(y) / height;
      p[2] = 0.5f;
      p[3] = 1.0f;
    }
  return image;
}

MovieFormat format(int width, int height, double fps) {
  MovieFormat f;
  f.width = width;
  f.height = height;
  f.fps = fps;
  return f;
}

TEST(MoviePlan, FramesAreTheCyclesAtTheHeartRateTimesTheFrameRate) {
  MoviePlan plan;
  plan.rrSeconds = 60.0 / 75;  // 0.8 s
  plan.fps = 20;
  EXPECT_EQ(plan.frameCount(), 16);
  plan.cycles = 2.5;
  EXPECT_EQ(plan.frameCount(), 40);
  plan.fps = 0;
  EXPECT_THROW(plan.validate(), std::invalid_argument);
}

TEST(MovieExport, ScheduleAdvancesCardiacTimeAtTheRealRateAndTurnsTheCamera) {
  TempDir dir("export");
  MoviePlan plan;
  plan.cycles = 2;
  plan.rrSeconds = 0.8;
  plan.fps = 20;
  plan.orbitDegrees = 360;
  MovieExport movie(plan,
                    std::make_unique<PngSequenceWriter>(dir.file("f") + "/", format(8, 8, 20)));
  ASSERT_EQ(movie.frameCount(), 32);
  for (int i = 0; i < 32; ++i) {
    const double seconds = i / 20.0;
    EXPECT_NEAR(movie.cardiacTime(i), std::fmod(seconds / 0.8, 1.0), 1e-12) << i;
    EXPECT_NEAR(movie.azimuth(i), 360.0 * i / 32, 1e-12);
  }
  EXPECT_DOUBLE_EQ(movie.cardiacTime(16), 0.0);  // the second beat starts at the R peak
  for (int i = 0; i < 32; ++i) {
    EXPECT_FALSE(movie.done());
    EXPECT_DOUBLE_EQ(movie.nextCardiacTime(), movie.cardiacTime(i));
    movie.addFrame(testFrame(8, 8, i));
  }
  EXPECT_TRUE(movie.finished());
  EXPECT_DOUBLE_EQ(movie.progress(), 1.0);
  EXPECT_THROW(movie.addFrame(testFrame(8, 8, 0)), std::logic_error);
}

TEST(MovieWriter, Mp4HoldsEveryFrameAtTheRate) {
  TempDir dir("export");
  const std::string path = dir.file("ramp.mp4");
  MovieWriter writer(path, format(64, 48, 12.5));
  EXPECT_FALSE(writer.encoderName().empty());
  for (int i = 0; i < 25; ++i) writer.addFrame(testFrame(64, 48, i));
  writer.finish();
  const MovieProbe probe = MovieProbe::read(path);
  EXPECT_EQ(probe.frames, 25);
  EXPECT_EQ(probe.width, 64);
  EXPECT_EQ(probe.height, 48);
  EXPECT_DOUBLE_EQ(probe.fps, 12.5);
  EXPECT_NEAR(probe.durationS, 2.0, 1e-6);
}

// H.264 is lossy: each decoded frame is near the one sent (CRF 20, 4:2:0), and nearer to it than
// to its neighbours, so the frames come back in order.
TEST(MovieWriter, DecodedFramesAreTheFramesSentInOrder) {
  TempDir dir("export");
  const std::string path = dir.file("ramp.mp4");
  MovieWriter writer(path, format(64, 48, 25));
  for (int i = 0; i < 10; ++i) writer.addFrame(testFrame(64, 48, i));
  writer.finish();
  for (int i : {0, 4, 9}) {
    const RgbaImage decoded = MovieProbe::frame(path, i);
    ASSERT_EQ(decoded.width(), 64);
    const double own = ImageError::whole(decoded, testFrame(64, 48, i)).meanAbs;
    EXPECT_LT(own, 6.0) << i;
    for (int other : {i - 1, i + 1}) {
      if (other < 0 || other >= 10) continue;
      const double neighbour = ImageError::whole(decoded, testFrame(64, 48, other)).meanAbs;
      EXPECT_LT(own, neighbour) << i << " " << other;
    }
  }
  EXPECT_THROW(MovieProbe::frame(path, 10), std::out_of_range);
}

TEST(MovieWriter, RefusesOddSizesAndWrongFrames) {
  TempDir dir("export");
  const std::string path = dir.file("odd.mp4");
  try {
    MovieWriter(path, format(65, 48, 25));
    FAIL() << "odd width accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("even width and height"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(path));
  MovieWriter writer(dir.file("even.mp4"), format(64, 48, 25));
  EXPECT_THROW(writer.addFrame(testFrame(32, 48, 0)), std::invalid_argument);
}

TEST(MovieExport, CancelAndUnfinishedWritersLeaveNothingBehind) {
  TempDir dir("export");
  const std::string mp4 = dir.file("cut.mp4");
  MoviePlan plan;
  MovieExport movie(plan, openFrameSink(mp4, format(32, 32, 25)));
  movie.addFrame(testFrame(32, 32, 0));
  ASSERT_TRUE(fs::exists(mp4));
  movie.cancel();
  EXPECT_TRUE(movie.cancelled());
  EXPECT_FALSE(fs::exists(mp4));
  {
    MovieWriter dropped(mp4, format(32, 32, 25));
    dropped.addFrame(testFrame(32, 32, 0));
  }
  EXPECT_FALSE(fs::exists(mp4));
  const std::string folder = dir.file("frames") + "/";
  {
    PngSequenceWriter dropped(folder, format(8, 8, 25));
    dropped.addFrame(testFrame(8, 8, 0));
    EXPECT_TRUE(fs::exists(dropped.framePath(0)));
  }
  EXPECT_FALSE(fs::exists(folder));  // it made the folder, so it took it away
}

TEST(PngSequenceWriter, FramesReadBackAsWritten) {
  TempDir dir("export");
  PngSequenceWriter writer(dir.file("seq"), format(17, 9, 25));  // odd sizes are fine here
  for (int i = 0; i < 3; ++i) writer.addFrame(testFrame(17, 9, i));
  writer.finish();
  EXPECT_EQ(PngSequenceWriter::frameName(2), "frame_00002.png");
  for (int i = 0; i < 3; ++i) {
    const RgbaImage back = readImage(writer.framePath(i));
    const RgbaImage sent = testFrame(17, 9, i).quantized8();
    ASSERT_TRUE(back.sameSize(sent));
    for (std::size_t k = 0; k < sent.rgba().size(); ++k)
      ASSERT_NEAR(back.rgba()[k], sent.rgba()[k], 1e-6) << i << " " << k;
  }
}

TEST(FrameSink, OutputNameChoosesTheFormat) {
  TempDir dir("export");
  EXPECT_TRUE(isSequenceFolder(dir.file("x") + "/"));
  EXPECT_TRUE(isSequenceFolder(dir.path().string()));
  EXPECT_FALSE(isSequenceFolder(dir.file("x.mp4")));
  EXPECT_THROW(openFrameSink(dir.file("x.avi"), format(8, 8, 25)), std::invalid_argument);
}

TEST(Base64, MatchesTheRfc4648Vectors) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode(std::string("\xff\xfe", 2)), "//4=");
}

}  // namespace
}  // namespace cardio
