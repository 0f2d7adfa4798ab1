// The workstation window under Xvfb, driven by `view --script` and read back through
// `--state-json`: a click in the axial view moves the coronal and sagittal planes to the clicked
// point (computed here from the click and the axial plane's geometry), dragging the sagittal
// crosshair line a quarter turn tilts the sagittal plane by 90 degrees ('r' resets it), a
// right-drag widens the window and raises the level by the stated amounts, a double click
// maximises and restores, 1x3 and single place the views, the wheel scrolls by the voxel
// spacing, and a bad script is refused with its line number.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/mpr/WindowLevel.h"
#include "support/CliRun.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

using nlohmann::json;

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// An 800x600 2x2 window: the status line takes 20 px at the bottom; above it axial
// (0, 0)-(400, 290), coronal to its right, sagittal below, 3D bottom right. The script starts by
// pausing the cine (SOFTRC then redraws the 3D view only when the camera moves: fast frames).
json runScript(const std::string& script, const TempDir& dir, const std::string& layout = "2x2",
               const std::string& options = "--mapper softrc") {
  std::ofstream(dir.file("script.txt")) << "key space\n" << script;
  const CliRun run = cardio4d("view 'phantom:size=48,phases=4' --size 800x600 " + options +
                                  " --layout " + layout + " --script '" + dir.file("script.txt") +
                                  "' --state-json '" + dir.file("state.json") + "'",
                              dir);
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err.find("headless"), std::string::npos) << run.err;
  return json::parse(slurp(dir.file("state.json")));
}

const json& viewOf(const json& state, const std::string& name) {
  for (const json& v : state["views"])
    if (v["name"] == name) return v;
  throw std::runtime_error("no view " + name);
}

double dot(const json& a, const json& b) {
  return a[0].get<double>() * b[0].get<double>() + a[1].get<double>() * b[1].get<double>() +
         a[2].get<double>() * b[2].get<double>();
}

// Signed distance of `point` from a plane of the state.
double offPlane(const json& plane, const json& point) {
  const json& c = plane["centre"];
  const json d = {point[0].get<double>() - c[0].get<double>(),
                  point[1].get<double>() - c[1].get<double>(),
                  point[2].get<double>() - c[2].get<double>()};
  return dot(d, plane["normal"]);
}

WindowLevel shippedCardiacCta() {
  return WindowLevel::fromJson(
      slurp(std::string(CARDIO4D_SOURCE_DIR) + "/data/presets/window-level/cardiac-cta.json"));
}

TEST(ViewWorkstation, AClickInTheAxialViewMovesTheOtherPlanesToThatPoint) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const json state = runScript("click 150 100\n", dir);
  const json& axial = viewOf(state, "axial");
  ASSERT_EQ(axial["rect"], json({0, 0, 400, 290}));
  const json& plane = axial["plane"];
  EXPECT_EQ(plane["right"], json({1, 0, 0}));  // radiological: the patient's left on the right
  EXPECT_EQ(plane["up"], json({0, -1, 0}));    // anterior up
  // The click is 50 px left of and 45 px above the view's centre (200, 145): 50 px towards the
  // patient's right (-x) and 45 px anterior (-y), in mm at the image's spacing per screen pixel.
  const double mmPerPixel = plane["spacing"].get<double>() * plane["width"].get<double>() / 400;
  const json& c = plane["centre"];
  const json expected = {c[0].get<double>() - 50 * mmPerPixel, c[1].get<double>() - 45 * mmPerPixel,
                         c[2].get<double>()};
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(state["crosshair"][a], expected[a], 1e-9) << a;
  EXPECT_NEAR(offPlane(viewOf(state, "coronal")["plane"], expected), 0, 1e-9);
  EXPECT_NEAR(offPlane(viewOf(state, "sagittal")["plane"], expected), 0, 1e-9);
  EXPECT_NEAR(offPlane(plane, expected), 0, 1e-9);  // the axial plane itself stays
  // The probe read the clicked point, inside the phantom.
  EXPECT_EQ(state["probe"]["view"], "axial");
  EXPECT_TRUE(state["probe"]["inside"].get<bool>());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(state["probe"]["world"][a], expected[a], 1e-9) << a;
}

TEST(ViewWorkstation, DraggingTheSagittalLineAQuarterTurnTiltsTheSagittalPlane) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  // The sagittal plane's line in the axial view is vertical through the crosshair at the view's
  // centre (200, 145); from 90 px above it to 90 px right of it is a quarter turn clockwise.
  const json state = runScript("drag 200 55 290 145 left 12\n", dir);
  const json& n = viewOf(state, "sagittal")["plane"]["normal"];
  // The sagittal normal +L turned -90 degrees about the axial normal -S: +P.
  EXPECT_NEAR(n[0].get<double>(), 0, 1e-9);
  EXPECT_NEAR(n[1].get<double>(), 1, 1e-9);
  EXPECT_NEAR(n[2].get<double>(), 0, 1e-9);
  EXPECT_NEAR(dot(viewOf(state, "coronal")["plane"]["normal"], n), 0, 1e-9);
  EXPECT_EQ(viewOf(state, "axial")["plane"]["normal"], json({0, 0, -1}));
  // 'r' puts the planes back on the axes.
  TempDir other;
  const json reset = runScript("drag 200 55 290 145 left 12\nkey r\n", other);
  EXPECT_EQ(viewOf(reset, "sagittal")["plane"]["normal"], json({1, 0, 0}));
  EXPECT_EQ(reset["rotation"], json({1, 0, 0, 0, 1, 0, 0, 0, 1}));
}

TEST(ViewWorkstation, ARightDragWidensTheWindowAndRaisesTheLevel) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const WindowLevel start = shippedCardiacCta();
  // 100 px right and 50 px up at 4 HU per pixel (docs/WORKSTATION.md).
  const json state = runScript("drag 200 150 300 100 right 5\n", dir);
  EXPECT_DOUBLE_EQ(state["window"].get<double>(), start.window + 400);
  EXPECT_DOUBLE_EQ(state["level"].get<double>(), start.level + 200);
  // Left and down: narrower and lower.
  TempDir other;
  const json back = runScript("drag 200 150 150 200 right 5\n", other);
  EXPECT_DOUBLE_EQ(back["window"].get<double>(), start.window - 200);
  EXPECT_DOUBLE_EQ(back["level"].get<double>(), start.level - 200);
}

TEST(ViewWorkstation, ADoubleClickMaximisesAViewAndASecondRestoresIt) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const json state = runScript("double-click 600 150\n", dir);
  EXPECT_EQ(state["maximised"], "coronal");
  EXPECT_EQ(viewOf(state, "coronal")["rect"], json({0, 0, 800, 580}));
  EXPECT_EQ(viewOf(state, "axial")["rect"], json({0, 0, 0, 0}));
  TempDir again;
  const json restored = runScript("double-click 600 450\nwait 500\ndouble-click 400 300\n", again);
  EXPECT_EQ(restored["maximised"], "");
  EXPECT_EQ(viewOf(restored, "coronal")["rect"], json({400, 0, 800, 290}));
}

TEST(ViewWorkstation, OneByThreePutsTheMprViewsInAColumnAndSingleShowsThe3dViewAlone) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  // 580 px above the status line: three squares of 193 px, the last one down to the line.
  const json column = runScript("", dir, "1x3");
  EXPECT_EQ(column["layout"], "1x3");
  EXPECT_EQ(viewOf(column, "axial")["rect"], json({0, 0, 193, 193}));
  EXPECT_EQ(viewOf(column, "coronal")["rect"], json({0, 193, 193, 386}));
  EXPECT_EQ(viewOf(column, "sagittal")["rect"], json({0, 386, 193, 580}));
  TempDir other;
  const json single = runScript("", other, "single");
  for (const char* name : {"axial", "coronal", "sagittal"})
    EXPECT_EQ(viewOf(single, name)["rect"], json({0, 0, 0, 0})) << name;
}

TEST(ViewWorkstation, TheWheelScrollsTheSliceByTheVoxelSpacing) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const json state = runScript("scroll 200 150 3\nmove 600 150\nkey pagedown\n", dir);
  const double step = state["slice_step_mm"].get<double>();
  ASSERT_GT(step, 0);
  const json& axial = viewOf(state, "axial")["plane"];
  const json& coronal = viewOf(state, "coronal")["plane"];
  // Three steps towards the viewer of the axial view (-S), one away from the coronal viewer
  // (PageDown, the coronal normal +A): from the volume's centre, where the crosshair starts.
  TempDir still;
  const json start = runScript("", still);
  const json& c0 = start["crosshair"];
  EXPECT_NEAR(state["crosshair"][2].get<double>(), c0[2].get<double>() - 3 * step, 1e-9);
  EXPECT_NEAR(state["crosshair"][1].get<double>(), c0[1].get<double>() + step, 1e-9);
  EXPECT_NEAR(offPlane(axial, state["crosshair"]), 0, 1e-9);
  EXPECT_NEAR(offPlane(coronal, state["crosshair"]), 0, 1e-9);
}

// The phantom's 4 phases sit at 0, 25, 50 and 75 % of R-R.
std::size_t nearestPhase(double fraction) {
  return static_cast<std::size_t>(std::lround(fraction * 4)) % 4;
}

TEST(ViewWorkstation, TheCinePlaysTimeWhileThePlanesStayPut) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const json start = runScript("", dir);  // paused at once
  TempDir playing;
  // Unpaused (the second space) for 0.3 s, then paused: the heart moved on (the time may have
  // wrapped past R), the planes did not.
  const json later = runScript("key space\nwait 300\nkey space\n", playing);
  EXPECT_NE(later["cardiac_time"].get<double>(), start["cardiac_time"].get<double>());
  EXPECT_TRUE(later["temporal_interpolation"].get<bool>());
  for (const char* name : {"axial", "coronal", "sagittal"}) {
    EXPECT_EQ(viewOf(later, name)["plane"], viewOf(start, name)["plane"]) << name;
    EXPECT_EQ(viewOf(later, name)["phase"], nearestPhase(later["cardiac_time"])) << name;
  }
  // Paused, Right steps to the next phase: its own R-R position, shown by every view.
  TempDir stepped;
  const json next = runScript("key right\nkey right\n", stepped);
  const double t = next["cardiac_time"].get<double>();
  EXPECT_NEAR(t * 4, std::round(t * 4), 1e-9) << t;
  for (const char* name : {"axial", "coronal", "sagittal"})
    EXPECT_EQ(viewOf(next, name)["phase"], nearestPhase(t)) << name;
}

TEST(ViewWorkstation, HwrcPlaysAtTheGivenRenderScaleAndPausedAtFullResolution) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  // Playing when the window closes (the script's second space resumes the cine): 0.5.
  TempDir playing;
  const json scaled =
      runScript("key space\nwait 200\n", playing, "2x2", "--mapper hwrc --render-scale 0.5");
  EXPECT_DOUBLE_EQ(scaled["render_scale"].get<double>(), 0.5);
  // Paused: full resolution, whatever the option.
  TempDir paused;
  const json full = runScript("wait 200\n", paused, "2x2", "--mapper hwrc --render-scale 0.5");
  EXPECT_DOUBLE_EQ(full["render_scale"].get<double>(), 1.0);
}

TEST(ViewWorkstation, ABadScriptIsRefusedWithItsLineNumber) {
  TempDir dir;
  std::ofstream(dir.file("bad.txt")) << "# demo\nclick 10 10\ndrag 1 2 3\n";
  const CliRun run = cardio4d("view --script '" + dir.file("bad.txt") + "'", dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find(dir.file("bad.txt") +
                         ":3: 'drag' expects X0 Y0 X1 Y1 [left|right|middle] [STEPS]"),
            std::string::npos)
      << run.err;
  const CliRun layout = cardio4d("view --layout 3x3", dir);
  EXPECT_EQ(layout.status, 2);
  EXPECT_NE(layout.err.find("unknown --layout '3x3' (known: 2x2, 1x3, single)"), std::string::npos)
      << layout.err;
  for (const char* bad : {"0", "1.5", "fast"}) {
    const CliRun scale = cardio4d(std::string("view --render-scale ") + bad, dir);
    EXPECT_EQ(scale.status, 2) << bad;
    EXPECT_NE(scale.err.find("option --render-scale expects"), std::string::npos) << scale.err;
  }
}

}  // namespace
}  // namespace cardio
