// `cardio4d movie` end to end: the MP4 decodes (libavformat, io/export/MovieProbe) to the frames,
// size and rate asked for; the PNG sequence matches still renders of the same scene at the same
// cardiac times and camera turns; Ctrl-C removes the partial file; bad options exit 2 with the
// reason. Rendering needs an X display (ctest runs under xvfb-run).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/ImageError.h"
#include "io/export/ImageFile.h"
#include "io/export/MovieProbe.h"
#include "support/TempDir.h"
#include "support/CliRun.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

// 10 phases at 75 bpm: R-R 0.8 s, so at 25 fps every second frame falls on a phase.
const std::string kPhantom = "'phantom:size=64,phases=10,hr=75'";

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

#define NEED_DISPLAY() \
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)"

// The largest channel difference between two 8-bit pictures, in 1/255 steps.
int maxDifference(const RgbaImage& a, const RgbaImage& b) {
  EXPECT_TRUE(a.sameSize(b));
  float worst = 0;
  for (std::size_t i = 0; i < a.rgba().size(); ++i)
    if (i % 4 != 3) worst = std::max(worst, std::abs(a.rgba()[i] - b.rgba()[i]));
  return static_cast<int>(std::lround(worst * 255));
}

TEST(CliMovie, Mp4DecodesToTheFramesSizeAndRateAskedFor) {
  NEED_DISPLAY();
  TempDir dir("movie");
  const std::string mp4 = dir.file("beat.mp4");
  const CliRun run = cardio4d(
      "movie " + kPhantom + " --out " + mp4 + " --fps 20 --size 160x128 --mapper softrc --json",
      dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const MovieProbe probe = MovieProbe::read(mp4);
  EXPECT_EQ(probe.frames, 16);  // round(0.8 s * 20 fps)
  EXPECT_EQ(probe.width, 160);
  EXPECT_EQ(probe.height, 128);
  EXPECT_DOUBLE_EQ(probe.fps, 20.0);
  EXPECT_NEAR(probe.durationS, 0.8, 1e-6);
  EXPECT_EQ(probe.codec, "h264");
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["frames"], 16);
  EXPECT_EQ(j["bytes"], fs::file_size(mp4));
  EXPECT_EQ(j["file"], mp4);
}

// The MP4's pictures are the PNG sequence's (the same frames, H.264 at CRF 20 in between): each
// decoded frame is within a mean of 5 8-bit steps of its PNG (the 8-bit limited-range YUV round
// trip alone moves a colour by up to 3 steps, lossless or not), and nearer to it than to the
// PNG a quarter of a beat away.
TEST(CliMovie, Mp4FramesAreThePngFrames) {
  NEED_DISPLAY();
  TempDir dir("movie");
  const std::string mp4 = dir.file("beat.mp4"), frames = dir.file("frames") + "/";
  const std::string common = " --fps 20 --size 96x80 --mapper softrc";
  ASSERT_EQ(cardio4d("movie " + kPhantom + " --out " + mp4 + common, dir).status, 0);
  ASSERT_EQ(cardio4d("movie " + kPhantom + " --out " + frames + common, dir).status, 0);
  auto png = [&](int i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    return readImage(frames + name);
  };
  for (int i : {0, 6, 15}) {
    const RgbaImage decoded = MovieProbe::frame(mp4, i);
    const double own = ImageError::whole(decoded, png(i)).meanAbs;
    EXPECT_LT(own, 5.0) << i;
    EXPECT_LT(own, ImageError::whole(decoded, png((i + 4) % 16)).meanAbs) << i;
  }
}

TEST(CliMovie, CyclesAndHeartRateSetTheLength) {
  NEED_DISPLAY();
  TempDir dir("movie");
  const std::string mp4 = dir.file("slow.mp4");
  // Two cycles at 48 bpm (1.25 s each) at 12 fps: 30 frames, 2.5 s.
  const CliRun run = cardio4d("movie " + kPhantom + " --out " + mp4 +
                                  " --hr 48 --cycles 2 --fps 12 --size 96x64 --mapper softrc",
                              dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const MovieProbe probe = MovieProbe::read(mp4);
  EXPECT_EQ(probe.frames, 30);
  EXPECT_NEAR(probe.durationS, 2.5, 1e-6);
}

// Frame 2k of a 25 fps movie is at cardiac time k / 10, phase k: it must be the picture
// `view --headless` draws of phase k through the same scene: softrc, and hwrc (which blends
// the bracketing phases, here with weight 0). Both are deterministic, jitter included (it is a
// fixed per-pixel pattern). Tolerance: one 8-bit step, for rounding in the two read-back paths.
void expectFramesMatchStills(const std::string& mapper) {
  TempDir dir("movie");
  const std::string frames = dir.file("frames") + "/";
  const std::string stills = dir.file("stills");
  ASSERT_EQ(cardio4d("movie " + kPhantom + " --out " + frames + " --fps 25 --size 96x80 --mapper " +
                         mapper + " --json",
                     dir)
                .status,
            0);
  const CliRun view = cardio4d(
      "view " + kPhantom + " --headless --out " + stills + " --size 96x80 --mapper " + mapper, dir);
  ASSERT_EQ(view.status, 0) << view.err;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(frames)) count += entry.is_regular_file();
  EXPECT_EQ(count, 20);
  for (int k = 0; k < 10; ++k) {
    char frame[64], still[64];
    std::snprintf(frame, sizeof frame, "frame_%05d.png", 2 * k);
    std::snprintf(still, sizeof still, "phase_%02d.png", k);
    const RgbaImage a = readImage(frames + frame), b = readImage(stills + "/" + still);
    EXPECT_LE(maxDifference(a, b), 1) << mapper << ": " << frame << " vs " << still;
  }
}

TEST(CliMovie, PngSequenceMatchesStillRendersOfThePhasesSoftrc) {
  NEED_DISPLAY();
  expectFramesMatchStills("softrc");
}

TEST(CliMovie, PngSequenceMatchesStillRendersOfThePhasesHwrc) {
  NEED_DISPLAY();
  expectFramesMatchStills("hwrc");
}

// An orbit turns the camera about the view-up axis: with elevation 0 a turn of D from azimuth A
// is the view from azimuth A + D.
TEST(CliMovie, OrbitFrameIsTheViewFromTheTurnedAzimuth) {
  NEED_DISPLAY();
  TempDir dir("movie");
  const std::string orbit = dir.file("orbit") + "/", turned = dir.file("turned") + "/";
  // 60 bpm, 4 fps: 4 frames, the orbit at 0, 22.5, 45, 67.5 degrees.
  const std::string common = " --hr 60 --fps 4 --size 64x64 --mapper softrc";
  ASSERT_EQ(
      cardio4d("movie " + kPhantom + " --out " + orbit + common + " --view 30,0,1 --orbit 90", dir)
          .status,
      0);
  ASSERT_EQ(
      cardio4d("movie " + kPhantom + " --out " + turned + common + " --view 75,0,1", dir).status,
      0);
  const RgbaImage a = readImage(orbit + "frame_00002.png"),
                  b = readImage(turned + "frame_00002.png");
  EXPECT_LE(maxDifference(a, b), 1);
  EXPECT_GT(maxDifference(readImage(orbit + "frame_00000.png"), b), 1);  // the turn shows
}

// Ctrl-C during the export: exit 130, the partial MP4 removed.
TEST(CliMovie, InterruptRemovesThePartialFile) {
  NEED_DISPLAY();
  TempDir dir("movie");
  const std::string mp4 = dir.file("long.mp4"), err = dir.file("err.txt");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    execl(CARDIO4D_BINARY, CARDIO4D_BINARY, "movie", "phantom:size=64,phases=10,hr=75", "--out",
          mp4.c_str(), "--cycles", "200", "--size", "64x64", "--mapper", "softrc", nullptr);
    _exit(127);
  }
  // Waits (up to a minute, not a speed limit) until frames are being written.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (slurp(err).find("frame 3/") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(mp4)) << slurp(err);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(mp4));
  EXPECT_NE(slurp(err).find("cancelled at frame"), std::string::npos) << slurp(err);
}

TEST(CliMovie, BadOptionsExitTwoWithTheReason) {
  TempDir dir("movie");
  struct Case {
    std::string args, reason;
  };
  const std::vector<Case> cases = {
      {"--out " + dir.file("m.mp4") + " --size 161x128", "even width and height"},
      {"--out " + dir.file("m.avi"), "give a .mp4 file or a folder"},
      {"--out " + dir.file("m.mp4") + " --frobnicate 3", "frobnicate"},
      {"--out " + dir.file("m.mp4") + " --fps 0", "--fps expects a positive number"},
      {"--out " + dir.file("m.mp4") + " --mapper 3dtm", "unknown mapper '3dtm'"},
      {"", "--out F.mp4|DIR/ is required"},
  };
  for (const Case& c : cases) {
    const CliRun run = cardio4d("movie " + kPhantom + " " + c.args, dir);
    EXPECT_EQ(run.status, 2) << c.args;
    EXPECT_NE(run.err.find(c.reason), std::string::npos) << c.args << ": " << run.err;
  }
}

TEST(CliMovie, UnwritablePathIsNamed) {
  NEED_DISPLAY();
  TempDir dir("movie");
  const std::string bad = dir.file("missing/folder/m.mp4");
  const CliRun run = cardio4d("movie " + kPhantom + " --out " + bad + " --size 64x64", dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("movie " + bad + ": cannot create the file"), std::string::npos)
      << run.err;
}

TEST(MovieProbe, RefusesAFileThatIsNoMovie) {
  TempDir dir("movie");
  const std::string junk = dir.file("junk.mp4");
  std::ofstream(junk) << "not a movie";
  EXPECT_THROW(
      {
        try {
          MovieProbe::read(junk);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find(junk), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
}

}  // namespace
}  // namespace cardio
