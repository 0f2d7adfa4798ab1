// `cardio4d ecg` and `cardio4d gate` as a user runs them: JSON lines with the documented keys,
// numbers that agree with the source's truth, the MIT-BIH 208 record read through file:, and
// exit status 2 with the reason on stderr for a bad source or option.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/TempDir.h"

namespace {

using cardio::TempDir;
using nlohmann::json;

struct CliRun {
  int status;
  std::vector<json> lines;
  std::string err;
};

CliRun cardio4d(const std::string& arguments, const TempDir& dir) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string command =
      std::string("'") + CARDIO4D_BINARY + "' " + arguments + " > '" + out + "' 2> '" + err + "'";
  const int raw = std::system(command.c_str());
  CliRun run{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, {}, {}};
  std::ifstream o(out);
  for (std::string line; std::getline(o, line);) run.lines.push_back(json::parse(line));
  std::ifstream e(err);
  std::stringstream s;
  s << e.rdbuf();
  run.err = s.str();
  return run;
}

TEST(CliEcgGate, EcgJsonHasOneLinePerBeatAndAScoredSummary) {
  TempDir dir;
  for (const char* detector : {"paper", "pan-tompkins"}) {
    const CliRun r = cardio4d(
        "ecg --source synthetic:hr=75,pvc=0.1,duration=30,seed=2 "
        "--detector " +
            std::string(detector) + " --json",
        dir);
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_GT(r.lines.size(), 30u);
    const json& summary = r.lines.back();
    ASSERT_TRUE(summary.value("summary", false));
    EXPECT_EQ(summary["beats"].get<std::size_t>(), r.lines.size() - 1);
    EXPECT_GE(summary["se"].get<double>(), 0.995) << detector;
    EXPECT_GE(summary["ppv"].get<double>(), 0.995) << detector;
    EXPECT_GE(summary["f1"].get<double>(), 0.995) << detector;
    EXPECT_LE(summary["median_timing_error_ms"].get<double>(), 5.0) << detector;
    EXPECT_NEAR(summary["mean_hr_bpm"].get<double>(), 75, 3) << detector;
    EXPECT_GT(summary["rr_cv"].get<double>(), 0.05) << "PVCs make the R-R irregular";
    for (std::size_t i = 1; i + 1 < r.lines.size(); ++i) {
      const json& beat = r.lines[i];
      for (const char* key : {"r_time_s", "rr_ms", "hr_bpm", "delay_ms"})
        ASSERT_TRUE(beat.contains(key)) << key;
      const double rr = beat["rr_ms"].get<double>();
      EXPECT_NEAR(
          rr, (beat["r_time_s"].get<double>() - r.lines[i - 1]["r_time_s"].get<double>()) * 1000,
          1e-6);
      EXPECT_NEAR(beat["hr_bpm"].get<double>(), 60000 / rr, 1e-6);
      EXPECT_GE(beat["delay_ms"].get<double>(), 0);
    }
  }
}

TEST(CliEcgGate, EcgReadsMitBih208WithBothDetectors) {
  const std::string hea = std::string(CARDIO4D_SAMPLE_DIR) + "/mitdb208/208.hea";
  if (!std::filesystem::exists(hea)) GTEST_SKIP() << "no sample data at " << hea;
  TempDir dir;
  for (const char* detector : {"paper", "pan-tompkins"}) {
    const CliRun r =
        cardio4d("ecg --source 'file:" + hea + "' --detector " + detector + " --json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const json& summary = r.lines.back();
    EXPECT_FALSE(summary.contains("se")) << "no reference annotations here";
    // Record 208's 5 minutes hold about 490 beats (2955 over its 30 min; 98 bpm).
    EXPECT_NEAR(summary["beats"].get<double>(), 495, 25) << detector;
    EXPECT_NEAR(summary["mean_hr_bpm"].get<double>(), 99, 5) << detector;
  }
}

TEST(CliEcgGate, GateJsonPerScenarioAndMode) {
  TempDir dir;
  const CliRun all = cardio4d("gate --json", dir);
  ASSERT_EQ(all.status, 0) << all.err;
  ASSERT_EQ(all.lines.size(), 18u) << "9 scenarios x 2 modes";
  for (const json& j : all.lines) {
    for (const char* key : {"scenario", "mode", "clock", "interpolated", "frames", "mean_ms",
                            "p95_ms", "max_ms", "skipped", "repeated"})
      ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["clock"], "simulated");
    EXPECT_TRUE(j["interpolated"].get<bool>());
    EXPECT_LE(j["mean_ms"].get<double>(), j["p95_ms"].get<double>() + 1e-9);
    EXPECT_LE(j["p95_ms"].get<double>(), j["max_ms"].get<double>() + 1e-9);
    if (j["scenario"] == "sinus-72") {
      EXPECT_LE(j["mean_ms"].get<double>(), j["mode"] == "delayed" ? 5.0 : 10.0);
      EXPECT_LE(j["p95_ms"].get<double>(), j["mode"] == "delayed" ? 10.0 : 25.0);
    }
  }
  EXPECT_EQ(all.lines[0]["scenario"], "sinus-40");
  const CliRun one = cardio4d(
      "gate --source synthetic:hr=90,duration=30 --mode predictive --no-interpolation --json", dir);
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(one.lines.size(), 1u);
  EXPECT_EQ(one.lines[0]["mode"], "predictive");
  EXPECT_FALSE(one.lines[0]["interpolated"].get<bool>());
  // Whole phases: about a quarter phase of error, 60000 / 90 / 40 = 17 ms.
  EXPECT_NEAR(one.lines[0]["mean_ms"].get<double>(), 60000.0 / 90 / 40, 8);
}

TEST(CliEcgGate, BadSourcesAndOptionsExitWithStatus2AndTheReason) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> bad{
      {"ecg --source nowhere:1", "unknown ECG source"},
      {"ecg --source file:/no/such/record.hea", "/no/such/record.hea"},
      {"ecg --source synthetic:hr=5", "hr"},
      {"ecg --source serial:/dev/ttyNoSuchPort9 --seconds 0.5", "cannot open"},
      {"ecg --source synthetic:hr=72 --seconds 3", "read whole"},
      {"ecg --source synthetic:hr=72 --detector hamilton", "hamilton"},
      {"ecg", "--source"},
      {"gate --source file:/no/such/record.hea", "/no/such/record.hea"},
      {"gate --mode sideways", "--mode"},
      {"gate --clock wall", "--clock"},
      {"gate --seconds 5", "--clock real"},
      {"gate --clock real --size 3x3", "--size"},
      {"gate --phases 1", "--phases"}};
  for (const auto& [arguments, reason] : bad) {
    const CliRun r = cardio4d(arguments, dir);
    EXPECT_EQ(r.status, 2) << arguments;
    EXPECT_NE(r.err.find(reason), std::string::npos) << arguments << ": " << r.err;
  }
}

}  // namespace
