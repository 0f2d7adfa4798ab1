// The viewer's export panel driven through `view --script` (Xvfb): clicks on the panel's
// controls export an MP4 of the 3D view, which decodes (io/export/MovieProbe) to the frames, size
// and rate the panel's settings give, each frame the picture `cardio4d movie` renders for that
// frame's cardiac time. The clicks are at the panel's controls on a 1000 x 800 window with the
// 2x2 layout: the "export" panel opens collapsed 152 px below the 3D view's top-left corner
// (gui/ViewerWindow), below the other five; its arrow, then its rows (ImGui's default font) at
// the positions below, read off a screenshot of that window. SOFTRC with the cine paused raycasts
// only when something changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/ImageError.h"
#include "io/export/ImageFile.h"
#include "io/export/MovieProbe.h"
#include "support/CliRun.h"

namespace cardio {
namespace {

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// R-R 0.4 s: half a cycle at the panel's 25 fps is round(0.5 x 0.4 x 25) = 5 frames.
const std::string kInput = "'phantom:size=48,phases=4,hr=150'";
constexpr int kWidth = 1000, kHeight = 800;

TEST(ViewExport, ThePanelExportsAnMp4OfThe3dView) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir("view-export");
  // Pause; expand the panel; "R-R cycles" minus three times (2.0 -> 0.5); "Export movie"; wait
  // for the 5 frames. The cursor rests on the arrow before the first click, so that ImGui (which
  // sees a position one frame late) takes it, not the 3D view below.
  const std::string minus = "click 708 668\nwait 100\n";
  std::ofstream(dir.file("script.txt"))
      << "key space\nwait 200\nmove 522 552\nwait 100\nclick 522 552\nwait 300\nmove 708 668\n"
      << "wait 100\n"
      << minus << minus << minus << "wait 200\nclick 760 760\nwait 3000\n";
  const CliRun view =
      cardio4dIn(dir, "view " + kInput + " --mapper softrc --size " + std::to_string(kWidth) + "x" +
                          std::to_string(kHeight) + " --script script.txt");
  ASSERT_EQ(view.status, 0) << view.err;
  const std::string mp4 = dir.file("cardio4d-movie.mp4");
  const MovieProbe probe = MovieProbe::read(mp4);
  EXPECT_EQ(probe.frames, 5);
  // The 3D view: the bottom-right quarter of the views, which share the height above the
  // 20-pixel status strip.
  EXPECT_EQ(probe.width, kWidth / 2);
  EXPECT_EQ(probe.height, (kHeight - 20) / 2);
  EXPECT_NEAR(probe.fps, 25.0, 1e-9);
  EXPECT_NEAR(probe.durationS, 0.2, 1e-6);
  // The same movie from the command, at the view's size. SOFTRC shows the nearer of the 4
  // phases: frames 0-4 at cardiac times 0, 0.1, ..., 0.4 show phases 0, 0, 1, 1, 2. The window's
  // 3D view adds the MPR planes' outlines (a mean of 3.3-3.5 steps against the command's frame
  // of the same phase, measured; 4.3-7.0 against another phase's): each frame must be nearest
  // to the command's frames of its own phase, by at least half a step, and within 5 steps.
  const CliRun cli = cardio4dIn(dir, "movie " + kInput + " --mapper softrc --cycles 0.5 --size " +
                                         std::to_string(probe.width) + "x" +
                                         std::to_string(probe.height) + " --out cli.mp4");
  ASSERT_EQ(cli.status, 0) << cli.err;
  const int phaseOf[5] = {0, 0, 1, 1, 2};
  std::vector<RgbaImage> reference;
  for (int j = 0; j < 5; ++j) reference.push_back(MovieProbe::frame(dir.file("cli.mp4"), j));
  for (int k = 0; k < 5; ++k) {
    const RgbaImage frame = MovieProbe::frame(mp4, k);
    double own = 1e9, other = 1e9;
    for (int j = 0; j < 5; ++j) {
      double& nearest = phaseOf[j] == phaseOf[k] ? own : other;
      nearest = std::min(nearest, ImageError::whole(frame, reference[j]).meanAbs);
    }
    EXPECT_LT(own, 5.0) << k;
    EXPECT_LT(own + 0.5, other) << k << ": " << own << " against " << other;
  }
}

// The 3D view as a PNG (what is shown) and, with the panel's EXR box, as linear float: the same
// picture, the EXR within an 8-bit step of the PNG but not rounded to 8 bits. HWRC, whose own
// target is float (SOFTRC's view is an 8-bit texture).
TEST(ViewExport, TheThreeDViewAsPngAndAsFloatExr) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir("view-exr");
  std::ofstream(dir.file("script.txt"))
      << "key space\nwait 200\nmove 522 552\nwait 100\nclick 522 552\nwait 300\n"
      << "move 805 601\nwait 100\nclick 805 601\nwait 300\n"  // Screenshot (PNG)
      << "move 724 601\nwait 100\nclick 724 601\nwait 100\n"  // EXR
      << "click 805 601\nwait 300\n";                         // Screenshot (EXR)
  const CliRun view =
      cardio4dIn(dir, "view " + kInput + " --mapper hwrc --size " + std::to_string(kWidth) + "x" +
                          std::to_string(kHeight) + " --script script.txt");
  ASSERT_EQ(view.status, 0) << view.err;
  const RgbaImage png = readImage(dir.file("cardio4d-screenshot.png"));
  const RgbaImage exr = readImage(dir.file("cardio4d-screenshot.exr"));
  ASSERT_EQ(png.width(), kWidth / 2);
  ASSERT_EQ(png.height(), (kHeight - 20) / 2);
  ASSERT_TRUE(exr.sameSize(png));
  std::size_t far = 0, between = 0, lit = 0;
  for (std::size_t p = 0; p < png.pixelCount(); ++p)
    for (int ch = 0; ch < 3; ++ch) {
      const double e = 255 * exr.rgba()[4 * p + ch], g = 255 * png.rgba()[4 * p + ch];
      if (std::abs(e - g) > 1.0) ++far;
      if (e > 1.0) ++lit;
      if (std::abs(e - std::round(e)) > 0.01) ++between;
    }
  EXPECT_LT(far, png.pixelCount() / 100);  // the same picture...
  EXPECT_GT(lit, png.pixelCount());        // ...with the heart and background in it...
  EXPECT_GT(between, lit / 2);             // ...in float, not 8-bit steps
}

}  // namespace
}  // namespace cardio
