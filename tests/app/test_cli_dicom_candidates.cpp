// `import` and `info` on a folder holding four Siemens-style phase series and a BestDiast
// reconstruction of the same geometry (slices built byte by byte): both list the candidates and
// say why the 4D one is loaded, `--series` takes a comma list, and padding is left out of info's
// HU range.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/CliRun.h"
#include "support/DicomElements.h"
#include "support/TempDir.h"

namespace {

using cardio::cardio4d;
using cardio::CliRun;
using cardio::CtSlice;
using cardio::TempDir;
using nlohmann::json;

const std::string kPhaseUid = "1.2.826.0.1.3680043.10.7.1.1",
                  kBestUid = "1.2.826.0.1.3680043.10.7.1.9";

void writeStudy(const TempDir& dir) {
  for (int p = 0; p < 4; ++p) {
    CtSlice s;
    s.series = kPhaseUid + std::to_string(p);
    s.seriesNumber = 10 + p;
    s.description = "Cor 0.75 B26f 3 " + std::to_string(25 * p) + "%";
    s.scanOptions = "TP" + std::to_string(25 * p) + "PC0965";
    s.signedPixels = false;
    s.padding = 0;  // stored 0: none here, but declared
    s.paddingVr = "US";
    cardio::writeAxialSeries(dir.path() / "study", "p" + std::to_string(p), s, 4, 1000 + 100 * p);
  }
  CtSlice best;
  best.series = kBestUid;
  best.seriesNumber = 3;
  best.description = "Cor 0.75 B26f 3 BestDiast 73 %";
  best.padding = static_cast<uint16_t>(-2000);
  cardio::writeAxialSeries(dir.path() / "study", "best", best, 4, -2000);  // first pixel padding
}

TEST(CliDicomCandidates, ImportAndInfoListThemAndSayWhy) {
  TempDir dir("cli_candidates");
  writeStudy(dir);
  const std::string study = dir.file("study");
  const CliRun text = cardio4d("import '" + study + "' --out '" + dir.file("a") + "'", dir);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("candidates: 2 (taken: 4 phase(s) by ScanOptions"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("the only one of 2 candidates with phase tags"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find(kBestUid + " \"Cor 0.75 B26f 3 BestDiast 73 %\""), std::string::npos)
      << text.out;

  const CliRun info = cardio4d("info '" + study + "' --json", dir);
  ASSERT_EQ(info.status, 0) << info.err;
  const json j = json::parse(info.out);
  ASSERT_EQ(j["candidates"].size(), 2u);
  EXPECT_EQ(j["candidates"][0]["loaded"], true);
  EXPECT_EQ(j["candidates"][0]["phases"], 4);
  EXPECT_EQ(j["candidates"][1]["series_uids"], json::array({kBestUid}));
  EXPECT_EQ(j["candidates"][1]["images"], 4);
  EXPECT_NE(j["candidate_reason"].get<std::string>().find("phase tags"), std::string::npos);
  EXPECT_EQ(j["phases"], 4);
  EXPECT_EQ(j["hu_min"], 1000 - 1024);  // stored 1000 in phase 0, slice 0, pixel 0
}

TEST(CliDicomCandidates, SeriesTakesACommaListAndPaddingIsNotInTheHuRange) {
  TempDir dir("cli_candidates");
  writeStudy(dir);
  const std::string study = dir.file("study");
  const CliRun two = cardio4d("import '" + study + "' --out '" + dir.file("b") +
                                  "' --json --series " + kPhaseUid + "0," + kPhaseUid + "2",
                              dir);
  ASSERT_EQ(two.status, 0) << two.err;
  const json j = json::parse(two.out);
  ASSERT_EQ(j["phases"].size(), 2u);
  EXPECT_EQ(j["phases"][1]["rr_percent"], 50.0);
  EXPECT_EQ(j["candidates"].size(), 1u);
  EXPECT_EQ(j["candidate_reason"], "");

  const CliRun best =
      cardio4d("import '" + study + "' --out '" + dir.file("c") + "' --series " + kBestUid, dir);
  ASSERT_EQ(best.status, 0) << best.err;
  const CliRun info = cardio4d("info '" + dir.file("c") + "' --json", dir);
  ASSERT_EQ(info.status, 0) << info.err;
  const json i = json::parse(info.out);
  EXPECT_EQ(i["padding_voxels"], 1);         // stored -2000 at slice 0, pixel 0
  EXPECT_EQ(i["hu_min"], -2000 + 1 - 1024);  // the next pixel
  EXPECT_EQ(i["hu_max"], -2000 + 3 * 20 + 19 - 1024);

  const CliRun empty =
      cardio4d("import '" + study + "' --out '" + dir.file("d") + "' --series ,", dir);
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("empty UID"), std::string::npos) << empty.err;
}

}  // namespace
