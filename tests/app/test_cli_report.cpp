// `cardio4d report` end to end: the HTML carries the EF `cardio4d function --json` computes, its
// embedded pictures decode as PNG of the asked size, DICOM studies show their patient fields,
// and a study without a chamber gets the reason instead of numbers. Needs an X display.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/ImageFile.h"
#include "support/TempDir.h"
#include "support/CliRun.h"

namespace cardio {
namespace {

const std::string kPhantom = "'phantom:size=96,phases=5'";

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

}  // namespace
}  // namespace cardio
