// Presets are data: the shipped ones load from data/presets, a user's folder adds and overrides,
// a preset written back reloads identical, and a malformed file is refused naming the file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "io/PresetLibrary.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

const fs::path kShipped = fs::path(CARDIO4D_SOURCE_DIR) / "data" / "presets";

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string refusal(const std::vector<fs::path>& folders) {
  try {
    PresetLibrary library(folders);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

// Sets an environment variable for one test and puts it back after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_.empty())
      unsetenv(name_);
    else
      setenv(name_, old_.c_str(), 1);
  }

 private:
  const char* name_;
  std::string old_;
};

TEST(PresetLibrary, ShipsTheTransferFunctionsAndWindowLevels) {
  const PresetLibrary library({kShipped});
  EXPECT_EQ(library.transferFunctionNames(),
            (std::vector<std::string>{"bone", "cardiac", "soft-tissue", "vessels"}));
  EXPECT_EQ(library.windowLevelNames(),
            (std::vector<std::string>{"bone", "cardiac-cta", "lung", "soft-tissue"}));
  EXPECT_DOUBLE_EQ(library.windowLevel("soft-tissue").window, 400);
  EXPECT_DOUBLE_EQ(library.windowLevel("soft-tissue").level, 40);
  EXPECT_DOUBLE_EQ(library.windowLevel("lung").lowerHu(), -1350);
  EXPECT_DOUBLE_EQ(library.windowLevel("bone").upperHu(), 1500);
  // The cardiac preset: contrast (300 HU) far more opaque than myocardium (~100 HU), fat clear.
  const TransferFunction& cardiac = library.transferFunction("cardiac");
  EXPECT_DOUBLE_EQ(cardiac.opacity(-100), 0.0);
  EXPECT_DOUBLE_EQ(cardiac.opacity(300), 0.35);
  EXPECT_EQ(library.fileOf("transfer-functions", "cardiac"),
            kShipped / "transfer-functions" / "cardiac.json");
  try {
    library.transferFunction("nonsense");
    FAIL() << "an unknown preset was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: bone, cardiac, soft-tissue, vessels"),
              std::string::npos)
        << e.what();
  }
}

TEST(PresetLibrary, APresetWrittenBackReloadsIdentical) {
  const PresetLibrary shipped({kShipped});
  const TempDir user("presets");
  for (const auto& name : shipped.transferFunctionNames())
    write(user.path() / "transfer-functions" / (name + ".json"),
          shipped.transferFunction(name).toJson());
  for (const auto& name : shipped.windowLevelNames())
    write(user.path() / "window-level" / (name + ".json"), shipped.windowLevel(name).toJson());
  const PresetLibrary back({user.path()});
  for (const auto& name : shipped.transferFunctionNames()) {
    const auto& a = shipped.transferFunction(name);
    const auto& b = back.transferFunction(name);
    EXPECT_EQ(a.lookupTable(512, -1024, 3071), b.lookupTable(512, -1024, 3071)) << name;
    EXPECT_EQ(a.opacityNodes().size(), b.opacityNodes().size()) << name;
    EXPECT_EQ(a.colorNodes().size(), b.colorNodes().size()) << name;
  }
  for (const auto& name : shipped.windowLevelNames()) {
    EXPECT_EQ(back.windowLevel(name).window, shipped.windowLevel(name).window);
    EXPECT_EQ(back.windowLevel(name).level, shipped.windowLevel(name).level);
    EXPECT_EQ(back.windowLevel(name).description, shipped.windowLevel(name).description);
  }
}

TEST(PresetLibrary, AUserFolderAddsAndOverrides) {
  const TempDir user("presets");
  write(user.path() / "window-level" / "lung.json", R"({"window": 1600, "level": -550})");
  write(user.path() / "window-level" / "brain.json", R"({"window": 80, "level": 40})");
  write(user.path() / "transfer-functions" / "notes.txt", "not a preset: ignored");
  const PresetLibrary library({kShipped, user.path(), user.path() / "absent"});
  EXPECT_DOUBLE_EQ(library.windowLevel("lung").window, 1600);
  EXPECT_EQ(library.fileOf("window-level", "lung"), user.path() / "window-level" / "lung.json");
  EXPECT_DOUBLE_EQ(library.windowLevel("brain").window, 80);
  EXPECT_EQ(library.windowLevelNames().size(), 5u);
  EXPECT_EQ(library.transferFunctionNames().size(), 4u);
}

TEST(PresetLibrary, AMalformedFileIsRefusedNamingIt) {
  const TempDir user("presets");
  const fs::path bad = user.path() / "transfer-functions" / "broken.json";
  write(bad, R"({"opacity": [{"hu": 0, "opacity": 0.5}], "color": [{"hu": 0)");
  std::string why = refusal({kShipped, user.path()});
  EXPECT_NE(why.find("preset file " + bad.string() + ": not JSON"), std::string::npos) << why;
  write(bad, R"({"opacity": [{"hu": 0, "opacity": 0.5}]})");
  why = refusal({user.path()});
  EXPECT_NE(why.find(bad.string()), std::string::npos) << why;
  EXPECT_NE(why.find("color"), std::string::npos) << why;
  fs::remove(bad);
  const fs::path wl = user.path() / "window-level" / "flat.json";
  write(wl, R"({"window": 0, "level": 40})");
  why = refusal({user.path()});
  EXPECT_NE(why.find(wl.string() + ": window must be a positive"), std::string::npos) << why;
}

TEST(PresetLibrary, TheEnvironmentChoosesTheDataFolderAndTheUserFolder) {
  const TempDir data("data"), config("config");
  {
    const ScopedEnv env("CARDIO4D_DATA_DIR", data.path().string());
    EXPECT_THROW(PresetLibrary::standardFolders(), std::invalid_argument);  // no presets/ there
    fs::create_directories(data.path() / "presets");
    const ScopedEnv xdg("XDG_CONFIG_HOME", config.path().string());
    EXPECT_EQ(
        PresetLibrary::standardFolders(),
        (std::vector<fs::path>{data.path() / "presets", config.path() / "cardio4d" / "presets"}));
  }
  // Unset, the folder CMake was configured with: the source tree's data/ here.
  unsetenv("CARDIO4D_DATA_DIR");
  EXPECT_EQ(fs::weakly_canonical(PresetLibrary::standardFolders().front()),
            fs::weakly_canonical(kShipped));
}

}  // namespace
}  // namespace cardio
