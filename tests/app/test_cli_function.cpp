// `cardio4d function` as a user runs it: the JSON carries the phantom's volumes and EF for the
// LV and the RV, with an automatic or a given seed; the plot is a PNG; the head CT (no heart)
// reports that no chamber was found instead of a number; bad input exits 2 with the reason.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/CliRun.h"
#include "support/TempDir.h"

namespace {

using cardio::cardio4d;
using cardio::CliRun;
using cardio::slurp;
using cardio::TempDir;
using nlohmann::json;

// The phantom's exact volumes for 5 phases at EF 0.6 (RV EF 0.85 x 0.6): its truth.json.
json truthOf(const std::string& options, const TempDir& dir) {
  const CliRun made = cardio4d("phantom --out '" + dir.file("truth") + "' " + options, dir);
  EXPECT_EQ(made.status, 0) << made.err;
  return json::parse(slurp(dir.file("truth") + "/truth.json"));
}

TEST(CliFunction, JsonMatchesThePhantomTruthForBothVentricles) {
  TempDir dir;
  const json truth = truthOf("--size 16 --phases 5", dir);  // same anatomy, any grid
  for (const std::string chamber : {"lv", "rv"}) {
    const CliRun run =
        cardio4d("function phantom:size=96,phases=5 --json --chamber " + chamber, dir);
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    for (const char* key : {"chamber", "volumes_ml", "phase_ed", "phase_es", "edv_ml", "esv_ml",
                            "sv_ml", "ef", "ef_fit", "threshold_hu", "seed_mm"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["chamber"], chamber);
    EXPECT_EQ(j["seed"], "automatic");
    const auto volumes = j["volumes_ml"].get<std::vector<double>>();
    const auto exact =
        truth["chamber_volume_ml"][chamber == "lv" ? "LV" : "RV"].get<std::vector<double>>();
    ASSERT_EQ(volumes.size(), exact.size());
    for (std::size_t k = 0; k < exact.size(); ++k)
      EXPECT_NEAR(volumes[k], exact[k], 0.03 * exact[k]) << chamber << " phase " << k;
    EXPECT_NEAR(j["ef"].get<double>(), chamber == "lv" ? 0.60 : 0.51, 0.02);
    EXPECT_EQ(j["phase_ed"], 0);
    EXPECT_EQ(j["phase_es"], 2);
    EXPECT_NEAR(j["sv_ml"].get<double>(), j["edv_ml"].get<double>() - j["esv_ml"].get<double>(),
                1e-9);
  }
}

TEST(CliFunction, GivenSeedIsUsedAndReported) {
  TempDir dir;
  const CliRun run = cardio4d("function phantom:size=96,phases=5 --seed 7,-16,9 --json", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const json j = json::parse(run.out);
  EXPECT_EQ(j["seed"], "given");
  EXPECT_EQ(j["seed_mm"], json({7.0, -16.0, 9.0}));
  EXPECT_NEAR(j["ef"].get<double>(), 0.60, 0.02);
  const CliRun text = cardio4d("function phantom:size=96,phases=5 --seed 7,-16,9", dir);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("EF 60"), std::string::npos) << text.out;
}

TEST(CliFunction, PlotIsAPngOfTheVolumeCurve) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) GTEST_SKIP() << "needs an X display (run under xvfb-run)";
  TempDir dir;
  const std::string png = dir.file("lv.png");
  const CliRun run = cardio4d("function phantom:size=96,phases=5 --plot '" + png + "'", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

TEST(CliFunction, HeadCtHasNoChamber) {
  const std::string cranium = std::string(CARDIO4D_SAMPLE_DIR) + "/cranium/cranium.mhd";
  if (!std::filesystem::exists(cranium))
    GTEST_SKIP() << cranium << " missing: run scripts/fetch-sample-data.sh";
  TempDir dir;
  for (const std::string chamber : {"lv", "rv"}) {
    const CliRun run = cardio4d("function '" + cranium + "' --json --chamber " + chamber, dir);
    EXPECT_EQ(run.status, 2);
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_NE(run.err.find("no " + chamber + " chamber found"), std::string::npos) << run.err;
  }
}

TEST(CliFunction, BadInputExitsTwoWithTheReason) {
  TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"function", "one INPUT"},
      {"function phantom:size=64 --chamber la", "--chamber must be lv or rv"},
      {"function phantom:size=64 --seed 1,2", "--seed expects x,y,z"},
      {"function phantom:size=64,phases=2 --seed 0,0,500", "outside the volume"},
      {"function phantom:size=64,phases=2 --seed 90,0,0", "not in a contrast-filled chamber"},
      {"function phantom:size=64 --papillary maybe", "--papillary must be in or out"},
      {"function /nonexistent/heart.mha", "/nonexistent/heart.mha"},
  };
  for (const auto& [arguments, reason] : cases) {
    const CliRun run = cardio4d(arguments, dir);
    EXPECT_EQ(run.status, 2) << arguments;
    EXPECT_NE(run.err.find(reason), std::string::npos) << arguments << ": " << run.err;
  }
}

}  // namespace
