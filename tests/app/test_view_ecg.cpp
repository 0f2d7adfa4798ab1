// `cardio4d view --ecg`, `gate --clock real` and `ecg` on a live source, end to end through the
// binary with real sources on their acquisition threads, the real renderer (Xvfb) and the real
// clock: the viewer's "gating:" lines (rate against the source's, mode, gated frames; the
// free-running fallback while the leads are off and the return to gating), the real clock's
// JSON line, and a live stream's beats scored against the source's truth.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/TempDir.h"

namespace {

using cardio::TempDir;
using nlohmann::json;

struct LiveRun {
  int status;
  std::vector<std::string> lines;
  std::string err;
};

LiveRun cardio4d(const std::string& arguments, const TempDir& dir) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  // The test's own XDG state folder: `view` keeps its workspaces there, not in the user's.
  const std::string command = "XDG_STATE_HOME='" + dir.file("state") + "' '" + CARDIO4D_BINARY +
                              "' " + arguments + " > '" + out + "' 2> '" + err + "'";
  const int raw = std::system(command.c_str());
  LiveRun run{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, {}, {}};
  std::ifstream o(out);
  for (std::string line; std::getline(o, line);) run.lines.push_back(line);
  std::ifstream e(err);
  std::stringstream s;
  s << e.rdbuf();
  run.err = s.str();
  return run;
}

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// The "gating:" lines after the prefix, in order.
std::vector<std::string> gatingLines(const LiveRun& run) {
  std::vector<std::string> lines;
  for (const std::string& l : run.lines)
    if (l.rfind("gating: ", 0) == 0) lines.push_back(l.substr(8));
  return lines;
}

// key=value pairs of the summary line.
std::map<std::string, std::string> summaryOf(const std::vector<std::string>& lines) {
  std::map<std::string, std::string> kv;
  for (const std::string& l : lines) {
    if (l.rfind("summary ", 0) != 0) continue;
    std::istringstream in(l.substr(8));
    for (std::string pair; in >> pair;) {
      const auto eq = pair.find('=');
      if (eq != std::string::npos) kv[pair.substr(0, eq)] = pair.substr(eq + 1);
    }
  }
  return kv;
}

const std::string kSmallView = "'phantom:size=48,phases=10' --size 200x150 ";

TEST(ViewEcg, TheViewerGatesToALiveSourceAtItsRate) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const LiveRun r = cardio4d("view " + kSmallView +
                                 "--ecg synthetic:hr=90,seed=3 --gating predictive "
                                 "--exit-after-seconds 5",
                             dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = gatingLines(r);
  auto s = summaryOf(lines);
  ASSERT_FALSE(s.empty()) << r.err;
  EXPECT_EQ(s["mode"], "predictive");
  EXPECT_EQ(s["detector"], "paper");
  EXPECT_EQ(s["source_state"], "running");
  EXPECT_NEAR(std::stod(s["mean_hr_bpm"]), 90, 2);
  EXPECT_GT(std::stoi(s["frames_gated"]), 0);
  EXPECT_GE(std::stoi(s["beats"]), 3);
  EXPECT_EQ(s["fallbacks"], "0");
  EXPECT_GT(std::stod(s["latency_ms"]), 0);
  bool gated = false;
  for (const std::string& l : lines) gated = gated || l.rfind("gated (", 0) == 0;
  EXPECT_TRUE(gated);
}

TEST(ViewEcg, LeadsOffRunFreeAtTheLastRateAndTheGatingResumes) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const LiveRun r = cardio4d("view " + kSmallView +
                                 "--ecg synthetic:hr=90,seed=3,disconnect=4:1.5 "
                                 "--exit-after-seconds 10",
                             dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = gatingLines(r);
  // gated, then free-running because the source disconnected, then gated again.
  std::size_t step = 0;
  std::string freeLine;
  for (const std::string& l : lines) {
    if (step == 0 && l.rfind("gated (", 0) == 0)
      ++step;
    else if (step == 1 && l.rfind("free-running at ", 0) == 0) {
      freeLine = l;
      ++step;
    } else if (step == 2 && l.rfind("gated (", 0) == 0) {
      ++step;
    }
  }
  ASSERT_EQ(step, 3u) << r.lines.size() << " lines; stderr: " << r.err;
  EXPECT_NE(freeLine.find("source disconnected"), std::string::npos) << freeLine;
  EXPECT_NE(freeLine.find("leads off"), std::string::npos) << freeLine;
  // The free run keeps the rate the gating had measured.
  EXPECT_NEAR(std::stod(freeLine.substr(16)), 90, 3) << freeLine;
  auto s = summaryOf(lines);
  EXPECT_EQ(s["fallbacks"], "1");
  EXPECT_EQ(s["resumes"], "1");
  EXPECT_GT(std::stoi(s["frames_free"]), 0);
}

TEST(ViewEcg, BadGatingOptionsExitWithStatus2AndTheReason) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> bad{
      {"view --ecg nowhere:1", "nowhere:1"},
      {"view --ecg synthetic:hr=72 --gating sideways", "--gating"},
      {"view --ecg synthetic:hr=72 --detector hamilton", "hamilton"},
      {"view --gating predictive", "--ecg"},
      {"view --ecg synthetic:hr=72 --headless", "--headless"},
      {"view --screenshot x.png", "--exit-after"}};
  for (const auto& [arguments, reason] : bad) {
    const LiveRun r = cardio4d(arguments, dir);
    EXPECT_EQ(r.status, 2) << arguments;
    EXPECT_NE(r.err.find(reason), std::string::npos) << arguments << ": " << r.err;
  }
}

TEST(GateRealClock, TheRendererInTheLoopGivesAJsonLineWithFramesAndAFiniteError) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const LiveRun r = cardio4d(
      "gate --clock real --source synthetic:hr=90,seed=3 --mode predictive --seconds 5 "
      "--size 96x96 --json",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(r.lines.size(), 1u) << r.err;
  const json j = json::parse(r.lines[0]);
  EXPECT_EQ(j["clock"], "real");
  EXPECT_EQ(j["mode"], "predictive");
  EXPECT_EQ(j["size"], "96x96");
  for (const char* key :
       {"scenario", "interpolated", "frames", "mean_ms", "p95_ms", "max_ms", "skipped", "repeated"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_GT(j["frames"].get<int>(), 0);
  EXPECT_TRUE(std::isfinite(j["mean_ms"].get<double>()));
  EXPECT_LE(j["mean_ms"].get<double>(), j["max_ms"].get<double>());
  EXPECT_GE(j["frames_gated"].get<int>(), j["frames"].get<int>());
}

TEST(EcgLive, ARealTimeSourceStreamsBeatsScoredAgainstItsTruth) {
  TempDir dir;
  const LiveRun r = cardio4d("ecg --source synthetic:hr=90,seed=3,speed=1 --seconds 4 --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_GE(r.lines.size(), 4u) << r.err;
  const json summary = json::parse(r.lines.back());
  EXPECT_EQ(summary["source_state"], "running");
  EXPECT_EQ(summary["beats"].get<std::size_t>(), r.lines.size() - 1);
  EXPECT_GT(summary["samples"].get<int>(), 0);
  EXPECT_EQ(summary["se"].get<double>(), 1.0);
  EXPECT_EQ(summary["ppv"].get<double>(), 1.0);
  EXPECT_NEAR(summary["mean_hr_bpm"].get<double>(), 90, 2);
  // R times count from the first sample: all inside the 4 s streamed.
  for (std::size_t i = 0; i + 1 < r.lines.size(); ++i) {
    const double t = json::parse(r.lines[i])["r_time_s"].get<double>();
    EXPECT_GT(t, 0);
    EXPECT_LT(t, 4.0);
  }
}

TEST(EcgLive, ARecordPlayedAtRealSpeedStreams) {
  const std::string hea = std::string(CARDIO4D_SAMPLE_DIR) + "/mitdb208/208.hea";
  if (!std::filesystem::exists(hea)) GTEST_SKIP() << "no sample data at " << hea;
  TempDir dir;
  const LiveRun r = cardio4d("ecg --source 'file:" + hea + ",speed=1' --seconds 3 --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json summary = json::parse(r.lines.back());
  EXPECT_EQ(summary["source_state"], "running");
  EXPECT_GE(summary["beats"].get<int>(), 3);  // 208 runs at about 100 bpm
  // Played at real speed, 3 s of streaming hold about 3 s of the 300 s record (a read's worth
  // more under load), never the whole record as speed=max would.
  EXPECT_LE(summary["duration_s"].get<double>(), 3.25);
}

}  // namespace
