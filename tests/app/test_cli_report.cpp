// `cardio4d report` end to end: the HTML carries the EF `cardio4d function --json` computes, its
// embedded pictures decode as PNG of the asked size, DICOM studies show their patient fields,
// a study without a chamber gets the reason instead of numbers, and a workspace's measurements
// are listed with their values and the ROI statistics of the voxels inside each ROI (counted
// here from the voxels, not by the code under test). Needs an X display.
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

// What the report must give for an axial ellipse ROI on voxel plane `k` of phase `phase`,
// found here without the code under test: the voxels whose centres lie inside the ellipse
// (u^2 + v^2 <= 1 over its semi-axes), their own HU, population SD.
struct VoxelsInside {
  std::size_t count = 0;
  double mean = 0, sd = 0, min = 0, max = 0;
};

VoxelsInside voxelsInside(const Measurement& roi, const PhaseSeries& series, std::size_t phase,
                          int k) {
  const Volume& v = series.phase(phase).volume;
  const VolumeGeometry& g = v.geometry();
  const Vec3 c = roi.points[0];
  const Vec3 a{roi.points[1][0] - c[0], roi.points[1][1] - c[1], 0};
  const Vec3 b{roi.points[2][0] - c[0], roi.points[2][1] - c[1], 0};
  std::vector<double> values;
  for (int j = 0; j < g.dimensions[1]; ++j)
    for (int i = 0; i < g.dimensions[0]; ++i) {
      // The phantom's grid is axis-aligned: centre = origin + index * spacing.
      const double x = g.origin[0] + i * g.spacing[0] - c[0];
      const double y = g.origin[1] + j * g.spacing[1] - c[1];
      const double u = (x * a[0] + y * a[1]) / (a[0] * a[0] + a[1] * a[1]);
      const double w = (x * b[0] + y * b[1]) / (b[0] * b[0] + b[1] * b[1]);
      if (u * u + w * w <= 1) values.push_back(v.at(i, j, k));
    }
  VoxelsInside e;
  e.count = values.size();
  if (values.empty()) return e;
  e.min = *std::min_element(values.begin(), values.end());
  e.max = *std::max_element(values.begin(), values.end());
  for (double x : values) e.mean += x / values.size();
  for (double x : values) e.sd += (x - e.mean) * (x - e.mean) / values.size();
  e.sd = std::sqrt(e.sd);
  return e;
}

// The report's cell for an ROI, "mean M ± S HU, min A HU, max B HU, area X mm² (N pixels at
// phase K...)", against the voxels: each number within the 0.05 HU of its one decimal.
void expectCell(const std::string& page, const VoxelsInside& e, std::size_t phase,
                const std::string& rowTail) {
  const std::string tail = " pixels at phase " + std::to_string(phase) + rowTail;
  const std::size_t end = page.find(tail);
  ASSERT_NE(end, std::string::npos) << tail;
  const std::size_t start = page.rfind("<td>mean ", end);
  ASSERT_NE(start, std::string::npos);
  double mean, sd, min, max, area;
  std::size_t count;
  ASSERT_EQ(std::sscanf(page.c_str() + start,
                        "<td>mean %lf \xc2\xb1 %lf HU, min %lf HU, max %lf HU, area %lf mm\xc2\xb2 "
                        "(%zu pixels",
                        &mean, &sd, &min, &max, &area, &count),
            6)
      << page.substr(start, end - start);
  EXPECT_EQ(count, e.count);
  EXPECT_NEAR(mean, e.mean, 0.05 + 1e-9);
  EXPECT_NEAR(sd, e.sd, 0.05 + 1e-9);
  EXPECT_NEAR(min, e.min, 0.05 + 1e-9);
  EXPECT_NEAR(max, e.max, 0.05 + 1e-9);
  EXPECT_NEAR(area, M_PI * 21.3 * 13.9, 0.05 + 1e-9);  // the ROI's own area, not the voxels'
}

TEST(CliReport, ListsTheWorkspaceMeasurementsWithTheVoxelsInsideEachRoi) {
  NEED_DISPLAY();
  TempDir dir("report");
  const PhaseSeries series = HeartPhantom(PhantomOptions::parse(kSmall)).generate();
  const auto& n = series.geometry().dimensions;
  const int k = n[2] / 3;  // the ROIs lie on this voxel plane
  const Vec3 c = series.geometry().voxelToWorld({(n[0] - 1) / 2.0, (n[1] - 1) / 2.0, double(k)});
  Workspace ws = smallWorkspace(c);
  ws.identity = StudyIdentity::of(series);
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
  const VoxelsInside at1 = voxelsInside(ws.measurements[3], series, 1, k);
  const VoxelsInside at2 = voxelsInside(ws.measurements[4], series, 2, k);
  ASSERT_GT(at1.count, 50u);
  EXPECT_GT(std::abs(at1.mean - at2.mean), 0.1);  // the heart moved: the rule matters
  expectCell(page, at1, 1, ")</td><td>phase 1</td>");
  expectCell(page, at2, 2, ", the phase shown)</td><td>all phases</td>");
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
  Workspace ws = smallWorkspace({1, 2, 3});
  ws.identity = StudyIdentity::of(HeartPhantom(PhantomOptions::parse(kSmall)).generate());
  WorkspaceFile::save(own, ws);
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
