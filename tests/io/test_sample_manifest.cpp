// data/samples.json, the manifest scripts/fetch-sample-data.sh checks: every entry names a
// package, a file inside it that the script uses, a SHA-256 and what it becomes; once fetched,
// what it becomes exists in the sample folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SampleManifest, EveryEntryIsCompleteAndUsedByTheScript) {
  const fs::path root = CARDIO4D_SOURCE_DIR;
  const nlohmann::json m = nlohmann::json::parse(slurp(root / "data" / "samples.json"));
  const std::string script = slurp(root / "scripts" / "fetch-sample-data.sh");
  EXPECT_EQ(m.at("format"), "cardio4d-samples");
  EXPECT_EQ(m.at("version"), 1);
  ASSERT_GE(m.at("samples").size(), 3u);
  const std::regex sha("[0-9a-f]{64}");
  for (const auto& s : m.at("samples")) {
    const std::string file = s.at("file");
    EXPECT_TRUE(std::regex_match(s.at("sha256").get<std::string>(), sha)) << file;
    EXPECT_NE(script.find(s.at("package").get<std::string>()), std::string::npos) << file;
    EXPECT_NE(script.find(file), std::string::npos) << file << " is not used by the script";
    ASSERT_FALSE(s.at("becomes").empty()) << file;
    for (const auto& out : s.at("becomes")) {
      const fs::path made = fs::path(CARDIO4D_SAMPLE_DIR) / out.get<std::string>();
      if (!fs::exists(made.parent_path())) continue;  // not fetched here
      EXPECT_TRUE(fs::exists(made)) << made << " missing after fetching " << file;
    }
  }
}

}  // namespace
