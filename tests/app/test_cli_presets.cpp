// `cardio4d presets` and the bench's setting options as a user runs them: the shipped presets
// are listed with their files, a user's preset folder adds one, a malformed preset file stops
// every command with status 2 naming the file, and bad bench settings are refused.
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

using cardio::CliRun;
using cardio::slurp;
using cardio::TempDir;
namespace fs = std::filesystem;

// Runs cardio4d with XDG_CONFIG_HOME pointing into `dir`, so no real user folder is read.
CliRun withOwnConfig(const std::string& arguments, const TempDir& dir) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string command = "XDG_CONFIG_HOME='" + dir.file("config") + "' '" + CARDIO4D_BINARY +
                              "' " + arguments + " > '" + out + "' 2> '" + err + "'";
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

TEST(CliPresets, ListsTheShippedPresetsAndAUsersOwn) {
  TempDir dir;
  write(fs::path(dir.file("config")) / "cardio4d/presets/window-level/brain.json",
        R"({"window": 80, "level": 40})");
  const CliRun run = withOwnConfig("presets --json", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["transfer_functions"]["cardiac"],
            std::string(CARDIO4D_SOURCE_DIR) + "/data/presets/transfer-functions/cardiac.json");
  EXPECT_EQ(j["window_level"]["lung"]["window"], 1500);
  EXPECT_EQ(j["window_level"]["lung"]["level"], -600);
  EXPECT_EQ(j["window_level"]["brain"]["window"], 80);
}

TEST(CliPresets, AMalformedPresetStopsTheCommandNamingTheFile) {
  TempDir dir;
  const fs::path bad = fs::path(dir.file("config")) / "cardio4d/presets/transfer-functions/x.json";
  write(bad, "{\"opacity\": [}");
  for (const char* command : {"presets", "render phantom:size=16 --out x.png"}) {
    const CliRun run = withOwnConfig(command, dir);
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_NE(run.err.find("preset file " + bad.string() + ": not JSON"), std::string::npos)
        << run.err;
  }
}

TEST(CliPresets, BenchRefusesSettingsItCannotApply) {
  TempDir dir;
  for (const char* args : {"--jitter maybe", "--ert 1.5", "--ert none", "--repeats 0"}) {
    const CliRun run = withOwnConfig(std::string("bench --suite quick ") + args, dir);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_FALSE(run.err.empty()) << args;
  }
}

}  // namespace
