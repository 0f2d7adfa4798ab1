// The workstation's measurements and workspace end to end (Xvfb): measurements made by --script
// in the axial view (a distance dragged; an angle, a polygon and a point clicked) land on the
// world points that the view's documented pixel mapping gives for the script's coordinates, are
// saved in the study's workspace under the test's XDG_STATE_HOME and come back bit-exactly when
// the window is reopened with --workspace; ROI statistics follow the phase shown; a truncated
// workspace is reported and copied aside byte-identical before anything is saved over it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/phantom/HeartPhantom.h"
#include "core/mpr/Reslicer.h"
#include "core/analysis/RoiStatistics.h"
#include "io/export/WorkspaceFile.h"
#include "support/CliRun.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;
constexpr const char* kStudy = "phantom:size=48,phases=2";
// SOFTRC redraws the 3D view only when something changed: with the cine paused the scripted
// frames cost little on llvmpipe (HWRC draws every frame).
constexpr const char* kWindow = " --size 800x600 --mapper softrc";

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// World position of window pixel (sx, sy) in view `v` of a --state-json dump: the view's image
// spans its rectangle, pixel centres at (i + 0.5) / width of it, row 0 at the bottom
// (core/mpr/ReslicePlane.h), independent of MprView's code.
Vec3 worldAt(const nlohmann::json& v, double sx, double sy) {
  const auto rect = v["rect"].get<std::vector<double>>();
  const auto& p = v["plane"];
  const int w = p["width"], h = p["height"];
  const double s = p["spacing"];
  const double x = (sx - rect[0]) / (rect[2] - rect[0]) * w - 0.5;
  const double y = (rect[3] - sy) / (rect[3] - rect[1]) * h - 0.5;
  Vec3 world{};
  for (int a = 0; a < 3; ++a)
    world[a] = p["centre"][a].get<double>() +
               (x - (w - 1) / 2.0) * s * p["right"][a].get<double>() +
               (y - (h - 1) / 2.0) * s * p["up"][a].get<double>();
  return world;
}

std::string distanceLine(const std::string& out) {
  const std::size_t at = out.find("measurement: #1 distance ");
  return at == std::string::npos ? "" : out.substr(at, out.find('\n', at) - at);
}

TEST(ViewMeasurements, MeasurementsMadeByScriptComeBackAfterReopening) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (xvfb-run)";
  TempDir dir("measure");
  // A distance, an angle (three clicks), a polygon (four vertices, closed on the first) and a
  // point, all in the axial view (0..400 x 0..300).
  write(dir.file("distance.txt"),
        "wait 200\nkey space\nkey d\ndrag 200 200 350 260\n"
        "key a\nclick 100 100\nclick 150 100\nclick 150 150\n"
        "key p\nclick 60 160\nclick 120 160\nclick 120 220\nclick 60 220\nclick 60 160\n"
        "key t\nclick 300 80\nwait 600\n");
  const CliRun made =
      cardio4d(std::string("view ") + kStudy + kWindow + " --script '" + dir.file("distance.txt") +
                   "' --state-json '" + dir.file("state.json") + "'",
               dir);
  ASSERT_EQ(made.status, 0) << made.err;
  // The study's own workspace, under this test's XDG_STATE_HOME (CliRun).
  const fs::path file = WorkspaceFile::defaultPath(kStudy).filename();
  const fs::path saved = dir.path() / "state" / "cardio4d" / "workspaces" / file;
  ASSERT_TRUE(fs::exists(saved)) << made.out << made.err;
  const Workspace ws = WorkspaceFile::load(saved);
  ASSERT_EQ(ws.measurements.size(), 4u);
  const Measurement& m = ws.measurements[0];
  EXPECT_EQ(m.kind, MeasurementKind::Distance);
  EXPECT_EQ(m.view, "axial");
  EXPECT_FALSE(m.phase);  // all phases is the default choice
  std::ifstream stateIn(dir.file("state.json"));
  const nlohmann::json state = nlohmann::json::parse(stateIn);
  const nlohmann::json& axial = state["views"][0];
  ASSERT_EQ(axial["name"], "axial");
  const Vec3 a = worldAt(axial, 200, 200), b = worldAt(axial, 350, 260);
  // Within the rounding of ImGui's float screen coordinates (1e-4 mm at 0.67 mm a pixel).
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(m.points[0][c], a[c], 1e-4);
    EXPECT_NEAR(m.points[1][c], b[c], 1e-4);
  }
  // The others against the same mapping: a right angle, a square of 60 pixels, the point.
  const Measurement& angle = ws.measurements[1];
  ASSERT_EQ(angle.kind, MeasurementKind::Angle);
  EXPECT_NEAR(angleDegrees(angle), 90, 1e-4);
  EXPECT_NEAR(angle.points[1][0], worldAt(axial, 150, 100)[0], 1e-4);
  const Measurement& square = ws.measurements[2];
  ASSERT_EQ(square.kind, MeasurementKind::Polygon);
  ASSERT_EQ(square.points.size(), 4u);
  const double side = worldAt(axial, 120, 160)[0] - worldAt(axial, 60, 160)[0];
  EXPECT_NEAR(roiAreaMm2(square), side * side, 1e-3);
  const Measurement& point = ws.measurements[3];
  ASSERT_EQ(point.kind, MeasurementKind::Point);
  EXPECT_EQ(point.text, "note");
  EXPECT_NEAR(point.points[0][1], worldAt(axial, 300, 80)[1], 1e-4);
  const std::string line = distanceLine(made.out);
  ASSERT_FALSE(line.empty()) << made.out;
  const double listed = std::stod(line.substr(std::string("measurement: #1 distance ").size()));
  EXPECT_NEAR(listed, distanceMm(m), 1e-5 * listed);  // printed to 6 digits
  EXPECT_NEAR(listed, std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]), 1e-3);

  // Reopened from a copy through --workspace: listed with the same value, saved back unchanged.
  const fs::path copy = dir.path() / "copy.json";
  fs::copy_file(saved, copy);
  const CliRun reopened = cardio4d(std::string("view ") + kStudy + kWindow +
                                       " --exit-after-frames 3 --workspace '" + copy.string() + "'",
                                   dir);
  ASSERT_EQ(reopened.status, 0) << reopened.err;
  EXPECT_NE(reopened.out.find("workspace: restored " + copy.string() + " (4 measurements)"),
            std::string::npos)
      << reopened.out;
  EXPECT_EQ(distanceLine(reopened.out), distanceLine(made.out));
  EXPECT_EQ(WorkspaceFile::load(copy).measurements, ws.measurements);  // bit-exact
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

ReslicePlane planeOf(const nlohmann::json& view) {
  const auto& p = view["plane"];
  return ReslicePlane(p["centre"].get<Vec3>(), p["right"].get<Vec3>(), p["up"].get<Vec3>(),
                      p["spacing"], p["spacing"], p["width"], p["height"]);
}

// The ROI statistics the window listed on closing, and how many pixels they took.
struct Listed {
  double mean = 0, sd = 0;
  std::size_t pixels = 0;
};

Listed listedRoi(const std::string& out) {
  Listed l;
  // The panel's line on closing: "measurement: #1 ellipse area ... mean M sd S ...".
  const std::size_t at = out.find(" mean ", out.find("measurement: #"));
  EXPECT_NE(at, std::string::npos) << out;
  if (at == std::string::npos) return l;
  std::sscanf(out.c_str() + at, " mean %lf sd %lf min %*f max %*f HU over %zu pixels", &l.mean,
              &l.sd, &l.pixels);
  return l;
}

TEST(ViewMeasurements, RoiStatisticsFollowThePhaseShown) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (xvfb-run)";
  TempDir dir("measure");
  // Pause the cine, draw an all-phases ellipse in the axial view; reopen, step to the next phase.
  write(dir.file("draw.txt"), "wait 200\nkey space\nkey e\ndrag 200 150 240 175\nwait 300\n");
  write(dir.file("step.txt"), "wait 200\nkey right\nwait 300\n");
  const std::string view = std::string("view ") + kStudy + kWindow + " --workspace '" +
                           dir.file("ws.json") + "' --state-json '" + dir.file("state.json") +
                           "' --script '";
  const PhaseSeries series = HeartPhantom(PhantomOptions::parse(kStudy)).generate();
  std::vector<Listed> seen;
  for (const char* script : {"draw.txt", "step.txt"}) {
    const CliRun run = cardio4d(view + dir.file(script) + "'", dir);
    ASSERT_EQ(run.status, 0) << run.err;
    // Recomputed here from the phantom at the cardiac time the window was paused at, on the
    // axial plane it showed.
    const Workspace ws = WorkspaceFile::load(dir.file("ws.json"));
    ASSERT_EQ(ws.measurements.size(), 1u);
    ASSERT_FALSE(ws.playing);
    const ReslicePlane plane = planeOf(readJson(dir.file("state.json"))["views"][0]);
    const RoiStatistics expected =
        roiStatistics(ws.measurements[0], plane, Reslicer().reslice(series, ws.cardiacTime, plane));
    const Listed listed = listedRoi(run.out);
    EXPECT_EQ(listed.pixels, expected.pixels);
    EXPECT_NEAR(listed.mean, expected.meanHu, 1e-5 * std::abs(expected.meanHu));  // 6 digits
    EXPECT_NEAR(listed.sd, expected.sdHu, 1e-5 * expected.sdHu);
    seen.push_back(listed);
  }
  EXPECT_EQ(seen[0].pixels, seen[1].pixels);              // the same ROI...
  EXPECT_GT(std::abs(seen[0].mean - seen[1].mean), 5.0);  // ...over a heart that has moved
}

TEST(ViewMeasurements, ATruncatedWorkspaceIsReportedAndCopiedAsideUntouched) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (xvfb-run)";
  TempDir dir("measure");
  Workspace ws;
  ws.study = kStudy;
  const std::string full = ws.toJson();
  const std::string cut = full.substr(0, full.size() / 2);
  const fs::path file = dir.path() / "broken.json";
  write(file, cut);
  const CliRun run = cardio4d(std::string("view ") + kStudy + kWindow +
                                  " --exit-after-frames 3 --workspace '" + file.string() + "'",
                              dir);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("workspace " + file.string() + ": not JSON"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("starting from defaults"), std::string::npos) << run.err;
  // The window saved its state over it only after copying it aside, byte for byte.
  std::vector<fs::path> aside;
  for (const auto& e : fs::directory_iterator(dir.path()))
    if (e.path().filename().string().rfind("broken.json.broken-", 0) == 0)
      aside.push_back(e.path());
  ASSERT_EQ(aside.size(), 1u);
  EXPECT_EQ(slurp(aside[0].string()), cut);
  EXPECT_NO_THROW(WorkspaceFile::load(file));
}

}  // namespace
}  // namespace cardio
