// `cardio4d phantom` and `cardio4d info` as a user runs them: the written 4D folder reads back
// with the requested geometry and timing, truth.json carries the requested ejection fraction,
// and bad input exits with status 2 and a message naming the file.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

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

namespace fs = std::filesystem;
using nlohmann::json;

TEST(CliPhantomInfo, PhantomFolderReadsBackWithTheRequestedGeometry) {
  TempDir dir;
  const std::string folder = dir.file("heart");
  const CliRun made = cardio4d("phantom --out '" + folder + "' --size 64 --ef 0.55", dir);
  ASSERT_EQ(made.status, 0) << made.err;
  EXPECT_EQ(std::count(made.out.begin(), made.out.end(), '\n'), 1) << made.out;
  EXPECT_NE(made.out.find("10 phases"), std::string::npos) << made.out;
  EXPECT_TRUE(fs::exists(folder + "/manifest.json"));
  EXPECT_TRUE(fs::exists(folder + "/phase_09.mha"));

  const CliRun info = cardio4d("info '" + folder + "' --json", dir);
  ASSERT_EQ(info.status, 0) << info.err;
  const json j = json::parse(info.out);
  for (const char* key : {"input", "dimensions", "spacing_mm", "origin_mm", "direction", "phases",
                          "phase_percent", "rr_interval_ms", "hu_min", "hu_max", "bytes"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["phases"], 10);
  EXPECT_EQ(j["dimensions"], json({64, 64, 64}));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j["spacing_mm"][a].get<double>(), 200.0 / 64, 1e-9);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(j["phase_percent"][k].get<double>(), 10.0 * k, 1e-9);
  EXPECT_NEAR(j["rr_interval_ms"].get<double>(), 60000.0 / 72, 1e-9);
  EXPECT_EQ(j["bytes"], 64 * 64 * 64 * 2 * 10);
  EXPECT_LT(j["hu_min"].get<int>(), -500);  // lungs and air
  EXPECT_GT(j["hu_max"].get<int>(), 500);   // bone and contrast

  const json truth = json::parse(slurp(folder + "/truth.json"));
  EXPECT_NEAR(truth["ejection_fraction"].get<double>(), 0.55, 1e-3);
  EXPECT_EQ(truth["phases"], 10);
}

TEST(CliPhantomInfo, AnisotropicNrrdPhantomAndJsonSummary) {
  TempDir dir;
  const std::string folder = dir.file("aniso");
  const CliRun made = cardio4d("phantom --out '" + folder +
                                   "' --dims 48x40x32 --spacing 1x1.25x1.5 --phases 4 --hr 60 "
                                   "--format nrrd --json",
                               dir);
  ASSERT_EQ(made.status, 0) << made.err;
  const json summary = json::parse(made.out);
  EXPECT_EQ(summary["phases"], 4);
  EXPECT_EQ(summary["format"], "nrrd");
  EXPECT_TRUE(fs::exists(folder + "/phase_03.nrrd"));

  const CliRun info = cardio4d("info '" + folder + "' --json", dir);
  ASSERT_EQ(info.status, 0) << info.err;
  const json j = json::parse(info.out);
  EXPECT_EQ(j["dimensions"], json({48, 40, 32}));
  EXPECT_NEAR(j["spacing_mm"][1].get<double>(), 1.25, 1e-9);
  EXPECT_NEAR(j["spacing_mm"][2].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(j["rr_interval_ms"].get<double>(), 1000.0, 1e-9);
  EXPECT_NEAR(j["phase_percent"][3].get<double>(), 75.0, 1e-9);
}

TEST(CliPhantomInfo, InfoReadsAPhantomSpecAsText) {
  TempDir dir;
  const CliRun info = cardio4d("info phantom:size=32,phases=2", dir);
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("32 x 32 x 32"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("HU range"), std::string::npos) << info.out;
}

TEST(CliPhantomInfo, HelpExitsZero) {
  TempDir dir;
  for (const char* command : {"phantom --help", "info --help"}) {
    const CliRun r = cardio4d(command, dir);
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("usage: cardio4d"), std::string::npos) << command << ": " << r.out;
  }
}

TEST(CliPhantomInfo, BadInputExitsTwoNamingTheProblem) {
  TempDir dir;
  const CliRun missing = cardio4d("info '" + dir.file("no_such_folder") + "'", dir);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no_such_folder"), std::string::npos) << missing.err;

  const CliRun unknown = cardio4d("phantom --out '" + dir.file("x") + "' --bogus 3", dir);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("--bogus"), std::string::npos) << unknown.err;

  const CliRun noOut = cardio4d("phantom --size 32", dir);
  EXPECT_EQ(noOut.status, 2);
  EXPECT_NE(noOut.err.find("--out"), std::string::npos) << noOut.err;

  const std::string corrupt = dir.file("corrupt.mha");
  std::ofstream(corrupt) << "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\n"
                            "ElementType = MET_SHORT\nElementDataFile = LOCAL\n"
                         << std::string(1000, 'x');
  const CliRun bad = cardio4d("info '" + corrupt + "' --json", dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("corrupt.mha"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("truncated"), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.empty()) << bad.out;
}

}  // namespace
