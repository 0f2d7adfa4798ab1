// The workstation's measurements and workspace end to end (Xvfb): measurements made by --script
// in the axial view (a distance dragged; an angle, a polygon and a point clicked) land on the
// world points that the view's documented pixel mapping gives for the script's coordinates, are
// saved in the study's workspace under the test's XDG_STATE_HOME and come back bit-exactly when
// the window is reopened with --workspace; ROI statistics follow the phase shown and are the
// numbers `report` prints, counted here from the voxels; a truncated workspace is reported and
// copied aside byte-identical before anything is saved over it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/phantom/HeartPhantom.h"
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

// A workspace of kStudy with the cine paused at cardiac time `time`, the crosshair (where the
// views' planes cross) at `crosshair` and the axial view as `axial` says: what the window opens
// on, whatever the speed of the machine.
Workspace pausedAt(double time, const Vec3& crosshair, const WorkspaceViewState& axial) {
  Workspace ws;
  ws.study = kStudy;
  ws.identity = StudyIdentity::of(HeartPhantom(PhantomOptions::parse(kStudy)).generate());
  ws.crosshair = crosshair;
  ws.views = {axial};
  ws.cardiacTime = time;
  ws.playing = false;
  return ws;
}

// The HU statistics an axial ellipse ROI must have on phase `phase`, counted here from the
// voxels: the voxel columns whose centres' projections onto the ROI's plane lie inside the
// ellipse, each at the ROI's height, linear between the two voxel planes around it (on a voxel
// plane: the voxel itself). Population SD.
struct Expected {
  std::size_t pixels = 0;
  double mean = 0, sd = 0, min = 1e9, max = -1e9;
};

Expected voxelsInside(const Measurement& roi, const Volume& v) {
  const VolumeGeometry& g = v.geometry();  // axis-aligned: centre = origin + index * spacing
  const Vec3& c = roi.points[0];
  const double ax = roi.points[1][0] - c[0], ay = roi.points[1][1] - c[1];
  const double bx = roi.points[2][0] - c[0], by = roi.points[2][1] - c[1];
  const double z = (c[2] - g.origin[2]) / g.spacing[2];
  const int k0 = static_cast<int>(std::floor(z));
  const double f = z - k0;
  std::vector<double> values;
  for (int j = 0; j < g.dimensions[1]; ++j)
    for (int i = 0; i < g.dimensions[0]; ++i) {
      const double x = g.origin[0] + i * g.spacing[0] - c[0];
      const double y = g.origin[1] + j * g.spacing[1] - c[1];
      const double u = (x * ax + y * ay) / (ax * ax + ay * ay);
      const double w = (x * bx + y * by) / (bx * bx + by * by);
      if (u * u + w * w > 1) continue;
      const double upper = f > 0 ? v.at(i, j, k0 + 1) : 0.0;
      values.push_back((1 - f) * v.at(i, j, k0) + f * upper);
    }
  Expected e;
  e.pixels = values.size();
  for (double x : values) {
    e.mean += x / values.size();
    e.min = std::min(e.min, x);
    e.max = std::max(e.max, x);
  }
  for (double x : values) e.sd += (x - e.mean) * (x - e.mean) / values.size();
  e.sd = std::sqrt(e.sd);
  return e;
}

// An ROI's statistics as printed (the panel's summary line, the report's cell): "mean M ± S
// HU, min A HU, max B HU, area X mm² (N pixels at phase K...".
struct Printed {
  std::string text;  // from "mean" to the closing parenthesis
  double mean = 0, sd = 0, min = 0, max = 0;
  std::size_t pixels = 0, phase = 0;
};

Printed printedAfter(const std::string& text, const std::string& marker) {
  Printed p;
  const std::size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker << " in\n" << text;
  if (at == std::string::npos) return p;
  const std::size_t start = text.find("mean ", at);
  p.text = text.substr(start, text.find(')', start) + 1 - start);
  EXPECT_EQ(
      std::sscanf(p.text.c_str(),
                  "mean %lf \xc2\xb1 %lf HU, min %lf HU, max %lf HU, area %*f mm\xc2\xb2 (%zu "
                  "pixels at phase %zu",
                  &p.mean, &p.sd, &p.min, &p.max, &p.pixels, &p.phase),
      6)
      << p.text;
  return p;
}

void expectNumbers(const Printed& p, const Expected& e, std::size_t phase) {
  EXPECT_EQ(p.phase, phase) << p.text;
  EXPECT_EQ(p.pixels, e.pixels) << p.text;
  ASSERT_GT(e.pixels, 10u);
  // Printed with one decimal: within half of it.
  EXPECT_NEAR(p.mean, e.mean, 0.05 + 1e-9) << p.text;
  EXPECT_NEAR(p.sd, e.sd, 0.05 + 1e-9) << p.text;
  EXPECT_NEAR(p.min, e.min, 0.05 + 1e-9) << p.text;
  EXPECT_NEAR(p.max, e.max, 0.05 + 1e-9) << p.text;
}

// The cine starts paused at phase 0 (a saved workspace, not a wall-clock wait: the phase a
// timed pause lands on depends on how fast the machine draws, which made this test flaky); an
// all-phases ellipse is drawn, the window reopened and stepped to phase 1.
TEST(ViewMeasurements, RoiStatisticsFollowThePhaseShown) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (xvfb-run)";
  TempDir dir("measure");
  const PhaseSeries series = HeartPhantom(PhantomOptions::parse(kStudy)).generate();
  const Vec3 onVoxelPlane = series.geometry().voxelToWorld({23.5, 23.5, 20});
  WorkspaceFile::save(dir.file("ws.json"), pausedAt(0, onVoxelPlane, {"axial", 0, "thin", 1}));
  write(dir.file("draw.txt"), "wait 200\nkey e\ndrag 200 150 240 175\nwait 300\n");
  write(dir.file("step.txt"), "wait 200\nkey right\nwait 300\n");
  const std::string view = std::string("view ") + kStudy + kWindow + " --workspace '" +
                           dir.file("ws.json") + "' --script '";
  std::vector<Printed> seen;
  for (const char* script : {"draw.txt", "step.txt"}) {
    const CliRun run = cardio4d(view + dir.file(script) + "'", dir);
    ASSERT_EQ(run.status, 0) << run.err;
    const Workspace ws = WorkspaceFile::load(dir.file("ws.json"));
    ASSERT_EQ(ws.measurements.size(), 1u);
    ASSERT_FALSE(ws.measurements[0].phase);  // all phases
    const std::size_t phase = seen.size();   // 0, then stepped to 1
    seen.push_back(printedAfter(run.out, "measurement: #1 ellipse "));
    expectNumbers(seen.back(), voxelsInside(ws.measurements[0], series.phase(phase).volume), phase);
  }
  EXPECT_EQ(seen[0].pixels, seen[1].pixels);              // the same ROI...
  EXPECT_GT(std::abs(seen[0].mean - seen[1].mean), 5.0);  // ...over a heart that has moved
}

// One ROI, one number: the axial view shows a 7 mm MIP slab, zoomed, between two phases (the
// cine paused at 30 % R-R, phases at 0 and 50 %); the panel still lists the thin-plane
// statistics of the nearest phase (1) on the voxel grid, and `report` prints the same text.
TEST(ViewMeasurements, ThePanelAndTheReportGiveOneRoiTheSameNumbers) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (xvfb-run)";
  TempDir dir("measure");
  const PhaseSeries series = HeartPhantom(PhantomOptions::parse(kStudy)).generate();
  const Vec3 betweenPlanes = series.geometry().voxelToWorld({23.5, 23.5, 20.5});
  WorkspaceFile::save(dir.file("ws.json"), pausedAt(0.3, betweenPlanes, {"axial", 7, "mip", 1.7}));
  write(dir.file("draw.txt"), "wait 200\nkey e\ndrag 200 150 240 175\nwait 300\n");
  const CliRun run = cardio4d(std::string("view ") + kStudy + kWindow + " --workspace '" +
                                  dir.file("ws.json") + "' --script '" + dir.file("draw.txt") + "'",
                              dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const Workspace ws = WorkspaceFile::load(dir.file("ws.json"));
  ASSERT_EQ(ws.measurements.size(), 1u);
  EXPECT_EQ(ws.views[0].mode, "mip");
  const Printed panel = printedAfter(run.out, "measurement: #1 ellipse ");
  expectNumbers(panel, voxelsInside(ws.measurements[0], series.phase(1).volume), 1);

  const CliRun report =
      cardio4d(std::string("report ") + kStudy + " --out " + dir.file("r.html") +
                   " --size 32x32 --mapper softrc --workspace " + dir.file("ws.json"),
               dir);
  ASSERT_EQ(report.status, 0) << report.err;
  const Printed cell = printedAfter(slurp(dir.file("r.html")), "<td>ellipse</td><td>");
  EXPECT_EQ(cell.text, panel.text);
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
