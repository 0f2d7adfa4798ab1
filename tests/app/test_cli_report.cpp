// `cardio4d report` end to end: the HTML carries the EF `cardio4d function --json` computes, its
// embedded pictures decode as PNG of the asked size, DICOM studies show their patient fields,
// a study without a chamber gets the reason instead of numbers, and a workspace's measurements
// are listed with their values and the ROI statistics core computes. Needs an X display.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/phantom/HeartPhantom.h"
#include "core/mpr/Reslicer.h"
#include "core/analysis/RoiStatistics.h"
#include "core/workspace/Workspace.h"
#include "io/export/ImageFile.h"
#include "io/export/WorkspaceFile.h"
#include "support/TempDir.h"
#include "support/CliRun.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

const std::string kPhantom = "'phantom:size=96,phases=5'";
// Too coarse for a chamber: the reports that only need the measurements are quick.
const std::string kSmall = "phantom:size=64,phases=3";

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

#define NEED_DISPLAY() \
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)"

// RFC 4648 base64 decoding, written here independently of the writer's encoder.
std::string decodeBase64(const std::string& text) {
  std::string out;
  unsigned bits = 0;
  int count = 0;
  for (char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else
      break;  // '=' padding ends the data
    bits = (bits << 6) | v;
    if ((count += 6) >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xff);
    }
  }
  return out;
}

// The PNGs embedded as data: URIs, in page order.
std::vector<std::string> embeddedPngs(const std::string& html) {
  const std::string marker = "data:image/png;base64,";
  std::vector<std::string> pngs;
  for (auto at = html.find(marker); at != std::string::npos; at = html.find(marker, at + 1)) {
    const auto start = at + marker.size();
    pngs.push_back(decodeBase64(html.substr(start, html.find('"', start) - start)));
  }
  return pngs;
}

std::string fixed1(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

TEST(CliReport, HoldsTheFunctionNumbersAndDecodablePictures) {
  NEED_DISPLAY();
  TempDir dir("report");
  const std::string html = dir.file("study.html");
  const CliRun function = cardio4d("function " + kPhantom + " --json", dir);
  ASSERT_EQ(function.status, 0) << function.err;
  const auto f = nlohmann::json::parse(function.out);
  const CliRun run = cardio4d("report " + kPhantom + " --out " + html + " --size 200x150", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string page = slurp(html);
  EXPECT_NE(page.find("<tr><th>EF</th><td>" + fixed1(100 * f["ef"].get<double>()) + " %</td>"),
            std::string::npos);
  EXPECT_NE(page.find("<tr><th>EDV</th><td>" + fixed1(f["edv_ml"].get<double>()) + " ml"),
            std::string::npos);
  EXPECT_NE(page.find(fixed1(f["esv_ml"].get<double>()) + " ml"), std::string::npos);
  EXPECT_NE(page.find("@page { size: A4"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);  // self-contained
  const auto pngs = embeddedPngs(page);
  ASSERT_EQ(pngs.size(), 2u);  // the 3D view, the volume curve
  const std::string view = dir.file("view.png");
  std::ofstream(view, std::ios::binary) << pngs[0];
  const RgbaImage image = readImage(view);
  EXPECT_EQ(image.width(), 200);
  EXPECT_EQ(image.height(), 150);
  int bright = 0;  // the heart, over the dark background
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) bright += image.pixel(x, y)[0] > 0.5f;
  EXPECT_GT(bright, image.width() * image.height() / 20);
  const std::string curve = dir.file("curve.png");
  std::ofstream(curve, std::ios::binary) << pngs[1];
  EXPECT_GT(readImage(curve).width(), 0);
}

TEST(CliReport, DicomStudyShowsThePatientFields) {
  NEED_DISPLAY();
  TempDir dir("report");
  const std::string dicom = dir.file("dicom"), html = dir.file("study.html");
  ASSERT_EQ(cardio4d("export " + kPhantom + " --dicom " + dicom, dir).status, 0);
  const CliRun run = cardio4d("report " + dicom + " --out " + html + " --size 64x48", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string page = slurp(html);
  EXPECT_NE(page.find("<tr><th>patient</th><td>Phantom^Cardiac</td>"), std::string::npos);
  EXPECT_NE(page.find("<tr><th>study UID</th><td>2."), std::string::npos);
}

TEST(CliReport, NoChamberGivesTheReasonInsteadOfNumbers) {
  NEED_DISPLAY();
  TempDir dir("report");
  const std::string html = dir.file("small.html");
  // At 64^3 (3.1 mm voxels) the automatic seed finds no chamber (as `function` says).
  const CliRun run =
      cardio4d("report 'phantom:size=64,phases=2' --out " + html + " --size 64x48", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string page = slurp(html);
  EXPECT_NE(page.find("not measured: no lv chamber found"), std::string::npos);
  EXPECT_EQ(page.find("<tr><th>EF</th>"), std::string::npos);
  EXPECT_EQ(embeddedPngs(page).size(), 1u);  // the 3D view only
}

TEST(CliReport, BadOptionsExitTwoWithTheReason) {
  TempDir dir("report");
  const CliRun pdf = cardio4d("report " + kPhantom + " --out " + dir.file("r.pdf"), dir);
  EXPECT_EQ(pdf.status, 2);
  EXPECT_NE(pdf.err.find("give a .html name"), std::string::npos) << pdf.err;
  const CliRun chamber =
      cardio4d("report " + kPhantom + " --out " + dir.file("r.html") + " --chamber la", dir);
  EXPECT_EQ(chamber.status, 2);
  EXPECT_NE(chamber.err.find("--chamber must be lv or rv"), std::string::npos);
  const CliRun missing = cardio4d("report " + kPhantom, dir);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("--out F.html is required"), std::string::npos);
}

Measurement measurement(MeasurementKind kind, std::vector<Vec3> points,
                        std::optional<std::size_t> phase, std::string text = "") {
  Measurement m;
  m.kind = kind;
  m.points = std::move(points);
  m.phase = phase;
  m.text = std::move(text);
  m.view = "axial";
  return m;
}

// A workspace of the small phantom: a 13.91 mm distance, a right angle, a point with its text,
// an ellipse ROI on phase 1 and an all-phases one, shown at phase 2.
Workspace smallWorkspace(const Vec3& c) {
  Workspace ws;
  ws.study = kSmall;
  ws.phase = 2;
  ws.playing = false;
  const Vec3 d{3 * 1.07, 4 * 1.07, 12 * 1.07};  // |d| = 13 * 1.07 = 13.91 mm
  ws.measurements = {
      measurement(MeasurementKind::Distance, {c, {c[0] + d[0], c[1] + d[1], c[2] + d[2]}}, 1),
      measurement(MeasurementKind::Angle, {{c[0] + 9, c[1], c[2]}, c, {c[0], c[1] + 5, c[2]}},
                  std::nullopt),
      measurement(MeasurementKind::Point, {c}, std::nullopt, "apex <check>"),
      measurement(MeasurementKind::Ellipse,
                  {c, {c[0] + 21.3, c[1], c[2]}, {c[0], c[1] + 13.9, c[2]}}, 1),
      measurement(MeasurementKind::Ellipse,
                  {c, {c[0] + 21.3, c[1], c[2]}, {c[0], c[1] + 13.9, c[2]}}, std::nullopt)};
  for (std::size_t i = 0; i < ws.measurements.size(); ++i) ws.measurements[i].id = int(i) + 1;
  ws.nextMeasurementId = int(ws.measurements.size()) + 1;
  return ws;
}

// The ROI's statistics as core computes them: RoiStatistics on roiPlane at the smallest spacing
// through the phase's volume.
RoiStatistics coreStatistics(const Measurement& roi, const PhaseSeries& series, std::size_t k) {
  const Vec3& s = series.geometry().spacing;
  const ReslicePlane plane = roiPlane(roi, std::min({s[0], s[1], s[2]}));
  return roiStatistics(roi, plane, Reslicer().reslice(series.phase(k).volume, plane));
}

std::string roiText(const RoiStatistics& r) {
  char text[160];
  std::snprintf(text, sizeof text, "mean %.1f \xc2\xb1 %.1f HU, min %.1f HU, max %.1f HU", r.meanHu,
                r.sdHu, r.minHu, r.maxHu);
  return text;
}

TEST(CliReport, ListsTheWorkspaceMeasurementsWithCoreRoiStatistics) {
  NEED_DISPLAY();
  TempDir dir("report");
  const PhaseSeries series = HeartPhantom(PhantomOptions::parse(kSmall)).generate();
  const auto& n = series.geometry().dimensions;
  const Vec3 c = series.geometry().voxelToWorld({(n[0] - 1) / 2.0, (n[1] - 1) / 2.0, n[2] / 3.0});
  const Workspace ws = smallWorkspace(c);
  const std::string file = dir.file("ws.json"), html = dir.file("r.html");
  WorkspaceFile::save(file, ws);
  const CliRun run = cardio4d(
      "report '" + kSmall + "' --out " + html + " --size 64x48 --mapper softrc --workspace " + file,
      dir);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("report: measurements from workspace " + file), std::string::npos)
      << run.err;
  const std::string page = slurp(html);
  EXPECT_NE(page.find("<td>distance</td><td>13.9 mm</td><td>phase 1</td>"), std::string::npos);
  EXPECT_NE(page.find("<td>angle</td><td>90.0\xc2\xb0</td><td>all phases</td>"), std::string::npos);
  EXPECT_NE(page.find("<td>apex &lt;check&gt;</td>"), std::string::npos);  // escaped
  // The phase-1 ROI at phase 1, the all-phases one at the workspace's shown phase 2.
  const RoiStatistics at1 = coreStatistics(ws.measurements[3], series, 1);
  const RoiStatistics at2 = coreStatistics(ws.measurements[4], series, 2);
  ASSERT_GT(at1.pixels, 50u);
  EXPECT_GT(std::abs(at1.meanHu - at2.meanHu), 0.1);  // the heart moved: the rule matters
  const std::string area = "area " + fixed1(M_PI * 21.3 * 13.9) + " mm\xc2\xb2 (";
  EXPECT_NE(page.find(roiText(at1) + ", " + area + std::to_string(at1.pixels) +
                      " pixels at phase 1)</td><td>phase 1</td>"),
            std::string::npos)
      << roiText(at1);
  EXPECT_NE(page.find(roiText(at2) + ", " + area + std::to_string(at2.pixels) +
                      " pixels at phase 2, the phase shown)</td><td>all phases</td>"),
            std::string::npos)
      << roiText(at2);
}

TEST(CliReport, UsesTheStudysOwnWorkspaceAndSaysWhich) {
  NEED_DISPLAY();
  TempDir dir("report");
  const std::string html = dir.file("r.html");
  const std::string args =
      "report '" + kSmall + "' --out " + html + " --size 32x32 --mapper softrc";
  const CliRun none = cardio4d(args, dir);
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_NE(none.err.find("report: no workspace: none given"), std::string::npos) << none.err;
  EXPECT_NE(slurp(html).find("no workspace: none given and the study has none"), std::string::npos);
  // The study's own, under this test's XDG_STATE_HOME (CliRun), as `view` keeps it.
  const fs::path own = dir.path() / "state" / "cardio4d" / "workspaces" /
                       WorkspaceFile::defaultPath(kSmall).filename();
  WorkspaceFile::save(own, smallWorkspace({1, 2, 3}));
  const CliRun run = cardio4d(args, dir);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("report: measurements from the study's default workspace " + own.string()),
            std::string::npos)
      << run.err;
  EXPECT_NE(slurp(html).find("<td>distance</td><td>13.9 mm</td>"), std::string::npos);
}

TEST(CliReport, ABrokenWorkspaceIsRefusedNamingTheFileAndTheField) {
  TempDir dir("report");
  const std::string file = dir.file("ws.json"), html = dir.file("r.html");
  auto j = nlohmann::json::parse(smallWorkspace({1, 2, 3}).toJson());
  j["measurements"]["items"][3]["points"] = "here";
  const std::string edited = j.dump();
  std::ofstream(file) << edited;
  const std::string args = "report '" + kSmall + "' --out " + html + " --workspace " + file;
  const CliRun wrong = cardio4d(args, dir);
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("workspace " + file + ": "), std::string::npos) << wrong.err;
  EXPECT_NE(wrong.err.find("measurements.items[3].points"), std::string::npos) << wrong.err;
  EXPECT_EQ(slurp(file), edited);  // left as it was
  EXPECT_FALSE(fs::exists(html));
  std::ofstream(file, std::ios::trunc) << edited.substr(0, edited.size() / 2);
  const CliRun cut = cardio4d(args, dir);
  EXPECT_EQ(cut.status, 2);
  EXPECT_NE(cut.err.find("workspace " + file + ": not JSON"), std::string::npos) << cut.err;
  const CliRun missing = cardio4d(args + ".missing", dir);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("workspace " + file + ".missing"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace cardio
