// `cardio4d render --time T`: a cardiac time instead of a phase (hwrc blends the bracketing
// phases, the other mappers draw the nearer one). Renders offscreen: needs an X display.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "io/volume/SeriesLoader.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

const std::string kInput = "phantom:size=40,phases=4";

// ctest runs these tests as parallel processes: each gets a folder of its own.
std::string scratch(const std::string& name) {
  static const TempDir dir("render_time");
  return dir.file(name);
}

struct CliRun {
  int status;
  std::string out;
};

CliRun runCli(const std::string& args) {
  const std::string log = scratch("cardio4d_render_time.log");
  const int raw = std::system(
      (std::string(CARDIO4D_BINARY) + " " + args + " >" + log + " 2>" + log + ".err").c_str());
  std::stringstream text;
  text << std::ifstream(log).rdbuf() << std::ifstream(log + ".err").rdbuf();
  return {WEXITSTATUS(raw), text.str()};
}

std::string render(const std::string& mapper, const std::string& when, const std::string& name) {
  const std::string out = scratch(name);
  const CliRun r = runCli("render " + kInput + " --mapper " + mapper + " --size 96x96 " + when +
                          " --out " + out);
  EXPECT_EQ(r.status, 0) << r.out;
  return out;
}

double rmse(const std::string& a, const std::string& b) {
  const CliRun r = runCli("compare " + a + " " + b + " --json");
  EXPECT_EQ(r.status, 0) << r.out;
  return nlohmann::json::parse(r.out).at("rmse").get<double>();
}

// Phase k's own R-R fraction, written exactly.
std::string timeOf(std::size_t k) {
  std::ostringstream text;
  text << std::setprecision(17) << loadSeries(kInput).phase(k).rrPercent / 100.0;
  return text.str();
}

TEST(RenderTime, HwrcAtAPhasesOwnTimeIsThatPhase) {
  const std::string phase = render("hwrc", "--phase 2", "hwrc_phase2.exr");
  const std::string time = render("hwrc", "--time " + timeOf(2), "hwrc_time2.exr");
  const double same = rmse(phase, time);
  std::cout << "rmse --phase 2 vs --time " << timeOf(2) << ": " << same << "\n";
  EXPECT_LT(same, 0.01);
  // Halfway to phase 3 the blend differs from both.
  const double t = 0.5 * (std::stod(timeOf(2)) + std::stod(timeOf(3)));
  const std::string halfway = render("hwrc", "--time " + std::to_string(t), "hwrc_half.exr");
  const std::string next = render("hwrc", "--phase 3", "hwrc_phase3.exr");
  std::cout << "rmse halfway vs phase 2, 3: " << rmse(halfway, phase) << ", " << rmse(halfway, next)
            << "\n";
  EXPECT_GT(rmse(halfway, phase), 0.05);
  EXPECT_GT(rmse(halfway, next), 0.05);
}

TEST(RenderTime, OtherMappersRenderTheNearerPhaseAndSaySo) {
  const double t2 = std::stod(timeOf(2)), t3 = std::stod(timeOf(3));
  const std::string nearer = std::to_string(0.8 * t2 + 0.2 * t3);
  const std::string out = scratch("softrc_time.exr");
  const CliRun r = runCli("render " + kInput + " --size 96x96 --time " + nearer + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("nearer phase 2"), std::string::npos) << r.out;
  EXPECT_EQ(rmse(out, render("softrc", "--phase 2", "softrc_phase2.exr")), 0.0);
}

TEST(RenderTime, RejectsPhaseWithTimeAndTimesOutsideTheBeat) {
  const std::string out = " --out " + scratch("x.exr");
  EXPECT_EQ(runCli("render " + kInput + " --phase 1 --time 0.5" + out).status, 2);
  EXPECT_EQ(runCli("render " + kInput + " --time 1.0" + out).status, 2);
  EXPECT_EQ(runCli("render " + kInput + " --time -0.1" + out).status, 2);
  EXPECT_EQ(runCli("render " + kInput + " --time beat" + out).status, 2);
  const CliRun help = runCli("render --help");
  EXPECT_NE(help.out.find("--time T"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace cardio
