// Another patient in the same folder (Xvfb): patient A imported into --out X and measured, then
// patient B imported into the same X. Opening X must not show A's measurements: the window says
// why (which identity field differs), keeps A's file aside unchanged and starts afresh; `report`
// refuses A's workspace on B (exit 2). The same for a 4D folder without DICOM UIDs (the voxel
// content decides) and for a workspace of an older cardio4d without an identity.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/export/WorkspaceFile.h"
#include "support/CliRun.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;
constexpr const char* kWindow = " --size 800x600 --mapper softrc";

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

// The files beside `file` whose names start with its name and `tag`.
std::vector<fs::path> aside(const fs::path& file, const std::string& tag) {
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(file.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(file.filename().string() + "." + tag + "-", 0) == 0 &&
        e.path().extension() != ".bak")
      found.push_back(e.path());
  }
  return found;
}

struct Study {
  const TempDir& dir;
  std::string folder;  // X
  fs::path workspace;  // X's default workspace file under the test's XDG_STATE_HOME

  // A distance dragged in the axial view, with the cine paused; the window then closes.
  CliRun measure() const {
    std::ofstream(dir.file("measure.txt")) << "wait 200\nkey space\nkey d\ndrag 200 200 350 260\n"
                                              "wait 600\n";
    return cardio4d(
        "view '" + folder + "'" + kWindow + " --script '" + dir.file("measure.txt") + "'", dir);
  }
  CliRun open() const {
    return cardio4d("view '" + folder + "'" + kWindow + " --exit-after-frames 3", dir);
  }
};

Study studyIn(const TempDir& dir, const std::string& folder) {
  return {
      dir, folder,
      dir.path() / "state" / "cardio4d" / "workspaces" /
          WorkspaceFile::defaultPath(fs::absolute(folder).lexically_normal().string()).filename()};
}

// Opens `s` after another patient replaced it: nothing of `before` restored, the reason printed,
// the old file aside; returns the file aside.
fs::path expectRefusedAndKeptAside(const Study& s, const Workspace& before,
                                   const std::string& reason) {
  const CliRun run = s.open();
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("view: workspace " + s.workspace.string() + " not restored: " + reason),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.out.find("workspace: restored"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("measurement: #1"), std::string::npos) << run.out;  // none listed
  const std::vector<fs::path> kept = aside(
      s.workspace,
      reason.find("without a study identity") != std::string::npos ? "unverified" : "other-study");
  EXPECT_EQ(kept.size(), 1u);
  if (kept.empty()) return {};
  EXPECT_NE(run.err.find("kept aside, unchanged, as " + kept[0].string()), std::string::npos)
      << run.err;
  EXPECT_EQ(WorkspaceFile::load(kept[0]).measurements, before.measurements);
  // The fresh workspace is the new study's and holds nothing of the old one.
  const Workspace fresh = WorkspaceFile::load(s.workspace);
  EXPECT_TRUE(fresh.measurements.empty());
  EXPECT_TRUE(fresh.identity);
  return kept[0];
}

TEST(ViewWorkspaceIdentity, AnotherPatientImportedIntoTheSameFolderGetsNoneOfTheFirstsWork) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (xvfb-run)";
  TempDir dir("identity");
  const std::string a = dir.file("dicom-a"), b = dir.file("dicom-b"), x = dir.file("X");
  // Two patients: the same geometry, another noise seed (so other voxels) and other UIDs.
  ASSERT_EQ(cardio4d("export 'phantom:size=48,phases=2' --dicom " + a, dir).status, 0);
  ASSERT_EQ(cardio4d("export 'phantom:size=48,phases=2,seed=2' --dicom " + b, dir).status, 0);
  const CliRun importA = cardio4d("import " + a + " --out " + x + " --json", dir);
  ASSERT_EQ(importA.status, 0) << importA.err;
  const Study s = studyIn(dir, x);
  const CliRun made = s.measure();
  ASSERT_EQ(made.status, 0) << made.err;
  const Workspace measured = WorkspaceFile::load(s.workspace);
  ASSERT_EQ(measured.measurements.size(), 1u);
  ASSERT_TRUE(measured.identity);
  EXPECT_EQ(measured.identity->studyUid,
            nlohmann::json::parse(importA.out)["study_uid"].get<std::string>());

  const CliRun importB = cardio4d("import " + b + " --out " + x + " --json", dir);
  ASSERT_EQ(importB.status, 0) << importB.err;
  const fs::path kept = expectRefusedAndKeptAside(
      s, measured,
      "it belongs to another study: the StudyInstanceUID differs (saved " +
          measured.identity->studyUid);
  ASSERT_FALSE(kept.empty());

  const CliRun report = cardio4d(
      "report " + x + " --out " + dir.file("r.html") + " --workspace '" + kept.string() + "'", dir);
  EXPECT_EQ(report.status, 2);
  EXPECT_NE(report.err.find("workspace " + kept.string() + " is not the workspace of " + x +
                            ": it belongs to another study: the StudyInstanceUID differs"),
            std::string::npos)
      << report.err;
  EXPECT_FALSE(fs::exists(dir.file("r.html")));
}

TEST(ViewWorkspaceIdentity, WithoutUidsTheVoxelContentDecidesAndAnOldFileIsNotTrusted) {
  if (!haveDisplay()) GTEST_SKIP() << "needs an X display (xvfb-run)";
  TempDir dir("identity");
  const std::string x = dir.file("X");
  const std::string phantom = "phantom --out " + x + " --size 48 --phases 2 --seed ";
  ASSERT_EQ(cardio4d(phantom + "1", dir).status, 0);
  const Study s = studyIn(dir, x);
  ASSERT_EQ(s.measure().status, 0);
  const Workspace measured = WorkspaceFile::load(s.workspace);
  ASSERT_EQ(measured.measurements.size(), 1u);
  EXPECT_EQ(measured.identity->studyUid, "");  // a 4D folder of no DICOM study

  ASSERT_EQ(cardio4d(phantom + "2", dir).status, 0);  // another patient's voxels, same grid
  const fs::path kept = expectRefusedAndKeptAside(
      s, measured, "it belongs to another study: the voxel content differs (saved xxh64-tree");
  ASSERT_FALSE(kept.empty());
  const CliRun report = cardio4d(
      "report " + x + " --out " + dir.file("r.html") + " --workspace " + kept.string(), dir);
  EXPECT_EQ(report.status, 2);
  EXPECT_NE(report.err.find("the voxel content differs"), std::string::npos) << report.err;

  // The same measurements in a version 1 file, as an older cardio4d wrote it: not verifiable.
  nlohmann::json old = nlohmann::json::parse(slurp(kept.string()));
  old["version"] = 1;
  old.erase("identity");
  std::ofstream(s.workspace) << old.dump(2);
  const CliRun refused = cardio4d(
      "report " + x + " --out " + dir.file("r.html") + " --workspace " + s.workspace.string(), dir);
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("cannot be verified to be this study's"), std::string::npos)
      << refused.err;
  expectRefusedAndKeptAside(s, measured, "it was saved without a study identity");
}

}  // namespace
}  // namespace cardio
