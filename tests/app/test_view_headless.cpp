// `cardio4d view` end to end through the binary: headless PNGs, the real window driven for a
// few frames, and the errors. Rendering needs an X display (ctest runs under xvfb-run).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kPhantom = "'phantom:size=64,phases=4'";

struct ViewRun {
  int status;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

ViewRun view(const std::string& args, const std::string& env = "") {
  // ctest runs each test in its own process, several at once: one folder per process.
  const fs::path dir =
      fs::temp_directory_path() / ("cardio4d-view-run-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Its own XDG state folder too: the window keeps its workspaces there, not in the user's.
  const std::string command = "XDG_STATE_HOME='" + (dir / "state").string() + "' " + env + " " +
                              CARDIO4D_BINARY + " view " + args + " >" + (dir / "out").string() +
                              " 2>" + (dir / "err").string();
  const int raw = std::system(command.c_str());
  ViewRun run{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir / "out"), slurp(dir / "err")};
  fs::remove_all(dir);
  return run;
}

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// Width and height from a PNG's IHDR chunk, or {0, 0} when the file is not a PNG.
std::pair<int, int> pngSize(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      bytes.compare(12, 4, "IHDR") != 0)
    return {0, 0};
  auto be32 = [&](std::size_t at) {
    int v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(ViewCommand, HeadlessWritesOnePngPerPhaseWithTheHeartInIt) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  const fs::path out =
      fs::temp_directory_path() / ("cardio4d-view-headless-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const ViewRun run =
      view(kPhantom + " --headless --out " + out.string() + " --frames 3 --size 160x160");
  ASSERT_EQ(run.status, 0) << run.err;
  std::string previous;
  for (const char* name : {"phase_00.png", "phase_01.png", "phase_02.png"}) {
    const fs::path png = out / name;
    EXPECT_NE(run.out.find(png.string()), std::string::npos) << run.out;
    const std::string bytes = slurp(png);
    EXPECT_EQ(pngSize(bytes), std::make_pair(160, 160)) << png;
    // The background alone (a vertical gradient) compresses to about 0.5 KB; the heart's
    // detail takes several times that.
    EXPECT_GT(bytes.size(), 6000u) << png;
    // The heart beats: no two phases give the same image.
    EXPECT_NE(bytes, previous) << png;
    previous = bytes;
  }
  EXPECT_FALSE(fs::exists(out / "phase_03.png"));
  fs::remove_all(out);
}

// SOFTRC, the CPU raycaster, draws the same heart (unshaded) through the same scene.
TEST(ViewCommand, HeadlessSoftrcWritesPngsWithTheHeartInThem) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  const fs::path out =
      fs::temp_directory_path() / ("cardio4d-view-softrc-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const ViewRun run = view(kPhantom + " --headless --mapper softrc --out " + out.string() +
                           " --frames 2 --size 128x128");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err.find("using softrc"), std::string::npos) << run.err;
  for (const char* name : {"phase_00.png", "phase_02.png"}) {
    const std::string bytes = slurp(out / name);
    EXPECT_EQ(pngSize(bytes), std::make_pair(128, 128)) << name;
    // The background alone compresses to about 0.5 KB (see above).
    EXPECT_GT(bytes.size(), 4000u) << name;
  }
  fs::remove_all(out);
}

// Mesa (Xvfb's GL) can be told to offer only GL 3.2 / GLSL 1.50, too old for HWRC: the view
// says so and renders exactly what --mapper softrc renders.
TEST(ViewCommand, WhereHwrcCannotRunItFallsBackToSoftrc) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  const fs::path out =
      fs::temp_directory_path() / ("cardio4d-view-fallback-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string args = kPhantom + " --headless --frames 1 --size 96x96 --out ";
  const ViewRun fallback = view(args + (out / "fallback").string(),
                                "MESA_GL_VERSION_OVERRIDE=3.2 MESA_GLSL_VERSION_OVERRIDE=150");
  ASSERT_EQ(fallback.status, 0) << fallback.err;
  EXPECT_NE(fallback.err.find("view: hwrc needs OpenGL 3.3"), std::string::npos) << fallback.err;
  EXPECT_NE(fallback.err.find("(this GL is 3.2): using softrc"), std::string::npos) << fallback.err;
  const ViewRun softrc = view(args + (out / "softrc").string() + " --mapper softrc");
  ASSERT_EQ(softrc.status, 0) << softrc.err;
  const std::string png = slurp(out / "fallback" / "phase_00.png");
  EXPECT_EQ(pngSize(png), std::make_pair(96, 96));
  EXPECT_EQ(png, slurp(out / "softrc" / "phase_00.png"));
  fs::remove_all(out);
}

// Every mapper, our HWRC included, draws the heart in the real window: the window reports how
// many pixels of the heart box's screen rectangle its last frame changed from the background.
// Catches a window that runs its frames but shows nothing (a mapper error, a camera off the heart).
TEST(ViewCommand, WindowRunsWithEveryMapper) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  for (const char* mapper : {"hwrc", "vtk-gpu", "softrc"}) {
    const ViewRun run =
        view(kPhantom + " --mapper " + mapper + " --exit-after-frames 3 --size 160x120");
    EXPECT_EQ(run.status, 0) << mapper << ": " << run.err;
    EXPECT_EQ(run.err.find("headless"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("using softrc"), std::string::npos) << mapper << ": " << run.err;
    long drawn = -1, total = -1;
    const std::string key = "view: the last frame drew ";
    const auto at = run.out.find(key);
    ASSERT_NE(at, std::string::npos) << mapper << ": " << run.out;
    std::istringstream line(run.out.substr(at + key.size()));
    std::string of, the;
    line >> drawn >> of >> the >> total;
    ASSERT_GT(total, 100) << mapper << ": the heart's footprint is too small to judge: " << run.out;
    EXPECT_GT(drawn, total / 4) << mapper << ": " << run.out;  // measured ~70 %; blank: 0
    std::cout << mapper << ": " << drawn << " of " << total << " footprint pixels drawn\n";
  }
}

TEST(ViewCommand, UnknownMapperExitsTwoNamingIt) {
  const ViewRun run = view("--mapper nonsense --headless");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("unknown mapper 'nonsense' (known: hwrc, vtk-gpu, softrc)"),
            std::string::npos)
      << run.err;
}

TEST(ViewCommand, WindowRunsForSomeFramesAndExits) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  const ViewRun run = view(kPhantom + " --exit-after-frames 5 --size 320x240");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err.find("headless"), std::string::npos) << run.err;
}

TEST(ViewCommand, QuadBufferStereoFallsBackToMonoWithAMessage) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  const ViewRun run = view(kPhantom + " --stereo quad --exit-after-frames 2 --size 320x240");
  EXPECT_EQ(run.status, 0) << run.err;
  // Xvfb has no stereo visual; a display with one opens it silently.
  if (!run.err.empty()) {
    EXPECT_NE(run.err.find("quad-buffer stereo is not available"), std::string::npos) << run.err;
  }
}

TEST(ViewCommand, BadInputExitsTwoNamingIt) {
  const ViewRun run = view("/no/such/series.mhd --headless");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("/no/such/series.mhd"), std::string::npos) << run.err;
  const ViewRun phantom = view("'phantom:phases=-3' --headless");
  EXPECT_EQ(phantom.status, 2);
  EXPECT_NE(phantom.err.find("phases"), std::string::npos) << phantom.err;
}

TEST(ViewCommand, StereoModesDrawBothEyesOfTheHeartInTheWindow) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  for (const char* mode : {"anaglyph", "side-by-side", "interlaced"}) {
    const ViewRun run =
        view(kPhantom + " --stereo " + mode + " --exit-after-frames 2 --size 320x240");
    EXPECT_EQ(run.status, 0) << mode << ": " << run.err;
    // "view: the last frame drew K of the M pixels in the heart's footprint", K > 0.
    const auto at = run.out.find("the last frame drew ");
    ASSERT_NE(at, std::string::npos) << mode << ": " << run.out;
    EXPECT_GT(std::stoi(run.out.substr(at + 20)), 0) << mode << ": " << run.out;
  }
  const ViewRun unknown = view("--stereo holographic");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("unknown --stereo mode 'holographic'"), std::string::npos);
  const auto out = std::filesystem::temp_directory_path() / "cardio4d-view-stereo-test";
  const ViewRun headless = view(
      kPhantom + " --stereo anaglyph --headless --frames 1 --size 32x32 --out " + out.string());
  std::filesystem::remove_all(out);
  EXPECT_NE(headless.err.find("stereo anaglyph needs the window"), std::string::npos)
      << headless.err;
}

TEST(ViewCommand, BadOptionsExitTwo) {
  EXPECT_EQ(view("--size 100 --headless").status, 2);
  EXPECT_EQ(view("--frames 0 --headless").status, 2);
  EXPECT_EQ(view("--exit-after-frames x").status, 2);
  EXPECT_EQ(view("phantom: phantom: --headless").status, 2);
}

TEST(ViewCommand, WithoutAnyDisplayItSaysToUseXvfb) {
  const ViewRun run = view("'phantom:size=32,phases=2'", "env -u DISPLAY");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(
      run.err.find("no display: run under xvfb-run, e.g. xvfb-run -a cardio4d view --headless"),
      std::string::npos)
      << run.err;
}

}  // namespace
