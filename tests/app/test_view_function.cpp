// The viewer's function panel end to end (Xvfb): `view --function lv` opens the workstation with
// the function panel and the transfer-function editor, measures the LV of a small phantom on the
// panel's background thread while the heart beats, and prints the result, which must be
// `cardio4d function --json`'s on the same input (the same segmentation, run from the window).
// The window stays open past --exit-after-seconds until the measurement is done. Driven by
// --script (gui/ScriptPlayer): a seed picked by a click in the axial view measures as
// `function --seed` does at that point, and the transfer-function editor's drags, right click
// and save write the edited function. The scripts' pixel positions are those of the panels'
// controls with the 2x2 layout (the panels open collapsed in the 3D view's top-left corner).
// The scripted runs pause the cine (space) and use SOFTRC, which raycasts only when something
// changed: under llvmpipe a script then takes seconds instead of a minute.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/export/TransferFunctionFile.h"
#include "support/CliRun.h"

namespace cardio {
namespace {

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// key=value pairs of the first line starting with `prefix`.
std::map<std::string, std::string> lineOf(const std::string& out, const std::string& prefix) {
  std::map<std::string, std::string> kv;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream in(line.substr(prefix.size()));
    for (std::string pair; in >> pair;) {
      const auto eq = pair.find('=');
      if (eq != std::string::npos) kv[pair.substr(0, eq)] = pair.substr(eq + 1);
    }
    break;
  }
  return kv;
}

const std::string kInput = "'phantom:size=96,phases=4'";

TEST(ViewFunction, ThePanelMeasuresTheLvAsTheFunctionCommandDoes) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const CliRun view =
      cardio4d("view " + kInput + " --size 640x480 --function lv --exit-after-seconds 1", dir);
  ASSERT_EQ(view.status, 0) << view.err;
  EXPECT_NE(view.out.find("view: the last frame drew"), std::string::npos) << view.out;
  auto got = lineOf(view.out, "function: lv ");
  ASSERT_FALSE(got.empty()) << view.out << view.err;
  EXPECT_EQ(got["phases"], "4");
  EXPECT_EQ(got["surfaces"], "4");
  const CliRun cli = cardio4d("function " + kInput + " --json", dir);
  ASSERT_EQ(cli.status, 0) << cli.err;
  const nlohmann::json j = nlohmann::json::parse(cli.out);
  for (const char* key : {"edv_ml", "esv_ml", "sv_ml", "ef", "ef_fit", "threshold_hu"}) {
    ASSERT_TRUE(got.count(key)) << key;
    const double expected = j[key].get<double>();
    EXPECT_NEAR(std::stod(got[key]), expected, 1e-9 * std::abs(expected)) << key;
  }
}

// A window of the 2x2 layout, and its 3D view's top-left corner, where the panels open: the
// views share the height above the layout's status strip.
struct Window {
  int width, height;
  static constexpr double kStatusStripPx = 20;
  double cornerX() const { return width / 2.0; }
  double cornerY() const { return (height - kStatusStripPx) / 2; }
  // "X Y" of a point given from the corner.
  std::string at(double dx, double dy) const {
    std::ostringstream s;
    s << cornerX() + dx << ' ' << cornerY() + dy;
    return s.str();
  }
};

CliRun script(const TempDir& dir, const Window& w, const std::string& text) {
  std::ofstream(dir.file("script.txt")) << "key space\n" << text;
  return cardio4dIn(dir, "view " + kInput + " --mapper softrc --size " + std::to_string(w.width) +
                             "x" + std::to_string(w.height) + " --script script.txt");
}

TEST(ViewFunction, ASeedPickedInAnMprViewMeasuresThere) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  // Open the function panel (its arrow), "pick in MPR", then click in the LV on the axial view
  // (the top-left view, 200 mm high: 10 mm to the patient's left of its centre, screen right,
  // and 20 mm anterior, screen up).
  const Window w{800, 600};
  const double ax = w.cornerX() / 2, ay = w.cornerY() / 2, pxPerMm = w.cornerY() / 200;
  std::ostringstream pick;
  pick << ax + 10 * pxPerMm << ' ' << ay - 20 * pxPerMm;
  const CliRun view =
      script(dir, w,
             "wait 200\nclick " + w.at(22, 78) + "\nwait 200\nclick " + w.at(62, 151) +
                 "\nwait 200\nclick " + pick.str() + "\nwait 3000\n");
  ASSERT_EQ(view.status, 0) << view.err;
  auto got = lineOf(view.out, "function: lv ");
  ASSERT_FALSE(got.empty()) << view.out << view.err;
  EXPECT_EQ(got["seed"], "given");
  const std::string seed = got["seed_mm"];
  // Where the click was, on the axial plane through the crosshair (the volume's centre).
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(seed.c_str(), "%lf,%lf,%lf", &x, &y, &z), 3) << seed;
  EXPECT_NEAR(x, 10, 1.0) << seed;
  EXPECT_NEAR(y, -20, 1.0) << seed;
  EXPECT_NEAR(z, 0, 1e-6) << seed;
  const CliRun cli = cardio4d("function " + kInput + " --seed " + seed + " --json", dir);
  ASSERT_EQ(cli.status, 0) << cli.err;
  const nlohmann::json j = nlohmann::json::parse(cli.out);
  for (const char* key : {"edv_ml", "esv_ml", "ef", "threshold_hu"})
    EXPECT_NEAR(std::stod(got[key]), j[key].get<double>(), 1e-9 * std::abs(j[key].get<double>()))
        << key;
  EXPECT_NEAR(j["edv_ml"].get<double>(), 121.6, 1.0);  // the phantom's LV at end-diastole
}

TEST(ViewFunction, TheTransferFunctionEditorEditsAndSaves) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  // Open the editor (its arrow). Its curve spans HU -300..1200 across 420 px from corner + 20
  // and opacity 0..1 over corner + 295 .. + 145. Right click the cardiac preset's 300 HU point
  // (168 px, 0.35), drag its 220 HU point (145.6 px, 0.04) to (160 px, 0.5): 271 HU at 0.5;
  // save.
  const Window w{1000, 800};
  const CliRun view =
      script(dir, w,
             "wait 200\nclick " + w.at(22, 106) + "\nwait 300\nclick " + w.at(188, 242.5) +
                 " right\nwait 100\ndrag " + w.at(166, 289) + " " + w.at(180, 220) +
                 " left 2\nwait 100\nclick " + w.at(350, 361) + "\nwait 300\n");
  ASSERT_EQ(view.status, 0) << view.err;
  const TransferFunction saved = TransferFunctionFile::load(dir.file("transfer-function.json"));
  const auto& nodes = saved.opacityNodes();
  ASSERT_EQ(nodes.size(), 6u);  // the preset's 7, less one
  const double hu[] = {-1024, 60, 110, 271, 500, 3071};
  const double opacity[] = {0, 0, 0.02, 0.5, 0.6, 0.8};
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_NEAR(nodes[i].hu, hu[i], 1.0) << i;
    EXPECT_NEAR(nodes[i].value[0], opacity[i], 0.01) << i;
  }
  EXPECT_EQ(saved.colorNodes().size(), 6u);
}

TEST(ViewFunction, BadFunctionOptionsExitWithStatus2) {
  TempDir dir;
  for (const auto& [arguments, reason] : std::vector<std::pair<std::string, std::string>>{
           {"view --function la", "lv or rv"}, {"view --function lv --headless", "--headless"}}) {
    const CliRun r = cardio4d(arguments, dir);
    EXPECT_EQ(r.status, 2) << arguments;
    EXPECT_NE(r.err.find(reason), std::string::npos) << arguments << ": " << r.err;
  }
}

}  // namespace
}  // namespace cardio
