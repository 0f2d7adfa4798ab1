// The viewer's function panel end to end (Xvfb): `view --function lv` opens the workstation with
// the function panel and the transfer-function editor, measures the LV of a small phantom on the
// panel's background thread while the heart beats, and prints the result, which must be
// `cardio4d function --json`'s on the same input (the same segmentation, run from the window).
// The window stays open past --exit-after-seconds until the measurement is done.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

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
