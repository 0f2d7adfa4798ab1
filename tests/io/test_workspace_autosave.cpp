// The autosave thread against the real file system and the real clock: the newest workspace is
// the one on disk, unchanged offers save nothing, saves are at most one per interval (counted
// against the time that actually passed), the destructor saves what is pending, and a save that
// fails is reported without losing the next one.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "io/export/WorkspaceAutosave.h"
#include "io/export/WorkspaceFile.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

using namespace std::chrono_literals;

Workspace at(double x) {
  Workspace ws;
  ws.crosshair = {x, 0, 0};
  return ws;
}

TEST(WorkspaceAutosave, TheNewestWorkspaceIsSavedAtMostOncePerInterval) {
  TempDir dir("autosave");
  const auto file = dir.path() / "study.json";
  const auto interval = 100ms;
  const auto start = WorkspaceAutosave::Clock::now();
  WorkspaceAutosave autosave(file, interval);
  for (int i = 0; i < 200; ++i) {
    autosave.offer(at(i));
    autosave.offer(at(i));  // unchanged: no new save
  }
  autosave.flush();
  const double elapsed = std::chrono::duration<double>(WorkspaceAutosave::Clock::now() - start) /
                         std::chrono::duration<double>(interval);
  EXPECT_EQ(WorkspaceFile::load(file), at(199));
  EXPECT_GE(autosave.saves(), 1u);
  // One at once, then at most one per interval, and the flush at once.
  EXPECT_LE(autosave.saves(), static_cast<std::size_t>(elapsed) + 2);
  const std::size_t before = autosave.saves();
  autosave.offer(at(199));  // the same again
  autosave.flush();
  EXPECT_EQ(autosave.saves(), before);
}

TEST(WorkspaceAutosave, TheDestructorSavesWhatIsPending) {
  TempDir dir("autosave");
  const auto file = dir.path() / "study.json";
  {
    WorkspaceAutosave autosave(file, 10s);  // the interval never passes
    autosave.offer(at(1));
    autosave.flush();
    autosave.offer(at(2));
  }
  EXPECT_EQ(WorkspaceFile::load(file), at(2));
}

TEST(WorkspaceAutosave, AMarkedWorkspaceIsNotSavedAgain) {
  TempDir dir("autosave");
  const auto file = dir.path() / "study.json";
  WorkspaceAutosave autosave(file, 1ms);
  autosave.markSaved(at(5));
  autosave.offer(at(5));
  autosave.flush();
  EXPECT_EQ(autosave.saves(), 0u);
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(WorkspaceAutosave, AFailedSaveIsReportedAndTheNextChangeRetried) {
  TempDir dir("autosave");
  // The folder is a file: every save fails.
  const auto blocker = dir.path() / "folder";
  { std::ofstream(blocker) << "x"; }
  WorkspaceAutosave autosave(blocker / "study.json", 1ms);
  autosave.offer(at(1));
  autosave.flush();
  EXPECT_NE(autosave.lastError().find("folder"), std::string::npos) << autosave.lastError();
  EXPECT_EQ(autosave.saves(), 0u);
  std::filesystem::remove(blocker);
  autosave.offer(at(2));
  autosave.flush();
  EXPECT_EQ(autosave.lastError(), "");
  EXPECT_EQ(WorkspaceFile::load(blocker / "study.json"), at(2));
}

}  // namespace
}  // namespace cardio
