// `cardio4d phantom --format dicom`, `export --dicom`, `import` and `info` on a DICOM folder as
// a user runs them: what import --json reports, the 4D folder it writes, and exit status 2 with
// the reason on stderr for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/export/ImageFile.h"
#include "support/CliRun.h"
#include "support/TempDir.h"

namespace {

using cardio::cardio4d;
using cardio::CliRun;
using cardio::slurp;
using cardio::TempDir;
using nlohmann::json;
namespace fs = std::filesystem;

TEST(CliDicom, SiemensStylePhantomImportsWithItsKeyAndCounts) {
  TempDir dir("cli_dicom");
  const std::string dicom = dir.file("siemens"), out = dir.file("series");
  const CliRun made = cardio4d(
      "phantom --size 24 --phases 4 --format dicom --vendor siemens "
      "--out '" +
          dicom + "'",
      dir);
  ASSERT_EQ(made.status, 0) << made.err;
  EXPECT_NE(made.out.find("96 DICOM files"), std::string::npos) << made.out;
  EXPECT_TRUE(fs::exists(dicom + "/truth.json"));
  EXPECT_TRUE(fs::exists(dicom + "/series_03/IM00024.dcm"));

  const CliRun imported = cardio4d("import '" + dicom + "' --out '" + out + "' --json", dir);
  ASSERT_EQ(imported.status, 0) << imported.err;
  const json j = json::parse(imported.out);
  EXPECT_EQ(j["phase_key"].get<std::string>().rfind("ScanOptions", 0), 0u) << j.dump();
  ASSERT_EQ(j["phases"].size(), 4u);
  EXPECT_EQ(j["phases"][2]["rr_percent"], 50.0);
  EXPECT_EQ(j["phases"][2]["slices"], 24);
  EXPECT_EQ(j["dimensions"], json::array({24, 24, 24}));
  EXPECT_EQ(j["ignored_non_dicom_files"], 1);  // truth.json
  EXPECT_EQ(j["files"], 97);
  EXPECT_TRUE(j["warnings"].empty());
  EXPECT_TRUE(fs::exists(out + "/manifest.json"));

  // The imported folder and the DICOM folder itself say the same through info.
  const CliRun a = cardio4d("info '" + out + "' --json", dir);
  const CliRun b = cardio4d("info '" + dicom + "' --json", dir);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  json ja = json::parse(a.out), jb = json::parse(b.out);
  ja.erase("input");
  jb.erase("input");
  EXPECT_EQ(ja, jb);
  EXPECT_EQ(ja["phase_percent"], json::array({0.0, 25.0, 50.0, 75.0}));
}

TEST(CliDicom, ExportGeStyleReadsBackThroughInfo) {
  TempDir dir("cli_dicom");
  const std::string dicom = dir.file("ge");
  const CliRun made =
      cardio4d("export phantom:size=16,phases=3 --dicom '" + dicom + "' --vendor ge --json", dir);
  ASSERT_EQ(made.status, 0) << made.err;
  EXPECT_EQ(json::parse(made.out)["files"], 48);
  const CliRun info = cardio4d("info '" + dicom + "' --json", dir);
  ASSERT_EQ(info.status, 0) << info.err;
  const json j = json::parse(info.out);
  EXPECT_EQ(j["phases"], 3);
  EXPECT_EQ(j["dimensions"], json::array({16, 16, 16}));
}

TEST(CliDicom, RenderedImageFiledAsSecondaryCaptureInTheStudy) {
  TempDir dir("cli_dicom");
  const std::string dicom = dir.file("study");
  ASSERT_EQ(cardio4d("export phantom:size=16,phases=2 --dicom '" + dicom + "'", dir).status, 0);
  cardio::RgbaImage image(6, 4);
  image.fill(0.2f, 0.4f, 0.6f, 1.0f);
  cardio::writeImage(image, dir.file("frame.png"));
  const CliRun sc =
      cardio4d("export '" + dir.file("frame.png") + "' --secondary-capture --dicom '" + dicom +
                   "/capture.dcm' --study '" + dicom + "' --json",
               dir);
  ASSERT_EQ(sc.status, 0) << sc.err;
  const json s = json::parse(sc.out);
  const CliRun imported =
      cardio4d("import '" + dicom + "' --out '" + dir.file("o") + "' --json", dir);
  ASSERT_EQ(imported.status, 0) << imported.err;
  const json j = json::parse(imported.out);
  EXPECT_EQ(j["study_uid"], s["study_uid"]);
  EXPECT_EQ(j["stacks_found"], 2);
  EXPECT_EQ(j["phases"].size(), 2u);

  const CliRun noImage = cardio4d("export '" + dir.file("none.png") +
                                      "' --secondary-capture --dicom '" + dir.file("x.dcm") + "'",
                                  dir);
  EXPECT_EQ(noImage.status, 2);
  EXPECT_NE(noImage.err.find("none.png"), std::string::npos) << noImage.err;
}

TEST(CliDicom, BadInputExitsTwoWithTheReason) {
  TempDir dir("cli_dicom");
  fs::create_directories(dir.file("empty/sub"));
  std::ofstream(dir.file("empty/sub/a.txt")) << "text\n";
  const CliRun none =
      cardio4d("import '" + dir.file("empty") + "' --out '" + dir.file("o") + "'", dir);
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("no DICOM image found"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find(dir.file("empty")), std::string::npos) << none.err;

  const CliRun clash = cardio4d(
      "phantom --size 16 --phases 2 --format dicom --vendor siemens "
      "--layout single --out '" +
          dir.file("d") + "'",
      dir);
  EXPECT_EQ(clash.status, 2);
  EXPECT_NE(clash.err.find("one series per phase"), std::string::npos) << clash.err;

  const CliRun vendor =
      cardio4d("export phantom:size=16 --dicom '" + dir.file("d") + "' --vendor philips", dir);
  EXPECT_EQ(vendor.status, 2);
  EXPECT_NE(vendor.err.find("philips"), std::string::npos) << vendor.err;

  const CliRun missingOut = cardio4d("import '" + dir.file("empty") + "'", dir);
  EXPECT_EQ(missingOut.status, 2);
  EXPECT_NE(missingOut.err.find("--out"), std::string::npos) << missingOut.err;
}

}  // namespace
