// `cardio4d render` multiresolution and render-scale options: a bad VOI, n, adjustment or
// scale, or a mapper without the feature, exits 2 naming what is wrong; a good one writes the
// image.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/TempDir.h"

namespace {

using cardio::TempDir;

struct CliRun {
  int status;
  std::string err;
};

CliRun render(const TempDir& dir, const std::string& options) {
  const std::string err = dir.file("stderr.txt");
  const std::string command = std::string("'") + CARDIO4D_BINARY +
                              "' render phantom:size=24,phases=1 --size 32x32 --out '" +
                              dir.file("out.png") + "' " + options + " > /dev/null 2> '" + err +
                              "'";
  const int raw = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str()};
}

TEST(CliMultires, BadOptionsExitTwoNamingTheProblem) {
  TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"--voi 1,2,3", "bad VOI '1,2,3'"},
      {"--voi 0.3 --multires-n 1", "n >= 2"},
      {"--voi 0.3 --multires-adjust blend", "unknown multiresolution adjustment 'blend'"},
      {"--multires-n 3", "--multires-n needs --voi"},
      {"--voi 0.3 --lambda 2", "--lambda is the factor of --multires-adjust lambda"},
      {"--voi 0.3 --multires-adjust lambda --lambda -1", "lambda must be a positive number"},
      {"--voi 0.3 --mapper 3dtm", "implemented by hwrc and softrc, not 3dtm"}};
  for (const auto& [options, message] : cases) {
    const CliRun r = render(dir, options);
    EXPECT_EQ(r.status, 2) << options << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << options << ": " << r.err;
  }
}

TEST(CliMultires, WritesTheImageWithAVoiBox) {
  TempDir dir;
  const CliRun r = render(dir,
                          "--voi -5,-5,-5,5,5,5 --multires-n 2 --multires-adjust lambda "
                          "--lambda 1.5");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("out.png")));
}

// The gating's resolution control from the command line: hwrc only, a scale in (0, 1].
TEST(CliRenderScale, BadScalesAndMappersExitTwoAndAGoodOneWritesTheImage) {
  TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"--mapper hwrc --render-scale 0", "--render-scale expects a scale in (0, 1]"},
      {"--mapper hwrc --render-scale 1.5", "--render-scale expects a scale in (0, 1]"},
      {"--mapper softrc --render-scale 0.5", "implemented by hwrc, not softrc"}};
  for (const auto& [options, message] : cases) {
    const CliRun r = render(dir, options);
    EXPECT_EQ(r.status, 2) << options << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << options << ": " << r.err;
  }
  const CliRun r = render(dir, "--mapper hwrc --render-scale 0.5");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("out.png")));
}

}  // namespace
