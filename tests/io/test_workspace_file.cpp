// The workspace on disk: a bit-exact save and load, broken files refused with the reason and
// left byte-identical, the backup, the broken file set aside before it is replaced, and
// atomicity against a writer that is killed half-way (a child process over its file-size limit).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "io/export/WorkspaceFile.h"
#include "support/CliRun.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

Workspace withDistance(double x) {
  Workspace ws;
  ws.study = "phantom:hr=72";
  Measurement m;
  m.id = 1;
  m.kind = MeasurementKind::Distance;
  m.points = {{x, 1.0 / 3, -7.0 / 9}, {0.1 + 0.2, std::nextafter(2.0, 3.0), 1e-310}};
  m.phase = 4;
  m.view = "coronal";
  ws.measurements = {m};
  ws.nextMeasurementId = 2;
  ws.crosshair = {0.1, 0.2, 0.7};
  return ws;
}

void write(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
}

template <typename F>
std::string refusal(F load) {
  try {
    load();
  } catch (const WorkspaceError& e) {
    return e.what();
  }
  return "";
}

TEST(WorkspaceFile, SaveAndLoadIsBitExact) {
  TempDir dir("ws");
  const fs::path file = dir.path() / "sub" / "study.json";  // the folder is created
  const Workspace ws = withDistance(-12.345678901234567);
  WorkspaceFile::save(file, ws);
  const Workspace back = WorkspaceFile::load(file);
  EXPECT_EQ(back, ws);
  EXPECT_EQ(std::memcmp(back.measurements[0].points.data(), ws.measurements[0].points.data(),
                        sizeof(Vec3) * 2),
            0);
  EXPECT_FALSE(fs::exists(WorkspaceFile::backupPath(file)));  // nothing was replaced
}

TEST(WorkspaceFile, ThePreviousGoodFileIsKeptAsBackup) {
  TempDir dir("ws");
  const fs::path file = dir.file("study.json");
  WorkspaceFile::save(file, withDistance(1));
  const std::string first = slurp(file);
  WorkspaceFile::save(file, withDistance(2));
  EXPECT_EQ(slurp(WorkspaceFile::backupPath(file)), first);
  EXPECT_EQ(WorkspaceFile::load(file), withDistance(2));
  EXPECT_EQ(WorkspaceFile::load(WorkspaceFile::backupPath(file)), withDistance(1));
  // No temporary file is left behind.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += e.is_regular_file();
  EXPECT_EQ(entries, 2);
}

// The files NAME.TAG-* beside `file` (without the .bak ones).
std::vector<fs::path> setAsideAs(const fs::path& file, const std::string& tag) {
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(file.parent_path()))
    if (e.path().filename().string().rfind(file.filename().string() + "." + tag + "-", 0) == 0 &&
        e.path().extension() != ".bak")
      found.push_back(e.path());
  return found;
}

StudyIdentity identity(std::uint64_t content) {
  StudyIdentity id;
  id.geometry = "64x64x64 voxels";
  id.geometryHash = 42;
  id.contentHash = content;
  return id;
}

// Another study's workspace (or one of no known study) at the path never becomes the backup of
// the new one: it moves aside whole, its own backup with it; the same study's does.
TEST(WorkspaceFile, AnotherStudysFileIsMovedAsideNeverMadeTheBackup) {
  TempDir dir("ws");
  const fs::path file = dir.path() / "study.json";
  Workspace a = withDistance(1), a2 = withDistance(2), b = withDistance(3);
  a.identity = a2.identity = identity(7);
  b.identity = identity(8);
  WorkspaceFile::save(file, a);
  WorkspaceFile::save(file, a2);  // a becomes the backup: the same study
  EXPECT_EQ(WorkspaceFile::load(WorkspaceFile::backupPath(file)), a);
  const std::string a2Bytes = slurp(file.string());
  WorkspaceFile::save(file, b);
  const std::vector<fs::path> moved = setAsideAs(file, "other-study");
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(slurp(moved[0].string()), a2Bytes);  // unchanged
  EXPECT_EQ(WorkspaceFile::load(WorkspaceFile::backupPath(moved[0])), a);
  EXPECT_FALSE(fs::exists(WorkspaceFile::backupPath(file)));  // b has no backup of a's
  EXPECT_EQ(WorkspaceFile::load(file), b);

  Workspace legacy = withDistance(4);  // no identity: an older cardio4d's
  write(file, legacy.toJson());
  WorkspaceFile::save(file, b);
  ASSERT_EQ(setAsideAs(file, "unverified").size(), 1u);
  EXPECT_EQ(WorkspaceFile::load(setAsideAs(file, "unverified")[0]), legacy);
  EXPECT_EQ(WorkspaceFile::load(file), b);
}

TEST(WorkspaceFile, TruncatedFileIsRefusedAndLeftByteIdentical) {
  TempDir dir("ws");
  const fs::path file = dir.file("study.json");
  const std::string good = withDistance(3).toJson();
  const std::string cut = good.substr(0, good.size() * 2 / 3);
  write(file, cut);
  const std::string why = refusal([&] { WorkspaceFile::load(file); });
  EXPECT_NE(why.find(file.string()), std::string::npos) << why;
  EXPECT_NE(why.find("not JSON"), std::string::npos) << why;
  EXPECT_EQ(slurp(file), cut);
}

TEST(WorkspaceFile, HandEditedWrongTypeIsRefusedNamingTheField) {
  TempDir dir("ws");
  const fs::path file = dir.file("study.json");
  std::string text = withDistance(3).toJson();
  const std::string from = "\"playing\": true";
  text.replace(text.find(from), from.size(), "\"playing\": \"yes\"");
  write(file, text);
  try {
    WorkspaceFile::load(file);
    FAIL();
  } catch (const WorkspaceError& e) {
    EXPECT_EQ(e.field, "cine.playing");
    EXPECT_EQ(e.file, file);
    EXPECT_NE(std::string(e.what()).find("\"cine.playing\" is string"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(slurp(file), text);
  const std::string missing = refusal([&] { WorkspaceFile::load(dir.file("none.json")); });
  EXPECT_NE(missing.find("does not exist"), std::string::npos);
}

TEST(WorkspaceFile, ABrokenFileIsSetAsideBeforeItIsReplaced) {
  TempDir dir("ws");
  const fs::path file = dir.file("study.json");
  WorkspaceFile::save(file, withDistance(1));
  WorkspaceFile::save(file, withDistance(2));  // study.json.bak: withDistance(1)
  const std::string backup = slurp(WorkspaceFile::backupPath(file));
  write(file, "{\"format\": \"cardio4d-workspace\", \"vers");
  WorkspaceFile::save(file, withDistance(5));
  EXPECT_EQ(WorkspaceFile::load(file), withDistance(5));
  EXPECT_EQ(slurp(WorkspaceFile::backupPath(file)), backup);  // the broken one is no backup
  std::vector<fs::path> aside;
  for (const auto& e : fs::directory_iterator(dir.path()))
    if (e.path().filename().string().rfind("study.json.broken-", 0) == 0) aside.push_back(e.path());
  ASSERT_EQ(aside.size(), 1u);
  EXPECT_EQ(slurp(aside[0]), "{\"format\": \"cardio4d-workspace\", \"vers");
}

// Forks a child that saves `ws` to `file` with its file size limited to `limit` bytes;
// `ignoreSignal`: the write fails (EFBIG) and save reports it, else SIGXFSZ kills the child
// half-way through the write. Returns the child's wait status.
int saveInChild(const fs::path& file, const Workspace& ws, rlim_t limit, bool ignoreSignal) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (ignoreSignal) ::signal(SIGXFSZ, SIG_IGN);
    const rlimit r{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &r);
    try {
      WorkspaceFile::save(file, ws);
    } catch (const WorkspaceError& e) {
      const bool named = std::string(e.what()).find("cannot write") != std::string::npos;
      ::_exit(named ? 3 : 4);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

Workspace large() {
  Workspace ws = withDistance(9);
  for (int i = 0; i < 400; ++i) {
    Measurement m = ws.measurements[0];
    m.id = i + 2;
    m.text = "annotation " + std::to_string(i);
    ws.measurements.push_back(m);
  }
  ws.nextMeasurementId = 500;
  return ws;
}

TEST(WorkspaceFile, AnInterruptedWriterLeavesTheOldFile) {
  TempDir dir("ws");
  const fs::path file = dir.file("study.json");
  WorkspaceFile::save(file, withDistance(1));
  const std::string old = slurp(file);
  ASSERT_GT(large().toJson().size(), 8 * old.size());
  // Killed while writing: the limit lies well past the backup (the old file's size).
  const int killed = saveInChild(file, large(), 4 * old.size(), false);
  ASSERT_TRUE(WIFSIGNALED(killed));
  EXPECT_EQ(WTERMSIG(killed), SIGXFSZ);
  EXPECT_EQ(slurp(file), old);
  EXPECT_EQ(WorkspaceFile::load(file), withDistance(1));
  // The write fails and save says so: the old file is intact and the temporary file removed.
  const int failed = saveInChild(file, large(), 4 * old.size(), true);
  ASSERT_TRUE(WIFEXITED(failed));
  EXPECT_EQ(WEXITSTATUS(failed), 3);
  EXPECT_EQ(slurp(file), old);
  const std::string temp = "." + file.filename().string() + ".tmp-";
  int temps = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    temps += e.path().filename().string().rfind(temp, 0) == 0;
  EXPECT_EQ(temps, 1);  // the killed writer's; the failed one cleaned up after itself
}

TEST(WorkspaceFile, DefaultPathUnderTheXdgStateFolder) {
  const char* saved = std::getenv("XDG_STATE_HOME");
  const std::string keep = saved ? saved : "";
  const char* savedHome = std::getenv("HOME");
  const std::string keepHome = savedHome ? savedHome : "";
  ::setenv("XDG_STATE_HOME", "/var/tmp/state", 1);
  const fs::path p = WorkspaceFile::defaultPath("/data/ct/patient 1/series.mha");
  EXPECT_EQ(p.parent_path(), fs::path("/var/tmp/state/cardio4d/workspaces"));
  EXPECT_EQ(p.filename().string().rfind("data_ct_patient_1_series.mha-", 0), 0u) << p;
  EXPECT_EQ(p.extension(), ".json");
  ::setenv("XDG_STATE_HOME", "relative/state", 1);  // ignored, as the XDG spec says
  ::setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(WorkspaceFile::defaultPath("phantom:").parent_path(),
            fs::path("/home/someone/.local/state/cardio4d/workspaces"));
  if (saved)
    ::setenv("XDG_STATE_HOME", keep.c_str(), 1);
  else
    ::unsetenv("XDG_STATE_HOME");
  if (savedHome)
    ::setenv("HOME", keepHome.c_str(), 1);
  else
    ::unsetenv("HOME");
  // Names that sanitise alike still get their own keys.
  EXPECT_NE(WorkspaceFile::studyKey("phantom:hr=72"), WorkspaceFile::studyKey("phantom:hr_72"));
  EXPECT_EQ(WorkspaceFile::studyKey("phantom:hr=72"), WorkspaceFile::studyKey("phantom:hr=72"));
  EXPECT_LE(WorkspaceFile::studyKey(std::string(300, 'a')).size(), 48u + 13u);
}

}  // namespace
}  // namespace cardio
